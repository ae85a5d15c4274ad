# erodem: one CMake build for every C++ part; `ctest` runs all tests.
# Targets: erodem_coupling (frozen-field library + physics correlations, no LIGGGHTS),
# erodem_foam2h5 + foam2h5 (OpenFOAM case -> field.h5), erodem (LIGGGHTS + plugin styles), tests
# (when BUILD_TESTING is on).
cmake_minimum_required(VERSION 3.18)
project(erodem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "erodem: in-source builds are not supported; use `cmake -S . -B build`.")
endif()

# User commands (compiled and scripted) all end up in build/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# The Debian system interpreter sees Debian's python3-* packages; a python3 earlier on PATH may not.
set(ERODEM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter for erodem's scripts")
# The two Python package roots: cases/ (erodem: case tool, post-processing, report) and
# flowfield_export/ (erodem_gas: the gas side). The command wrappers (cases/python-command.in)
# and the Python tests' ctest registrations put them on PYTHONPATH; no script edits sys.path.
set(ERODEM_PYTHONPATH "${PROJECT_SOURCE_DIR}/cases:${PROJECT_SOURCE_DIR}/flowfield_export")

# --- dependencies (all from Debian packages; scripts/install-deps.sh installs them) ---------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS C CXX)

# Two HDF5 flavours coexist on Debian (serial and openmpi, the latter pulled in by VTK). Only the
# serial one has the C++ API, so pick it explicitly and keep the other out of every process.
set(HDF5_PREFER_PARALLEL FALSE)
set(HDF5_ROOT /usr/lib/x86_64-linux-gnu/hdf5/serial)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
if(HDF5_IS_PARALLEL)
  message(FATAL_ERROR "erodem: found a parallel HDF5 (${HDF5_INCLUDE_DIRS}); the serial one is required")
endif()

# VTK: only the modules that do not link HDF5 (vtkOpenFOAMReader lives in IOGeometry).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOGeometry FiltersCore)

# LIGGGHTS 3.8 from Debian: headers and library, no CMake config shipped.
find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATHS /usr/include/liggghts NO_DEFAULT_PATH)
find_library(LIGGGHTS_LIBRARY NAMES liggghts)
if(NOT LIGGGHTS_INCLUDE_DIR OR NOT LIGGGHTS_LIBRARY)
  message(FATAL_ERROR "erodem: LIGGGHTS headers/library not found (Debian: libliggghts-dev)")
endif()

# Tests (and GTest, which only they use) are built when BUILD_TESTING is on, CTest's convention and
# default; a product build, -DBUILD_TESTING=OFF, needs no libgtest-dev.
option(BUILD_TESTING "Build erodem's tests (needs GTest, Debian: libgtest-dev)" ON)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()

add_subdirectory(coupling)
add_subdirectory(flowfield_export)
add_subdirectory(liggghts_plugins)
add_subdirectory(cases)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(benchmarks)
