# SPDX-License-Identifier: GPL-3.0-or-later
# fe-solve: finite-strain musculotendon mechanics driven by motor-unit activity (Eqs. 1-7), and
# fe-solve-mpi, the build fe-solve hands over to under mpirun (when PETSc is installed).
add_executable(fe-solve main.cpp)
target_link_libraries(fe-solve PRIVATE mumodel_mechanics)
if(TARGET mumodel_mechanics_mpi)
  add_executable(fe-solve-mpi mpi_main.cpp)
  target_link_libraries(fe-solve-mpi PRIVATE mumodel_mechanics_mpi)
endif()
