# Tests. Labels: `fast` (always, CI), `slow` (full-size checks, run by hand: ctest -L slow).
# Each subdirectory tests one part; reference data sits next to its test with its source named.
add_subdirectory(physics)
add_subdirectory(superquadric)
add_subdirectory(contact)
add_subdirectory(field)
add_subdirectory(casegen)
add_subdirectory(plugins)
add_subdirectory(post)
add_subdirectory(integration)
add_subdirectory(dem)
add_subdirectory(workflow)
