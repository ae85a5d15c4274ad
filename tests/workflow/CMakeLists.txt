# The study workflow (cases/workflow/Snakefile + erodem/case/study.py) on a tiny study.
add_test(NAME workflow_study COMMAND ${ERODEM_PYTHON} -m unittest -v test_study_workflow
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(workflow_study PROPERTIES LABELS fast TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${ERODEM_PYTHONPATH};ERODEM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
