# fix wear/siem (liggghts_plugins/fix_wear_siem.*): single-sphere and few-sphere impacts on the flat
# 8-triangle strip strip.stl (and the V-groove vgroove.stl), compared with an independent contact integration
# (reference_contact.py), analytic results and other erodem runs. See check_wear_siem.py.
foreach(check oblique normal conditions touched window mpi restart lifecycle errors impacts
              impacts_mpi impacts_restart slide_edge two_facets)
  add_test(NAME plugins_wear_siem_${check}
           COMMAND ${ERODEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_wear_siem.py ${check}
                   --erodem $<TARGET_FILE:erodem> --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_wear_siem_${check} PROPERTIES LABELS fast TIMEOUT 120
                       ENVIRONMENT "${ERODEM_PLUGIN_TEST_ENV}")  # tests/plugins/CMakeLists.txt
endforeach()
