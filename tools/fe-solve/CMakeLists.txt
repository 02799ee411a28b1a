# SPDX-License-Identifier: GPL-3.0-or-later
# fe-solve: finite-strain musculotendon mechanics driven by motor-unit activity (Eqs. 1-7), and
# fe-solve-mpi, the build fe-solve hands over to under mpirun (when PETSc is installed).
# The process tuning of the programs that factorise, as objects linked whole into each executable
# (not into the library its tests link): the heap kept (process_tuning.cpp), and for the
# one-process build's sequential MUMPS its one-column GEMM handed to GEMV (blas_one_column.cpp).
add_library(fe_solve_heap OBJECT process_tuning.cpp)
target_include_directories(fe_solve_heap INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
add_library(fe_solve_blas OBJECT blas_one_column.cpp)
target_link_libraries(fe_solve_blas PRIVATE ${CMAKE_DL_LIBS})
add_executable(fe-solve main.cpp)
target_link_libraries(fe-solve PRIVATE mumodel_mechanics fe_solve_heap fe_solve_blas)
if(TARGET mumodel_mechanics_mpi)
  add_executable(fe-solve-mpi mpi_main.cpp)
  target_link_libraries(fe-solve-mpi PRIVATE mumodel_mechanics_mpi fe_solve_heap)
endif()
