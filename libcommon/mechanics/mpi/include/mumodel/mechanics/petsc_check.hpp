// SPDX-License-Identifier: GPL-3.0-or-later
// The PETSc error check of the MPI solvers of Eq. 1's Newton systems (petsc_system, pressure_split).
#pragma once
#include <petscsys.h>

#include <cstdio>

namespace mumodel::mechanics::petsc {

// A PETSc error may be one rank's alone (memory, a bad option): the others would wait for it in
// the next collective call, so every rank is stopped.
inline void check(PetscErrorCode e, const char* what) {
  if (e == 0) return;
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  std::fprintf(stderr, "fe-solve: error: rank %d: PETSc: %s failed (error code %d); stopping every rank\n", rank,
               what, static_cast<int>(e));
  MPI_Abort(PETSC_COMM_WORLD, 1);
}

}  // namespace mumodel::mechanics::petsc
