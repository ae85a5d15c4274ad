# Tests. Labels: `fast` (always, CI), `slow` (full-size checks, run by hand: ctest -L slow).
# Each subdirectory tests one part; reference data sits next to its test with its source named.
# A test that lacks a tool skips locally and fails in CI (CI=true, inherited from ctest's
# environment): tests/support/require.{h,py}; the Python tests find it on PYTHONPATH.
set(ERODEM_TEST_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/support)

# The solved default U-bend of the slow tests: ERODEM_SOLVED_RUN, else made once under the build
# tree by this fixture (erodem-case new + run --until export; up-to-date stages are skipped).
set(ERODEM_DEFAULT_SOLVED_RUN ${CMAKE_BINARY_DIR}/runs/ubend-default)
add_test(NAME slow.solved_ubend
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/support/make_solved_run.sh ${ERODEM_DEFAULT_SOLVED_RUN}
          ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/erodem-case)
set_tests_properties(slow.solved_ubend PROPERTIES FIXTURES_SETUP solved_ubend LABELS slow
                     TIMEOUT 3600)
add_subdirectory(physics)
add_subdirectory(superquadric)
add_subdirectory(contact)
add_subdirectory(field)
add_subdirectory(casegen)
add_subdirectory(plugins)
add_subdirectory(multirate)  # fix multirate
add_subdirectory(post)
add_subdirectory(integration)
add_subdirectory(dem)
add_subdirectory(workflow)
add_subdirectory(cluster)     # label cluster: the workflow through SLURM
add_subdirectory(regression)  # change detectors beside the independent tests
