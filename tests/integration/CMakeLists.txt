# Integration checks on a solved case read back from field.h5 (issue 2, "Physics of the solved
# default U-bend"). Slow label: they need a full-size run, ERODEM_SOLVED_RUN=<run dir> or the one
# the fixture slow.solved_ubend makes under the build tree (tests/CMakeLists.txt).
add_executable(erodem_solved_ubend_tests test_solved_ubend.cpp)
target_include_directories(erodem_solved_ubend_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(erodem_solved_ubend_tests PRIVATE erodem_field GTest::gtest_main)
target_compile_definitions(erodem_solved_ubend_tests PRIVATE
  ERODEM_DEFAULT_SOLVED_RUN="${ERODEM_DEFAULT_SOLVED_RUN}")
gtest_discover_tests(erodem_solved_ubend_tests PROPERTIES LABELS slow FIXTURES_REQUIRED solved_ubend)
