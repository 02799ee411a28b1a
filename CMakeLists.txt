# SPDX-License-Identifier: GPL-3.0-or-later
# mumodel: motor-unit-enriched skeletal-muscle models as a pipeline of small tools.
cmake_minimum_required(VERSION 3.20)
project(mumodel VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

option(MUMODEL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
# Per-test time limit [s] of ctest; sanitized code runs several times slower.
set(MUMODEL_TEST_TIMEOUT 600)
if(MUMODEL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  set(MUMODEL_TEST_TIMEOUT 2400)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The serial HDF5, asked for explicitly: installing libhdf5-openmpi-dev (for PETSc) switches
# Debian's default hdf5.pc to the MPI build, which the one-process tools must not link.
set(HDF5_PREFER_PARALLEL FALSE)
set(HDF5_C_COMPILER_EXECUTABLE /usr/bin/h5cc CACHE FILEPATH "serial HDF5 compiler wrapper")
find_package(HDF5 REQUIRED COMPONENTS C CXX)
if(HDF5_IS_PARALLEL)
  message(FATAL_ERROR "found a parallel HDF5 (${HDF5_C_LIBRARIES}); the tools need the serial one (libhdf5-dev)")
endif()
# fe-solve's MPI build (fe-solve-mpi): PETSc, OpenMPI and the OpenMPI HDF5, when installed.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(PETSC IMPORTED_TARGET PETSc)
endif()
find_package(MPI COMPONENTS C CXX)
find_path(HDF5_MPI_INCLUDE_DIR hdf5.h PATHS /usr/include/hdf5/openmpi NO_DEFAULT_PATH)
find_library(HDF5_MPI_C_LIBRARY hdf5 PATHS /usr/lib/x86_64-linux-gnu/hdf5/openmpi NO_DEFAULT_PATH)
find_library(HDF5_MPI_CXX_LIBRARY hdf5_cpp PATHS /usr/lib/x86_64-linux-gnu/hdf5/openmpi NO_DEFAULT_PATH)
find_library(METIS_LIBRARY metis)
find_path(METIS_INCLUDE_DIR metis.h)
# ON (the default, what `make deps` installs and CI builds): a missing optional part is a configure
# error, so that no test of it is silently left out or skipped. OFF builds what the installed
# packages allow; the tests of the rest then report as skipped or are not registered.
option(MUMODEL_REQUIRE_ALL_DEPS "Fail the configure (and the tests) when fe-solve-mpi, ParaView's pvbatch, gmsh or Python's h5py is missing" ON)
function(mumodel_missing what)
  if(MUMODEL_REQUIRE_ALL_DEPS)
    message(FATAL_ERROR "${what}; install the packages with `make deps`, or configure with "
                        "-DMUMODEL_REQUIRE_ALL_DEPS=OFF to build and test without it")
  endif()
  message(STATUS "${what} (MUMODEL_REQUIRE_ALL_DEPS=OFF)")
endfunction()
if(PETSC_FOUND AND MPI_FOUND AND HDF5_MPI_INCLUDE_DIR AND HDF5_MPI_C_LIBRARY AND HDF5_MPI_CXX_LIBRARY)
  set(MUMODEL_MPI ON)
  message(STATUS "fe-solve-mpi: PETSc ${PETSC_VERSION}, MPI ${MPI_CXX_VERSION}, ${HDF5_MPI_C_LIBRARY}")
else()
  set(MUMODEL_MPI OFF)
  mumodel_missing("fe-solve-mpi not built: needs petsc-dev, libopenmpi-dev and libhdf5-openmpi-dev")
endif()
find_program(MUMODEL_GMSH gmsh)
if(NOT MUMODEL_GMSH)
  mumodel_missing("gmsh not found: the mesh import and own-muscle tests need it (package gmsh)")
endif()
# Third-party surfaces a few tests and a benchmark read (ArtiSynth dynjaw's jaw, BodyParts3D's
# masseters): their licences keep them out of the repository. The folder holds artisynth-dynjaw/
# and bodyparts3d/; left empty, those tests report as skipped, naming this variable.
# Default: the environment's MUMODEL_DATA_DIR, else the data folder beside the checkout if there is one.
set(_mumodel_data_default "$ENV{MUMODEL_DATA_DIR}")
get_filename_component(_mumodel_parent "${CMAKE_SOURCE_DIR}" DIRECTORY)
if(_mumodel_data_default STREQUAL "" AND EXISTS "${_mumodel_parent}/shared/data")
  set(_mumodel_data_default "${_mumodel_parent}/shared/data")
endif()
set(MUMODEL_DATA_DIR "${_mumodel_data_default}" CACHE PATH
  "Folder with the third-party surfaces some tests read (artisynth-dynjaw/, bodyparts3d/)")
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)

set(MUMODEL_VERSION ${PROJECT_VERSION})
# What every test executable is told: where the tools, sources and data are, and whether a missing
# optional part fails a test (MUMODEL_REQUIRE_ALL_DEPS) or skips it.
set(MUMODEL_TEST_DEFS
  MUMODEL_BIN="${CMAKE_BINARY_DIR}/bin"
  MUMODEL_SOURCE="${CMAKE_SOURCE_DIR}"
  MUMODEL_TESTDATA="${CMAKE_SOURCE_DIR}/testdata"
  MUMODEL_DATA_DIR="${MUMODEL_DATA_DIR}"
  MUMODEL_REQUIRE_ALL_DEPS=$<BOOL:${MUMODEL_REQUIRE_ALL_DEPS}>)
enable_testing()

add_subdirectory(libcommon)

# Every folder under tools/ with a CMakeLists.txt is one tool.
file(GLOB tool_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tools/*)
set(tool_names)
foreach(dir ${tool_dirs})
  if(EXISTS ${dir}/CMakeLists.txt AND EXISTS ${dir}/main.cpp)
    add_subdirectory(${dir})
    get_filename_component(name ${dir} NAME)
    list(APPEND tool_names ${name})
  endif()
endforeach()
# The tools' 30-odd files each include CLI11 and nlohmann-json through cli.hpp and config.hpp;
# one precompiled header, built by inspect and reused by the others, saves each about 2 s of
# parsing. (fe-solve-mpi, compiled with MPI's flags, parses them itself.)
target_precompile_headers(inspect PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Dense> <algorithm>
  <cmath> <functional> <map> <string> <vector>)
list(REMOVE_ITEM tool_names inspect)
foreach(name ${tool_names})
  target_precompile_headers(${name} REUSE_FROM inspect)
endforeach()

# make install PREFIX=...: the tools (fe-solve-mpi beside fe-solve, where fe-solve looks for it),
# the Python package, the docs, the examples and the cuboid demo study. Relocatable: the tools
# link no library of this project dynamically and find nothing by an absolute path.
include(GNUInstallDirs)
install(TARGETS inspect ${tool_names} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET fe-solve-mpi)
  install(TARGETS fe-solve-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# Debian's python3 searches <prefix>/lib/python3.X/dist-packages for prefix /usr/local; other
# prefixes add it to PYTHONPATH (docs/install.md).
find_program(MUMODEL_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(py_dir lib/python3/dist-packages)
if(MUMODEL_DEBIAN_PYTHON)
  execute_process(COMMAND ${MUMODEL_DEBIAN_PYTHON} -c "import sys; print('python%d.%d' % sys.version_info[:2])"
    OUTPUT_VARIABLE py_version OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(py_dir lib/${py_version}/dist-packages)
endif()
set(MUMODEL_PYTHON_INSTALL_DIR ${py_dir} CACHE STRING "where make install puts the Python package (below the prefix)")
install(DIRECTORY python/mumodel DESTINATION ${MUMODEL_PYTHON_INSTALL_DIR} PATTERN __pycache__ EXCLUDE)
install(DIRECTORY python/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mumodel/examples/python
  PATTERN __pycache__ EXCLUDE)
install(FILES README.md LICENSE CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY pipelines/cuboid DESTINATION ${CMAKE_INSTALL_DATADIR}/mumodel/pipelines PATTERN out EXCLUDE)
install(PROGRAMS scripts/atomic_out.sh scripts/atomic_write.py DESTINATION ${CMAKE_INSTALL_DATADIR}/mumodel/scripts)

add_subdirectory(tests)
option(MUMODEL_FUZZ "Build libFuzzer targets (clang only)" OFF)
if(MUMODEL_FUZZ AND EXISTS ${CMAKE_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
