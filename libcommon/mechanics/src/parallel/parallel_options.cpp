// SPDX-License-Identifier: GPL-3.0-or-later
// Reads the `parallel` config section (see parallel_options.hpp).
#include "mumodel/mechanics/parallel_options.hpp"

#include "mumodel/errors.hpp"

namespace mumodel::mechanics {

const std::vector<std::pair<std::string, ParallelSolver>> kParallelSolvers = {
    {"direct", ParallelSolver::direct},
    {"iterative", ParallelSolver::iterative},
    {"pressure_split", ParallelSolver::pressure_split}};
const std::vector<std::pair<std::string, FactorPackage>> kFactorPackages = {
    {"mumps", FactorPackage::mumps}, {"superlu_dist", FactorPackage::superlu_dist}};
const std::vector<std::pair<std::string, FactorPackage>> kFallbacks = {
    {"mumps", FactorPackage::mumps},
    {"superlu_dist", FactorPackage::superlu_dist},
    {"none", FactorPackage::none}};
const std::vector<std::pair<std::string, NearNull>> kNearNulls = {
    {"rigid", NearNull::rigid}, {"rigid_per_material", NearNull::rigid_per_material}};

ParallelOptions read_parallel(Config& c) {
  const ParallelOptions d;  // the defaults
  ParallelOptions o;
  o.solver =
      c.choice("solver", d.solver, kParallelSolvers,
               "under mpirun: direct (parallel factorisation, reused as in one-process runs), iterative "
               "(GMRES + PETSc GAMG with the rigid-body near-null space, for meshes a factorisation does "
               "not fit) or pressure_split (GMRES + a Schur field split over displacements and one "
               "pressure per F-bar patch, GAMG on the displacements: iterations that do not grow with "
               "the penalty)");
  o.factor_package = c.choice("factor_package", d.factor_package, kFactorPackages,
                              "direct solver's package: mumps (LDL^T) or superlu_dist (LU)");
  o.rtol = c.number("rtol", d.rtol, Range{0.0, 1.0, true, true}, "1",
                    "iterative, pressure_split: residual over right-hand side of each linear solve");
  o.max_iterations = static_cast<int>(
      c.integer("max_iterations", d.max_iterations, 1, 1000000,
                "iterative, pressure_split: Krylov iterations before the Newton attempt fails"));
  o.give_up_from = static_cast<int>(c.integer(
      "give_up_from", d.give_up_from, 0, 1000000,
      "iterative, pressure_split: from this Krylov iteration on, a solve whose residual, falling on at its "
      "mean reduction per iteration over its latest iterations (give_up_recent), would not reach its "
      "tolerance by max_iterations is given up at once (it fails as one that reached max_iterations: the "
      "fallback takes it, or the step is cut back); 0: never"));
  o.give_up_recent = c.number(
      "give_up_recent", d.give_up_recent, Range{0.0, 1.0, true, false}, "1",
      "iterative, pressure_split: the fraction of a solve's iterations so far, the latest, whose mean rate "
      "give_up_from projects to max_iterations: below 1 it gives up a solve that started well and then "
      "stalls, and spares one that crawled at first (1: the mean rate since the start)");
  o.split_keep =
      c.number("split_keep", d.split_keep, Range::at_least(0), "1",
               "pressure_split: volumetric stiffness k kept in the displacement block, in multiples "
               "of the muscle's shear modulus 2 (c1 + c2): it keeps c k / (c + k) of the penalty c, "
               "the pressures the rest (0: all to the pressures)");
  o.fallback =
      c.choice("fallback", d.fallback, kFallbacks,
               "iterative, pressure_split: a linear solve that fails (max_iterations reached, or the "
               "preconditioner cannot be built) is redone by GMRES preconditioned with this parallel "
               "factorisation, which then serves the rest of that Newton attempt (said on stderr, counted "
               "in the result's parameters.run.fallback; its PETSc options take the prefix -fallback_); "
               "none: the attempt fails and the step is cut back");
  o.fallback_retry = c.boolean(
      "fallback_retry", d.fallback_retry,
      "iterative, pressure_split, with a fallback: a Newton attempt that fails (its residual rises, it "
      "diverges or runs out of newton.max_iterations) with every system solved by the iterative solver is "
      "redone from its start with every system by the fallback factorisation before the step is cut back "
      "(said on stderr, counted in parameters.run.fallback.attempts); false: the step is cut back at once");
  o.fallback_memory = c.number(
      "fallback_memory", d.fallback_memory, Range::at_least(0), "MiB",
      "iterative, pressure_split, fallback mumps: memory each rank's fallback factorisation may take (MUMPS "
      "ICNTL(23)); a factor that needs more fails at once and the fallback is off for the rest of the run "
      "(said on stderr); 0: the machine's available memory at the first fallback shared by its ranks "
      "(-fallback_mat_mumps_icntl_23 in petsc_options overrides it, 0 there: no limit)");
  o.near_null = c.choice("near_null", d.near_null, kNearNulls,
                         "iterative, pressure_split: GAMG's near-null space: rigid (the six rigid-body modes "
                         "of the whole mesh) or "
                         "rigid_per_material (six for each material's nodes, a node where materials meet in "
                         "the stiffest; with one "
                         "material the same as rigid)");
  o.petsc_options =
      c.string("petsc_options", d.petsc_options, {},
               "more PETSc options, e.g. \"-ksp_monitor -pc_gamg_threshold 0.02\", applied after "
               "the above (they override them; the PETSC_OPTIONS environment variable is read too)");
  return o;
}

std::optional<ParallelOptions> peek_parallel(const std::string& path) {
  try {
    Config cfg = Config::from_file(path);
    Config p = cfg.child("parallel");
    return read_parallel(p);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace mumodel::mechanics
