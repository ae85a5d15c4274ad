# foam2h5: OpenFOAM case -> field.h5. VTK (vtkOpenFOAMReader, IOGeometry: no HDF5 inside) reads
# the case; erodem_field writes the file with the serial HDF5, the only HDF5 in the process.
add_executable(foam2h5
  main.cpp
  case_files.cpp
  field_summary.cpp
  foam_case_reader.cpp
  vorticity.cpp
  vtk_messages.cpp)
target_link_libraries(foam2h5 PRIVATE erodem_field VTK::CommonCore VTK::CommonDataModel
  VTK::IOGeometry)
target_compile_definitions(foam2h5 PRIVATE ERODEM_VERSION="${PROJECT_VERSION}")
target_compile_options(foam2h5 PRIVATE -Wall -Wextra)
vtk_module_autoinit(TARGETS foam2h5 MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry)
