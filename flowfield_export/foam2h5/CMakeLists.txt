# foam2h5: OpenFOAM case -> field.h5. VTK (vtkOpenFOAMReader, IOGeometry: no HDF5 inside) reads
# the case; erodem_field writes the file with the serial HDF5, the only HDF5 in the process.
# All of it but main.cpp is the library erodem_foam2h5, which the command and the tests link (the
# tests call compute_vorticity directly), so each source is compiled once.
add_library(erodem_foam2h5 STATIC
  case_files.cpp
  field_summary.cpp
  foam_case_reader.cpp
  vorticity.cpp
  vtk_messages.cpp)
target_include_directories(erodem_foam2h5 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(erodem_foam2h5 PUBLIC erodem_field
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry)
target_compile_options(erodem_foam2h5 PRIVATE -Wall -Wextra)
vtk_module_autoinit(TARGETS erodem_foam2h5 MODULES VTK::CommonCore VTK::CommonDataModel
  VTK::IOGeometry)

add_executable(foam2h5 main.cpp)
target_link_libraries(foam2h5 PRIVATE erodem_foam2h5)
target_compile_definitions(foam2h5 PRIVATE ERODEM_VERSION="${PROJECT_VERSION}")
target_compile_options(foam2h5 PRIVATE -Wall -Wextra)
