// SPDX-License-Identifier: GPL-3.0-or-later
// fe-solve: mesh.h5 + kappa.h5 + activity.h5 + material and boundary conditions -> result.h5
// (+ .pvd/.vtu, .forces.csv); quasi-static total-Lagrangian mechanics of Eqs. 1-7. Started by
// mpirun on several ranks (or for the iterative solver), it hands over to its MPI build
// (fe-solve-mpi beside it), which links PETSc, MPI and the parallel HDF5 that cannot share a
// process with this one's serial MUMPS and HDF5. It runs as that build's supervisor, so that a
// rank killed by a signal ends the run with exit 1.
#include <filesystem>

#include "fe_solve_cli.hpp"
#include "mumodel/mechanics/mpi_handover.hpp"
#include "process_tuning.hpp"

int main(int argc, char** argv) {
  using namespace mumodel;
  if (mechanics::needs_mpi_build(argc, argv)) {
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return mechanics::run_supervised((self.parent_path() / "fe-solve-mpi").string(), argv, "fe-solve");
  }
  fe_solve::keep_freed_memory();
  return run_kernel("fe-solve", kFeSolveDescription, std::make_unique<FeSolveKernel>(), argc, argv);
}
