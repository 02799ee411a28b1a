# SPDX-License-Identifier: GPL-3.0-or-later
# mumodel_core: errors, configs, command line, HDF5 artefacts, kd-tree, elements.
file(GLOB_RECURSE core_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mumodel_core STATIC ${core_src})
target_include_directories(mumodel_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${HDF5_INCLUDE_DIRS})
target_compile_definitions(mumodel_core PUBLIC MUMODEL_VERSION="${MUMODEL_VERSION}")
target_link_libraries(mumodel_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json CLI11::CLI11
  ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES} OpenSSL::Crypto Threads::Threads)
# The same library over the OpenMPI HDF5, for fe-solve-mpi (one HDF5 per process).
if(MUMODEL_MPI)
  add_library(mumodel_core_mpi STATIC ${core_src})
  target_include_directories(mumodel_core_mpi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${HDF5_MPI_INCLUDE_DIR})
  target_compile_definitions(mumodel_core_mpi PUBLIC MUMODEL_VERSION="${MUMODEL_VERSION}")
  target_link_libraries(mumodel_core_mpi PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json CLI11::CLI11
    ${HDF5_MPI_CXX_LIBRARY} ${HDF5_MPI_C_LIBRARY} MPI::MPI_CXX OpenSSL::Crypto Threads::Threads)
endif()
