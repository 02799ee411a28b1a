// SPDX-License-Identifier: GPL-3.0-or-later
// fe-solve's kernel, shared by the one-process tool (main.cpp) and its MPI build (mpi_main.cpp),
// so that both take the same arguments. The kernel reads the solver config (--config); the
// material and boundary-condition files are inputs the run reads with the mesh they refer to.
#pragma once
#include <functional>
#include <iostream>
#include <memory>

#include "mumodel/kernel.hpp"
#include "mumodel/mechanics/fe_solve.hpp"

namespace mumodel {

inline const char* kFeSolveDescription =
    "Quasi-static finite-strain musculotendon mechanics (Eqs. 1-7) driven by motor-unit activity; "
    "under mpirun the same run on N ranks with PETSc (config section 'parallel')";

class FeSolveKernel : public Kernel {
 public:
  unsigned common_options() const override { return kOutput | kConfig | kQuiet | kPrintDefaults; }
  void declare(CLI::App& app) override {
    app.add_option("--mesh", r_.files.mesh, "mesh artefact with fibre_direction and gamma (mesh.h5)");
    app.add_option("--kappa", r_.files.kappa,
                   "motor-unit fractions at fe-solve's quadrature points (kappa.h5)");
    app.add_option("--activity", r_.files.activity, "motor-unit activities alpha_i(t) (activity.h5)");
    app.add_option("--activation", r_.files.activation,
                   "alpha_m at the quadrature points over time, in place of --kappa and --activity "
                   "(activation.h5 of mu-activity fibres)");
    app.add_option(
        "--material", r_.files.material,
        "material JSON: one muscle material, or a law per cell set ({\"materials\": [{\"sets\": [...], "
        "\"law\": \"muscle\" or \"bone\", ...}]}); omitted: the built-in defaults, see --print-defaults");
    app.add_option("--bc", r_.files.bc,
                   "boundary-condition JSON: fixed, prescribed, traction, sliding, reactions");
    app.add_flag("--resume", r_.resume,
                 "continue from the last checkpoint of this run (checkpoint.every > 0)");
    app.add_flag("-v,--verbose", r_.verbose,
                 "print every Newton iteration's residual and how its system was solved");
  }
  void configure(Config& cfg, const CommonOptions&) override { sc_ = mechanics::read_solver_config(cfg); }
  // The solver config and the material, the two parameter files.
  void print_defaults(std::ostream& os, const Config& cfg, DefaultsFormat format) const override {
    mechanics::print_fe_solve_defaults(os, cfg, format);
  }
  // The inputs first, in this order, then -o (the kernel checks its folder).
  void check_usage(const RunContext& ctx) const override {
    require_input(!r_.files.mesh.empty(), "no mesh given (--mesh mesh.h5)");
    require_input(!r_.files.bc.empty(), "no boundary conditions given (--bc bc.json)");
    require_input(!ctx.output().empty(), "no output given (-o result.h5)");
  }
  void run(RunContext& ctx) override { mechanics::run_fe_solve(ctx, sc_, r_); }

 private:
  mechanics::FeSolveRun r_;
  mechanics::SolverConfig sc_;
};

inline std::function<void()> fe_solve_cli(CLI::App& app) {
  return attach_kernel(app, "fe-solve", std::make_shared<FeSolveKernel>());
}

}  // namespace mumodel
