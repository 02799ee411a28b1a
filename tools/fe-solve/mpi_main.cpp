// SPDX-License-Identifier: GPL-3.0-or-later
// fe-solve's MPI build (started by fe-solve under mpirun): the same command line on every rank.
// Bad input is found identically on every rank before any work (exit 2, reported once); a
// failure on one rank alone (out of memory, a PETSc error) aborts them all with exit 1.
#include <petscsys.h>

#include <cstdio>
#include <new>

#include "fe_solve_cli.hpp"
#include "mumodel/errors.hpp"
#include "process_tuning.hpp"

int main(int argc, char** argv) {
  using namespace mumodel;
  if (PetscInitializeNoArguments() != 0) {
    std::fprintf(stderr, "fe-solve: error: PETSc/MPI could not be initialised\n");
    return 1;
  }
  fe_solve::keep_freed_memory();
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  // Input errors and convergence failures happen on every rank alike: rank 0 reports them.
  if (rank != 0) std::cerr.setstate(std::ios::badbit), std::cout.setstate(std::ios::badbit);
  const int rc = run_tool("fe-solve", kFeSolveDescription, argc, argv, [rank](CLI::App& app) {
    auto action = fe_solve_cli(app);
    return [action, rank]() {
      try {
        action();
      } catch (const InputError&) {
        throw;
      } catch (const RuntimeError&) {
        throw;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "fe-solve: error: rank %d: %s; stopping every rank\n", rank, e.what());
        MPI_Abort(PETSC_COMM_WORLD, 1);
      }
    };
  });
  PetscFinalize();
  return rc;
}
