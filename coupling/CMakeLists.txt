# coupling/: everything about the frozen gas field that does not need LIGGGHTS.
#   physics/ - fluid-force correlations as plain functions (erodem_physics)
#   field/   - field.h5 schema, reader/writer, point location and interpolation (erodem_field)
#   superquadric/ - superquadric particle geometry on Eigen (erodem_superquadric)
#   contact/ - particle-wall contact geometry: facet-edge merging (erodem_contact)
add_subdirectory(physics)
add_subdirectory(field)
add_subdirectory(superquadric)
add_subdirectory(contact)
# All of coupling/ in one target; through erodem_superquadric it carries Eigen, which only the
# superquadric geometry and contact use (Newton solves, rotations, inertia tensors): the
# correlations and the field code stay on physics::Vec3 (std::array).
add_library(erodem_coupling INTERFACE)
target_link_libraries(erodem_coupling INTERFACE erodem_physics erodem_field erodem_superquadric
                      erodem_contact)
