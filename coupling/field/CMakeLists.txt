# coupling/field: the frozen gas field. field.h5 schema v1 (reader, writer, validation), mesh
# geometry, tetrahedral point location and interpolation behind the FrozenField interface.
# Links only the serial HDF5 (C and C++ APIs) and erodem_physics (for Vec3); no VTK, no LIGGGHTS.
add_library(erodem_field STATIC
  field_h5.cpp
  mesh_geometry.cpp
  tet_field.cpp
  wall_profile.cpp)
target_include_directories(erodem_field PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Vec3 in the public headers is erodem's one 3-vector type, physics/vec3.h.
target_link_libraries(erodem_field PUBLIC erodem_physics)
target_include_directories(erodem_field SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(erodem_field PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(erodem_field PRIVATE ${HDF5_LIBRARIES})
set_target_properties(erodem_field PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(erodem_field PRIVATE -Wall -Wextra)
