# tests/plugins: the erodem executable and the plugin styles (liggghts_plugins/).
# The check scripts import liggghts_log (here) and erodem_gas.environment (the MPI environment).
set(ERODEM_PLUGIN_TEST_ENV "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}:${ERODEM_PYTHONPATH}")
find_program(ERODEM_STOCK_LIGGGHTS liggghts PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(ERODEM_CLI_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/erodem_cli_checks.py)
foreach(check stock mpi help help_style restart_walltime)
  add_test(NAME plugins_erodem_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_CLI_CHECKS} ${check} --erodem $<TARGET_FILE:erodem>
                   --liggghts ${ERODEM_STOCK_LIGGGHTS} --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_erodem_${check} PROPERTIES LABELS fast TIMEOUT 120
                       ENVIRONMENT "${ERODEM_PLUGIN_TEST_ENV}")
endforeach()

# The plugin styles' keyword tables vs their doc pages (docs/<kind>_<name>.md).
add_executable(print_style_keywords print_style_keywords.cpp)
target_link_libraries(print_style_keywords PRIVATE erodem_plugins)
add_test(NAME plugins_style_keywords_doc
         COMMAND ${ERODEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/style_keywords_doc.py
                 --print-keywords $<TARGET_FILE:print_style_keywords>
                 --docs ${PROJECT_SOURCE_DIR}/docs)
set_tests_properties(plugins_style_keywords_doc PROPERTIES LABELS fast TIMEOUT 60)

# Unit tests of the keyword layer and of fix wear/siem's restart codec (no LIGGGHTS instance).
add_executable(erodem_plugin_unit_tests test_style_keywords.cpp)
target_link_libraries(erodem_plugin_unit_tests PRIVATE erodem_plugins GTest::gtest_main)
gtest_discover_tests(erodem_plugin_unit_tests PROPERTIES LABELS fast)

# rand() = 1 for LD_PRELOAD: forces LIGGGHTS' random "tip of the day" after an error line.
add_library(rand_returns_one MODULE rand_returns_one.c)

# Synthetic linear gas fields (uniform flow + simple shear) for the fix cfd/frozen tests.
add_executable(make_box_field make_box_field.cpp)
target_link_libraries(make_box_field PRIVATE erodem_field)

# fix cfd/frozen: single particles in those fields vs analytic / independently computed solutions.
set(ERODEM_CFD_FROZEN_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/cfd_frozen_checks.py)
foreach(check relax_stokes relax_schiller settling outside shear_lift magnus spin_decay mpi restart
              every_relax every_mpi every_restart errors corrupt_file)
  add_test(NAME plugins_cfd_frozen_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_CFD_FROZEN_CHECKS} ${check} --erodem $<TARGET_FILE:erodem>
                   --make-field $<TARGET_FILE:make_box_field> --mpirun ${MPIEXEC_EXECUTABLE}
                   --liggghts ${ERODEM_STOCK_LIGGGHTS} --rand-shim $<TARGET_FILE:rand_returns_one>)
  set_tests_properties(plugins_cfd_frozen_${check} PROPERTIES LABELS fast TIMEOUT 120
                       ENVIRONMENT "${ERODEM_PLUGIN_TEST_ENV}")
endforeach()

# fix cfd/frozen on superquadrics (drag holzer_sommerfeld): hand values of the correlation at the
# particle's orientation, the sphere limit, settling, MPI, bad input.
set(ERODEM_CFD_FROZEN_SQ_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/cfd_frozen_superquadric_checks.py)
foreach(check orientations blocky sphere_limit settling mpi restart errors)
  add_test(NAME plugins_cfd_frozen_superquadric_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_CFD_FROZEN_SQ_CHECKS} ${check} --erodem $<TARGET_FILE:erodem>
                   --make-field $<TARGET_FILE:make_box_field> --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_cfd_frozen_superquadric_${check} PROPERTIES LABELS fast TIMEOUT 180
                       ENVIRONMENT "${ERODEM_PLUGIN_TEST_ENV}")
endforeach()

add_subdirectory(wear_siem)  # fix wear/siem
add_subdirectory(wall_gran_facets)  # fix wall/gran facet edges
add_subdirectory(coarse_graining)  # coarsegraining and the parcel contact law

