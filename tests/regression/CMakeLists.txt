# tests/regression: change detectors (detect.py): whole-style outputs of short fixed runs against
# the reference files here (their headers: commit, machine, date, tolerance and how it was
# measured). `detect.py CHECK --update` regenerates a file after an intended change.
foreach(check wear_siem cfd_frozen)
  add_test(NAME regression_${check}
           COMMAND ${ERODEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/detect.py ${check}
                   --erodem $<TARGET_FILE:erodem> --mpirun ${MPIEXEC_EXECUTABLE}
                   --make-field $<TARGET_FILE:make_box_field>)
  set_tests_properties(regression_${check} PROPERTIES LABELS fast TIMEOUT 120
                       ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/tests/plugins:${PROJECT_SOURCE_DIR}/tests/plugins/wear_siem:${ERODEM_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1")
endforeach()
