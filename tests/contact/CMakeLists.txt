# Unit tests of erodem_contact (coupling/contact/) against hand-computed geometry.
add_executable(erodem_contact_tests test_facet_merge.cpp test_lever_arm.cpp test_reach_bound.cpp)
target_link_libraries(erodem_contact_tests PRIVATE erodem_contact GTest::gtest_main)
gtest_discover_tests(erodem_contact_tests PROPERTIES LABELS fast)
