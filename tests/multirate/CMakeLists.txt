# fix multirate (liggghts_plugins/fix_multirate.*): single spheres and random ballistic paths at
# flat mesh walls against the fixed-step path and an independent integration of the contact law
# (tests/plugins/wear_siem/reference_contact.py). See check_multirate.py.
foreach(check single missed mpi restart errors)
  add_test(NAME multirate_${check}
           COMMAND ${ERODEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_multirate.py ${check}
                   --erodem $<TARGET_FILE:erodem> --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(multirate_${check} PROPERTIES LABELS fast TIMEOUT 300
                       ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/tests/plugins/wear_siem:${PROJECT_SOURCE_DIR}/tests/plugins:${ERODEM_PYTHONPATH}")
endforeach()

# Coarse-grain parcels and superquadrics (ellipsoids) through fix multirate against the fixed path
# and independent integrations. See check_multirate_shapes.py.
foreach(check parcel parcel_box ellipsoid ellipsoid_box)
  add_test(NAME multirate_shapes_${check}
           COMMAND ${ERODEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_multirate_shapes.py ${check}
                   --erodem $<TARGET_FILE:erodem> --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(multirate_shapes_${check} PROPERTIES LABELS fast TIMEOUT 600
                       ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/tests/plugins/wear_siem:${PROJECT_SOURCE_DIR}/tests/plugins:${ERODEM_PYTHONPATH}")
endforeach()
# The fixed-vs-multirate study comparison (benchmarks/multirate/compare_studies.py) on the committed
# quick sphere study and on copies with one run's wear changed by hand.
add_test(NAME multirate_compare_studies COMMAND ${ERODEM_PYTHON} -m unittest -v test_compare_studies
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(multirate_compare_studies PROPERTIES LABELS fast TIMEOUT 120
                     ENVIRONMENT "PYTHONPATH=${ERODEM_PYTHONPATH}:${PROJECT_SOURCE_DIR}/benchmarks/multirate;PYTHONDONTWRITEBYTECODE=1")
# No wall contact missed on the generated U-bend wall: 2,000 random ballistic trajectories near the
# wall, fixed against multirate (the full 1e5 once by hand: docs/multirate.md).
add_test(NAME multirate_ubend_contacts COMMAND ${ERODEM_PYTHON} -m unittest -v test_ubend_contacts
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(multirate_ubend_contacts PROPERTIES LABELS fast TIMEOUT 600
                     ENVIRONMENT "PYTHONPATH=${ERODEM_PYTHONPATH}:${ERODEM_TEST_SUPPORT}:${PROJECT_SOURCE_DIR}/tests/dem:${PROJECT_SOURCE_DIR}/benchmarks/multirate;ERODEM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};PYTHONDONTWRITEBYTECODE=1")
