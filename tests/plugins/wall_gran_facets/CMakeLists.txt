# erodem's fix wall/gran facet-edge policy (liggghts_plugins/fix_wall_gran_facet_merge.*): a 150 um
# sphere on a small faceted pipe wall (facet_geometry.py) and a 90-degree corner, against the
# damped oscillator, a facet's interior, mirror images, 1 rank, the straight run and stock
# liggghts. See check_facet_edges.py.
foreach(check impacts crossing corner mpi restart stock errors)
  add_test(NAME plugins_wall_gran_facets_${check}
           COMMAND ${ERODEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_facet_edges.py ${check}
                   --erodem $<TARGET_FILE:erodem> --liggghts ${ERODEM_STOCK_LIGGGHTS}
                   --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_wall_gran_facets_${check} PROPERTIES LABELS fast TIMEOUT 180
                       ENVIRONMENT "${ERODEM_PLUGIN_TEST_ENV}")  # tests/plugins/CMakeLists.txt
endforeach()
