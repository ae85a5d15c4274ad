# flowfield_export/: from a case's values to field.h5.
#   erodem_gas/ - Python package: bend geometry, blockMesh O-grid, STL walls, OpenFOAM dictionaries
#                 and the mesh / cfd / export stages (run by erodem-case; its wrapper is built by
#                 cases/CMakeLists.txt from the one template of the Python commands)
#   foam2h5/    - OpenFOAM case -> field.h5 (vtkOpenFOAMReader + the schema writer in coupling/field)
add_subdirectory(foam2h5)
