# Coarse graining through erodem (coarsegraining, the parcel contact law, parcel templates, fix
# cfd/frozen with the per-type alpha): parcels vs originals, the reference contact integration of
# ../wear_siem/reference_contact.py, analytic values. See check_coarse_graining.py.
foreach(check contact_law hertz restitution friction pair collisions free_flight spin insertion mpi
              restart restart_alpha errors)
  add_test(NAME plugins_coarse_graining_${check}
           COMMAND ${ERODEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_coarse_graining.py ${check}
                   --erodem $<TARGET_FILE:erodem> --mpirun ${MPIEXEC_EXECUTABLE}
                   --make-field $<TARGET_FILE:make_box_field>)
  set_tests_properties(plugins_coarse_graining_${check} PROPERTIES LABELS fast TIMEOUT 300
                       ENVIRONMENT "${ERODEM_PLUGIN_TEST_ENV}:${CMAKE_CURRENT_SOURCE_DIR}/../wear_siem")
endforeach()
