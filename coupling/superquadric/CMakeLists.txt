# erodem_superquadric: superquadric particle geometry (shape function, gradient, Hessian, support
# point, volume, inertia, bounding radius, surface and projected areas), its contact with a wall
# triangle (face, edge, corner) and with another superquadric, its drag descriptors and the
# rigid-body rotation step of fix nve/superquadric (rigid_rotation.h), as plain
# functions on Eigen vectors for the superquadric particle styles (docs/physics.md).
add_library(erodem_superquadric STATIC superquadric.cpp triangle_contact.cpp pair_contact.cpp
  drag_shape.cpp rigid_rotation.cpp)
target_include_directories(erodem_superquadric PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(erodem_superquadric PUBLIC Eigen3::Eigen erodem_physics)
target_compile_features(erodem_superquadric PUBLIC cxx_std_17)
target_compile_options(erodem_superquadric PRIVATE -Wall -Wextra)
set_target_properties(erodem_superquadric PROPERTIES POSITION_INDEPENDENT_CODE ON)
