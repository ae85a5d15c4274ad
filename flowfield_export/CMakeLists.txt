# flowfield_export/: from a case spec to field.h5.
#   casegen/ - erodem-case: templates, pipe-bend blockMesh O-grid, STL walls, OpenFOAM setup, stages
#   foam2h5/ - OpenFOAM case -> field.h5 (vtkOpenFOAMReader + the schema writer in coupling/field)
add_subdirectory(casegen)
add_subdirectory(foam2h5)
