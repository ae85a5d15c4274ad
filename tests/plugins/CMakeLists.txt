# tests/plugins: the erodem executable and the plugin styles (liggghts_plugins/).
find_program(ERODEM_STOCK_LIGGGHTS liggghts PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(ERODEM_CLI_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/erodem_cli_checks.py)
foreach(check stock mpi help)
  add_test(NAME plugins_erodem_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_CLI_CHECKS} ${check} --erodem $<TARGET_FILE:erodem>
                   --liggghts ${ERODEM_STOCK_LIGGGHTS} --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_erodem_${check} PROPERTIES LABELS fast TIMEOUT 120)
endforeach()

# Synthetic linear gas fields (uniform flow + simple shear) for the fix cfd/frozen tests.
add_executable(make_box_field make_box_field.cpp)
target_link_libraries(make_box_field PRIVATE erodem_field)

# fix cfd/frozen: single particles in those fields vs analytic / independently computed solutions.
set(ERODEM_CFD_FROZEN_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/cfd_frozen_checks.py)
foreach(check relax_stokes relax_schiller settling outside shear_lift magnus spin_decay mpi restart
              every_relax every_mpi every_restart errors doc)
  add_test(NAME plugins_cfd_frozen_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_CFD_FROZEN_CHECKS} ${check} --erodem $<TARGET_FILE:erodem>
                   --make-field $<TARGET_FILE:make_box_field> --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_cfd_frozen_${check} PROPERTIES LABELS fast TIMEOUT 120)
endforeach()

add_subdirectory(wear_siem)  # fix wear/siem

# atom_style superquadric, its set keywords and fix nve/superquadric: analytic rigid-body references,
# MPI, restart, dump columns and bad input (superquadric_checks.py).
set(ERODEM_SUPERQUADRIC_CHECKS ${CMAKE_CURRENT_SOURCE_DIR}/superquadric_checks.py)
foreach(check binding dump top flip mpi restart errors)
  add_test(NAME plugins_superquadric_${check}
           COMMAND ${ERODEM_PYTHON} ${ERODEM_SUPERQUADRIC_CHECKS} ${check} --erodem $<TARGET_FILE:erodem>
                   --liggghts ${ERODEM_STOCK_LIGGGHTS} --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(plugins_superquadric_${check} PROPERTIES LABELS fast TIMEOUT 180)
endforeach()
