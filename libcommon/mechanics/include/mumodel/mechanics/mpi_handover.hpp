// SPDX-License-Identifier: GPL-3.0-or-later
// When the one-process fe-solve, started by mpirun, hands over to its MPI build: on more than
// one rank, or on one rank when the config asks for the iterative (PETSc GAMG) solver. On one
// rank the direct path stays in this process: PETSc's double-precision factorisation would only
// be slower than the one-process single-precision one.
#pragma once
#include <string>

namespace mumodel::mechanics {

// The number of ranks mpirun (Open MPI, MPICH/Hydra, PMIx) started, 0 when not started by one.
int launched_ranks();

// Whether fe-solve with these arguments must run in its MPI build.
bool needs_mpi_build(int argc, char** argv);

}  // namespace mumodel::mechanics
