# SPDX-License-Identifier: GPL-3.0-or-later
# mumodel_mechanics: constitutive law, F-bar kernels, assembly, Newton solver, result artefact.
# Sources by concern: physics/ (material, kernels, supports), newton/ (Newton's method and the
# one-process Newton system), linalg/ (linear solvers), parallel/ (partitions, the MPI hand-over),
# io/ (configs, the result and checkpoint, the driver). The public headers stay in include/.
file(GLOB_RECURSE mech_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The one-process linear solvers; fe-solve-mpi has PETSc's in their place (mpi/src).
set(serial_src)
foreach(f linalg/linear_solver linalg/reused_factorisation linalg/flexible_gmres newton/serial_system)
  list(APPEND serial_src ${CMAKE_CURRENT_SOURCE_DIR}/src/${f}.cpp)
endforeach()
# The physics and Newton's method are the same code in both builds and include neither HDF5 nor
# MPI (they reach both through core's interfaces), so they are compiled once for both libraries.
set(shared_src ${mech_src})
list(REMOVE_ITEM shared_src ${serial_src})
add_library(mumodel_mechanics_objects OBJECT ${shared_src})
target_include_directories(mumodel_mechanics_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${METIS_INCLUDE_DIR})
target_link_libraries(mumodel_mechanics_objects PUBLIC mumodel_core_objects)

add_library(mumodel_mechanics STATIC ${serial_src} $<TARGET_OBJECTS:mumodel_mechanics_objects>)
target_include_directories(mumodel_mechanics PRIVATE ${METIS_INCLUDE_DIR})
target_link_libraries(mumodel_mechanics PRIVATE ${METIS_LIBRARY})
target_include_directories(mumodel_mechanics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(lib cholmod umfpack amd colamd camd ccolamd suitesparseconfig)
  find_library(SS_${lib} ${lib} REQUIRED)
  list(APPEND suitesparse_libs ${SS_${lib}})
endforeach()
# MUMPS, sequential build (Debian libmumps-seq-dev): its headers sit beside the MPI build's; its
# own mpi.h, which maps the few MPI calls MUMPS makes to serial ones, is in mumps_seq/.
find_path(MUMPS_INCLUDE_DIR dmumps_c.h REQUIRED)
find_path(MUMPS_SEQ_INCLUDE_DIR mpi.h PATHS /usr/include/mumps_seq NO_DEFAULT_PATH REQUIRED)
foreach(lib dmumps_seq smumps_seq mumps_common_seq mpiseq_seq pord_seq)
  find_library(MUMPS_${lib} ${lib} REQUIRED)
  list(APPEND mumps_libs ${MUMPS_${lib}})
endforeach()
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
target_include_directories(mumodel_mechanics PUBLIC ${SUITESPARSE_INCLUDE_DIR})
target_include_directories(mumodel_mechanics PRIVATE ${MUMPS_INCLUDE_DIR} ${MUMPS_SEQ_INCLUDE_DIR})
target_link_libraries(mumodel_mechanics PUBLIC mumodel_core ${suitesparse_libs} ${mumps_libs} ${LAPACK_LIBRARIES}
  ${BLAS_LIBRARIES} ${CMAKE_DL_LIBS})

# The MPI build: the same physics and Newton method, PETSc in place of the one-process solvers.
if(MUMODEL_MPI)
  file(GLOB petsc_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/src/*.cpp)
  add_library(mumodel_mechanics_mpi STATIC ${petsc_src} $<TARGET_OBJECTS:mumodel_mechanics_objects>)
  target_include_directories(mumodel_mechanics_mpi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    ${CMAKE_CURRENT_SOURCE_DIR}/mpi/include PRIVATE ${METIS_INCLUDE_DIR})
  target_link_libraries(mumodel_mechanics_mpi PUBLIC mumodel_core_mpi PkgConfig::PETSC MPI::MPI_CXX
    ${METIS_LIBRARY} ${CMAKE_DL_LIBS})
endif()
