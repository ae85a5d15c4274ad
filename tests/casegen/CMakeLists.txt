# tests/casegen: erodem-case (Python unittest through the build/bin wrapper).
#   fast: templates and --set validation; coarse meshes of every template and R/D, STL = OpenFOAM
#         wall, bend.json, the full-size default mesh's cell count and y+; a coarse solve on 1 and
#         2 ranks (about a minute).
#   slow: full-size default U-bend and elbow90 solved to convergence on 2 ranks.
set(_casegen_env
    "PYTHONPATH=${ERODEM_PYTHONPATH}:${ERODEM_TEST_SUPPORT}:${CMAKE_CURRENT_SOURCE_DIR}"
    "ERODEM_CASE=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/erodem-case"
    "ERODEM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
function(casegen_test name module label timeout)
  add_test(NAME ${name} COMMAND ${ERODEM_PYTHON} -m unittest -v ${module}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout}
                       ENVIRONMENT "${_casegen_env}")
endfunction()
casegen_test(casegen_params test_params fast 120)
casegen_test(casegen_layout test_layout fast 60)
casegen_test(casegen_environment test_environment fast 60)
casegen_test(casegen_mesh test_mesh fast 300)
casegen_test(casegen_solve test_solve fast 400)
casegen_test(casegen_full_solve test_full_solve slow 3600)
casegen_test(casegen_particle_shapes test_particle_shapes fast 120)
casegen_test(casegen_stepping test_stepping fast 60)
casegen_test(casegen_dispersion test_dispersion_case fast 60)
casegen_test(casegen_inlet test_inlet_case fast 60)
