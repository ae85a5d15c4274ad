# Integration checks on a solved case read back from field.h5 (issue 2, "Physics of the solved
# default U-bend"). Slow label: they need a full-size run, default /work/runs/ubend-default
# (`./scripts/run_default_case.sh --until export`), or ERODEM_SOLVED_RUN=<run dir>.
add_executable(erodem_solved_ubend_tests test_solved_ubend.cpp)
target_link_libraries(erodem_solved_ubend_tests PRIVATE erodem_field GTest::gtest_main)
gtest_discover_tests(erodem_solved_ubend_tests PROPERTIES LABELS slow)
