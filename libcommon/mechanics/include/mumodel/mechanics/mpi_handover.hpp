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

// Runs `exe` with `argv` as a child of this process (the one mpirun started) and returns the
// exit status mpirun should see: the child's own, or 1 if a signal ended it (mpirun would
// report 128 + the signal for a killed rank, and the run failed at runtime, not on its input).
// SIGTERM, SIGINT, SIGHUP and SIGQUIT reach the child; the child is killed if this process
// dies, so no rank outlives its supervisor. Returns 2 if `exe` cannot be started.
int run_supervised(const std::string& exe, char** argv, const std::string& tool);

}  // namespace mumodel::mechanics
