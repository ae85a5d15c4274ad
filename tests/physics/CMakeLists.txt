# Unit tests of erodem_physics against hand calculations, analytic limits and published values.
# Reference tables are the *.csv files here (each names its source and units in its header).
add_executable(erodem_physics_tests
  test_reynolds.cpp test_drag.cpp test_lift.cpp test_torque.cpp test_buoyancy.cpp
  test_coarse_graining.cpp test_shape.cpp test_contact.cpp test_siem.cpp test_cg_contact.cpp
  test_dispersion.cpp test_near_wall.cpp)
target_link_libraries(erodem_physics_tests PRIVATE erodem_physics GTest::gtest_main)
target_compile_definitions(erodem_physics_tests PRIVATE
  ERODEM_PHYSICS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(erodem_physics_tests PROPERTIES LABELS fast)
