// SPDX-License-Identifier: GPL-3.0-or-later
// The `parallel` section of fe-solve's config: how a run under mpirun solves its Newton systems
// with PETSc. Read (and validated) by every run, so one config serves one process or many.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mumodel/config.hpp"

namespace mumodel::mechanics {

enum class ParallelSolver { direct, iterative, pressure_split };
enum class FactorPackage { mumps, superlu_dist, none };  // none: fallback only
// The near-null space GAMG is given: the six rigid-body modes of the whole mesh, or of each
// material's nodes (rigid_modes.hpp; with one material the same as rigid).
enum class NearNull { rigid, rigid_per_material };
// The config's names of the choices (Config::choice, name_of).
extern const std::vector<std::pair<std::string, ParallelSolver>> kParallelSolvers;
extern const std::vector<std::pair<std::string, FactorPackage>> kFactorPackages;  // without none
extern const std::vector<std::pair<std::string, FactorPackage>> kFallbacks;
extern const std::vector<std::pair<std::string, NearNull>> kNearNulls;

// The initialisers are the config's defaults (read_parallel takes them from here).
struct ParallelOptions {
  // direct: a parallel sparse factorisation reused across Newton systems as in a one-process
  // run (GMRES preconditioned by it, refactorised when GMRES is slow); iterative: GMRES with
  // smoothed-aggregation AMG (PETSc GAMG) and the rigid-body near-null space, set up per system;
  // pressure_split: the same GMRES over the Q1-P0 saddle point of the penalty (one pressure per
  // F-bar patch), Schur field split with GAMG on the displacements (pressure_split.hpp).
  ParallelSolver solver = ParallelSolver::direct;
  FactorPackage factor_package = FactorPackage::mumps;  // mumps (LDL^T) or superlu_dist (LU)
  double rtol = 1e-8;         // iterative, pressure_split: relative residual of each solve
  int max_iterations = 1000;  // iterative, pressure_split: Krylov iterations before failing
  // iterative, pressure_split: from this Krylov iteration on (0: never), a solve whose residual,
  // falling on at its mean reduction per iteration over its latest give_up_recent x (iterations so
  // far) iterations, would miss its tolerance at max_iterations is given up (krylov_tolerance.hpp,
  // GiveUpRule), so that the fallback does not wait for max_iterations (docs/parallel.md, "When
  // the iterative solver cannot").
  // 50, not 20: GMRES with GAMG at 192x48x48 crawled for its first 20 iterations (residual 0.84
  // of its start) and then converged steadily in 210; from 20 it was given up and the fallback's
  // factor did not fit (docs/parallel.md, "parallel.give_up_from").
  int give_up_from = 50;
  double give_up_recent = 1.0;
  // pressure_split: the volumetric stiffness left in the displacement block, as a multiple of
  // the muscle's shear modulus 2 (c1 + c2) (penalty_split.hpp, split_penalty).
  double split_keep = 10;
  // iterative, pressure_split: the parallel factorisation (mumps, superlu_dist) a system the
  // iterative solver cannot solve is handed to, as GMRES's preconditioner for the rest of that
  // Newton attempt; "none": the attempt fails and the step is cut back.
  FactorPackage fallback = FactorPackage::mumps;
  // iterative, pressure_split, with a fallback: a Newton attempt that fails with every system
  // solved by the iterative solver (the fallback had not taken it over) is redone from its start
  // with the fallback factorisation for every system before the step is cut back (the step-level
  // last resort).
  bool fallback_retry = true;
  // iterative, pressure_split, fallback mumps: MiB each rank's factorisation may allocate (MUMPS's
  // ICNTL(23)); 0: the machine's available memory at the first fallback over the ranks on it. A
  // factor that does not fit fails at once (MUMPS error -19) and the fallback is off for the
  // rest of the run, instead of the ranks being killed for want of memory.
  double fallback_memory = 0;
  // iterative, pressure_split: GAMG's near-null space (NearNull).
  NearNull near_null = NearNull::rigid;
  std::string petsc_options;  // extra PETSc options, applied last (override the above)
};

ParallelOptions read_parallel(Config& cfg);
// The `parallel` section of the config file at `path`, for the hand-over under mpirun
// (mpi_handover.hpp); nothing when the file cannot be read or is invalid: the run reads it
// again and says what is wrong.
std::optional<ParallelOptions> peek_parallel(const std::string& path);

}  // namespace mumodel::mechanics
