# tests/dem: the dem and post stages of erodem-case (Python unittest, one ctest per module).
#   contact_calibration: a 150 um sphere on the generated wall (facet or valley edge) feels k_n = 2100 N/m, e = 0.8
#   small_ubend: a coarse, short U-bend through every stage; particles leave, mass balance of
#                independent counts exact, particles lost through a hole cut in the wall counted
#   bad_params: named errors for bad [particles]/[dem] values
#   resume: a stopped dem stage resumes from its restart files
#   coarse_graining_case: particles.coarse_graining in the script, a study sweep, a small U-bend of parcels
# Timeout 600 s (test_resume 1200 s): test_resume took 150 s at load ~9 and 256 s at load ~13 on
# the shared 2 cores, before its wall-clock and feed-end cases (one more dem run, two resumes).
set(ERODEM_DEM_TESTS test_contact_calibration test_small_ubend test_bad_params test_resume
    test_coarse_graining_case)
foreach(t IN LISTS ERODEM_DEM_TESTS)
  add_test(NAME dem_${t} COMMAND ${ERODEM_PYTHON} -m unittest -v ${t}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(dem_${t} PROPERTIES LABELS fast TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${ERODEM_PYTHONPATH}:${ERODEM_TEST_SUPPORT}:${CMAKE_CURRENT_SOURCE_DIR};ERODEM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endforeach()
set_tests_properties(dem_test_resume PROPERTIES TIMEOUT 1200)
