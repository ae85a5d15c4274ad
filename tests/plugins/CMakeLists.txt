# tests/plugins: the erodem executable and the plugin styles (liggghts_plugins/).
find_program(ERODEM_STOCK_LIGGGHTS liggghts PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(ERODEM_CLI_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/erodem_cli_checks.py)
foreach(check stock mpi help)
  add_test(NAME plugins_erodem_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_CLI_CHECKS} ${check} --erodem $<TARGET_FILE:erodem>
                   --liggghts ${ERODEM_STOCK_LIGGGHTS} --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_erodem_${check} PROPERTIES LABELS fast TIMEOUT 120)
endforeach()

add_subdirectory(wear_siem)  # fix wear/siem
