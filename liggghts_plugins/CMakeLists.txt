# liggghts_plugins/: erodem's LIGGGHTS styles (library erodem_plugins) and the `erodem` executable.
#
# Building against Debian's LIGGGHTS 3.8 headers (details: research/liggghts_hooks.md section 2):
# - the style_{surface,normal,tangential,cohesion,rolling}_model.h headers are not installed;
#   they are generated below from the installed model headers into the build tree;
# - no SUPERQUADRIC_ACTIVE_FLAG / NONSPHERICAL_ACTIVE_FLAG / LIGGGHTS_DEBUG: they change class
#   layouts, and Debian's library was built without them (checked below);
# - LAMMPS_VTK only on sources that include dump_*vtk / dump_mesh headers (ERODEM_VTK_SOURCES).

# --- generated contact-model style headers --------------------------------------------------------
set(ERODEM_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(ERODEM_MODEL_STYLE_HEADERS)
foreach(kind surface normal tangential cohesion rolling)
  list(APPEND ERODEM_MODEL_STYLE_HEADERS ${ERODEM_GENERATED_DIR}/style_${kind}_model.h)
endforeach()
add_custom_command(
  OUTPUT ${ERODEM_MODEL_STYLE_HEADERS}
  COMMAND ${CMAKE_COMMAND} -DLIGGGHTS_INCLUDE_DIR=${LIGGGHTS_INCLUDE_DIR}
          -DOUTPUT_DIR=${ERODEM_GENERATED_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/generate_model_styles.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/generate_model_styles.cmake
  COMMENT "Generating LIGGGHTS contact-model style headers from ${LIGGGHTS_INCLUDE_DIR}"
  VERBATIM)
add_custom_target(erodem_model_styles DEPENDS ${ERODEM_MODEL_STYLE_HEADERS})

# --- plugin library --------------------------------------------------------------------------------
# Every style is a <kind>_<name>.{h,cpp} pair (plus any helper sources) in this directory: all
# *.cpp except the executable's own two go into the library, so adding a style needs no edit here.
file(GLOB ERODEM_STYLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM ERODEM_STYLE_SOURCES
     ${CMAKE_CURRENT_SOURCE_DIR}/erodem_main.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/error_without_tips.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/atom_style_interposition.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/coarse_graining_interposition.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/style_registry.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/erodem_styles.cpp)
# Sources that include LIGGGHTS' VTK dump headers (none yet) go here, they need -DLAMMPS_VTK.
set(ERODEM_VTK_SOURCES)

add_library(erodem_plugins STATIC
  style_registry.cpp
  erodem_styles.cpp
  ${ERODEM_STYLE_SOURCES})
add_dependencies(erodem_plugins erodem_model_styles)
target_include_directories(erodem_plugins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(erodem_plugins SYSTEM PUBLIC ${ERODEM_GENERATED_DIR} ${LIGGGHTS_INCLUDE_DIR})
target_link_libraries(erodem_plugins PUBLIC ${LIGGGHTS_LIBRARY} MPI::MPI_CXX)
# Styles use the frozen field, the physics correlations, the contact geometry and the
# superquadric geometry (coupling/).
target_link_libraries(erodem_plugins PUBLIC erodem_field erodem_physics erodem_contact
                      erodem_superquadric)
target_compile_options(erodem_plugins PRIVATE -Wall -Wextra)
if(ERODEM_VTK_SOURCES)
  set_source_files_properties(${ERODEM_VTK_SOURCES} PROPERTIES COMPILE_DEFINITIONS LAMMPS_VTK)
endif()
# Guard against ABI-changing defines leaking in from the environment or a parent scope.
foreach(flag SUPERQUADRIC_ACTIVE_FLAG NONSPHERICAL_ACTIVE_FLAG LIGGGHTS_DEBUG)
  if("${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${CMAKE_BUILD_TYPE}}" MATCHES "${flag}")
    message(FATAL_ERROR "erodem: -D${flag} changes LIGGGHTS class layouts; Debian's library has none")
  endif()
endforeach()

# --- the executable --------------------------------------------------------------------------------
# Two files replace library symbols by interposition and must be in the executable itself (a
# static-library member would not be linked: nothing in erodem references them):
# error_without_tips.cpp LIGGGHTS' error functions, atom_style_interposition.cpp
# LAMMPS_NS::Atom::new_avec (atom_style superquadric), coarse_graining_interposition.cpp
# PropertyRegistry::init/connect and Error::cg (the parcel contact law).
add_executable(erodem erodem_main.cpp error_without_tips.cpp atom_style_interposition.cpp
               coarse_graining_interposition.cpp)
target_link_libraries(erodem PRIVATE erodem_plugins ${CMAKE_DL_LIBS})
target_compile_options(erodem PRIVATE -Wall -Wextra)
