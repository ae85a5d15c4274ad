# erodem_contact: particle-wall contact geometry shared by every particle shape and driver (the one
# contact kernel, DESIGN.md). Plain functions; depends on erodem_physics (Vec3) only.
# Include as "contact/<name>.h".
add_library(erodem_contact STATIC facet_merge.cpp reach_bound.cpp)
target_include_directories(erodem_contact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(erodem_contact PUBLIC erodem_physics)
set_target_properties(erodem_contact PROPERTIES POSITION_INDEPENDENT_CODE ON)
