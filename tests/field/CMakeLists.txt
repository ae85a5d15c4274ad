# tests/field: field.h5 schema, FrozenField location/interpolation, foam2h5 end to end.
# The bend90 fixture case (fixtures/bend90, a 3,696-cell blockMesh O-grid bend) is meshed and
# exported once by make_bend90_case.sh, a ctest fixture the other tests require.
find_package(Threads REQUIRED)
set(BEND90_DIR ${CMAKE_CURRENT_BINARY_DIR}/bend90)
add_test(NAME field.bend90_case
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_bend90_case.sh
          ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/bend90 ${BEND90_DIR} $<TARGET_FILE:foam2h5>)
set_tests_properties(field.bend90_case PROPERTIES
  FIXTURES_SETUP field_bend90 LABELS fast ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam")

add_executable(erodem_field_tests
  test_field_h5.cpp
  test_tet_field.cpp
  test_foam2h5_cli.cpp
  test_vorticity.cpp
  test_wall_profile.cpp)
target_include_directories(erodem_field_tests SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(erodem_field_tests PRIVATE erodem_foam2h5 erodem_field ${HDF5_LIBRARIES}
  GTest::gtest_main Threads::Threads)
target_compile_definitions(erodem_field_tests PRIVATE
  ERODEM_BEND90_DIR="${BEND90_DIR}" ERODEM_FOAM2H5="$<TARGET_FILE:foam2h5>")
add_dependencies(erodem_field_tests foam2h5)
gtest_discover_tests(erodem_field_tests
  PROPERTIES LABELS fast FIXTURES_REQUIRED field_bend90
             ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam")

# Slow: needs a solved run (ERODEM_SOLVED_RUN, or the one the fixture slow.solved_ubend makes,
# tests/CMakeLists.txt) and runs OpenFOAM's postProcess on a copy of it.
add_executable(erodem_field_slow_tests test_openfoam_sampling.cpp)
target_include_directories(erodem_field_slow_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(erodem_field_slow_tests PRIVATE erodem_field GTest::gtest_main)
target_compile_definitions(erodem_field_slow_tests PRIVATE ERODEM_BEND90_DIR="${BEND90_DIR}"
  ERODEM_DEFAULT_SOLVED_RUN="${ERODEM_DEFAULT_SOLVED_RUN}")
gtest_discover_tests(erodem_field_slow_tests
  PROPERTIES LABELS slow FIXTURES_REQUIRED solved_ubend
             ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam")