# atom_style superquadric, its set keywords and fix nve/superquadric: analytic rigid-body references,
# MPI, restart, dump columns and bad input (superquadric_checks.py).
set(ERODEM_SUPERQUADRIC_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/superquadric_checks.py)
foreach(check binding dump top flip mpi restart errors)
  add_test(NAME plugins_superquadric_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_SUPERQUADRIC_CHECKS} ${check} --erodem $<TARGET_FILE:erodem>
                   --liggghts ${ERODEM_STOCK_LIGGGHTS} --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_superquadric_${check} PROPERTIES LABELS fast TIMEOUT 180
                       ENVIRONMENT "${ERODEM_PLUGIN_TEST_ENV}")
endforeach()

# pair_style gran ... surface superquadric: the sphere limit against the stock pair, restitution and
# spin against integrations written in the test, conservation, MPI, restart, bad input
# (superquadric_pair_checks.py).
set(ERODEM_SUPERQUADRIC_PAIR_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/superquadric_pair_checks.py)
# `tutorial` runs LIGGGHTS' own in.particle_particle from the liggghts-doc package (exit 77 =
# skipped when the package is missing, a failure in CI: tests/support/require.py).
foreach(check sphere headon conserve spin mpi restart overlap errors tutorial)
  add_test(NAME plugins_superquadric_pair_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_SUPERQUADRIC_PAIR_CHECKS} ${check}
                   --erodem $<TARGET_FILE:erodem> --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_superquadric_pair_${check} PROPERTIES LABELS fast TIMEOUT 300
                       SKIP_RETURN_CODE 77
                       ENVIRONMENT "${ERODEM_PLUGIN_TEST_ENV}:${ERODEM_TEST_SUPPORT}")
endforeach()

# fix particletemplate/superquadric (with particledistribution/discrete, insert/pack, insert/stream)
# and compute erotate/superquadric: closed forms, KS tests of the orientations, mass flow, MPI,
# restart, bad input (particletemplate_checks.py).
set(ERODEM_PARTICLETEMPLATE_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/particletemplate_checks.py)
foreach(check properties orientation massflow mpi restart erotate errors coarse_graining)
  add_test(NAME plugins_particletemplate_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_PARTICLETEMPLATE_CHECKS} ${check}
                   --erodem $<TARGET_FILE:erodem> --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_particletemplate_${check} PROPERTIES LABELS fast TIMEOUT 180
                       ENVIRONMENT "${ERODEM_PLUGIN_TEST_ENV}")
endforeach()

# Superquadric particles in fix wall/gran with surface superquadric: sphere limit, rest height,
# rocking frequency, impacts against an independent integration, edges/corners, MPI, restart,
# overlap warning and bad input (superquadric_wall_checks.py).
set(ERODEM_SQ_WALL_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/superquadric_wall_checks.py)
foreach(check sphere_limit rest rocking impacts edges mpi restart overlap errors)
  add_test(NAME plugins_superquadric_wall_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_SQ_WALL_CHECKS} ${check} --erodem $<TARGET_FILE:erodem>
                   --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_superquadric_wall_${check} PROPERTIES LABELS fast TIMEOUT 300
                       ENVIRONMENT "${ERODEM_PLUGIN_TEST_ENV}")
endforeach()

# fix cfd/frozen dispersion drw|crw: statistics of the seen and felt fluctuation, Taylor dispersion,
# the well-mixed condition, eddy changes under `every`, MPI, restart, bad input.
set(ERODEM_CFD_FROZEN_DISPERSION_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/cfd_frozen_dispersion_checks.py)
foreach(check homogeneous_drw homogeneous_crw well_mixed every_eddy mpi restart errors
              csanady near_wall)
  add_test(NAME plugins_cfd_frozen_dispersion_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_CFD_FROZEN_DISPERSION_CHECKS} ${check}
                   --erodem $<TARGET_FILE:erodem> --make-field $<TARGET_FILE:make_box_field>
                   --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_cfd_frozen_dispersion_${check} PROPERTIES LABELS fast TIMEOUT 300
                       ENVIRONMENT "${ERODEM_PLUGIN_TEST_ENV}")
endforeach()

# fix insert/sample: states drawn from a sample file (KS test), mass rate, MPI, restart, bad input.
set(ERODEM_INSERT_SAMPLE_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/insert_sample_checks.py)
foreach(check distribution massrate mpi restart errors)
  add_test(NAME plugins_insert_sample_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_INSERT_SAMPLE_CHECKS} ${check} --erodem $<TARGET_FILE:erodem>
                   --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_insert_sample_${check} PROPERTIES LABELS fast TIMEOUT 180
                       ENVIRONMENT "${ERODEM_PLUGIN_TEST_ENV}")
endforeach()
