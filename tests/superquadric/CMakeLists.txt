# Unit tests of erodem_superquadric against Monte Carlo, closed forms and finite differences.
add_executable(erodem_superquadric_tests test_superquadric.cpp test_triangle_contact.cpp
  test_pair_contact.cpp test_drag_shape.cpp test_rigid_rotation.cpp)
target_link_libraries(erodem_superquadric_tests PRIVATE erodem_superquadric GTest::gtest_main)
gtest_discover_tests(erodem_superquadric_tests PROPERTIES LABELS fast)
