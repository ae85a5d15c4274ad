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
