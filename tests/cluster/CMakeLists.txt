# The study workflow through a real SLURM (label `cluster`, not `fast`: needs
# scripts/install-deps.sh --cluster; starts its own single-node SLURM, or uses the site's with
# ERODEM_TEST_SLURM=site on a login node). docs/study.md "On a SLURM cluster".
add_test(NAME cluster_study COMMAND ${ERODEM_PYTHON} -m unittest -v test_cluster_study
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cluster_study PROPERTIES LABELS cluster TIMEOUT 2400
  ENVIRONMENT "PYTHONPATH=${ERODEM_PYTHONPATH}:${ERODEM_TEST_SUPPORT};ERODEM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
