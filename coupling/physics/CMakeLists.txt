# erodem_physics: the paper's correlations (docs/model.md eqs. 6-34) as plain functions, and the one
# Vec3 (vec3.h) and pi (constants.h) of erodem. Hot per-particle functions are inline in the
# headers; shape helpers are compiled in shape.cpp. Include as "physics/<name>.h".
add_library(erodem_physics STATIC shape.cpp)
target_include_directories(erodem_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(erodem_physics PUBLIC cxx_std_17)
set_target_properties(erodem_physics PROPERTIES POSITION_INDEPENDENT_CODE ON)
