// SPDX-License-Identifier: GPL-3.0-or-later
// fe-solve's command line, shared by the one-process tool (main.cpp) and its MPI build
// (mpi_main.cpp), so that both take the same arguments.
#pragma once
#include <functional>
#include <iostream>
#include <memory>

#include "mumodel/cli.hpp"
#include "mumodel/mechanics/fe_solve.hpp"

namespace mumodel {

inline const char* kFeSolveDescription =
    "Quasi-static finite-strain musculotendon mechanics (Eqs. 1-7) driven by motor-unit activity; "
    "under mpirun the same run on N ranks with PETSc (config section 'parallel')";

inline std::function<void()> fe_solve_cli(CLI::App& app) {
  auto a = std::make_shared<mechanics::FeSolveArgs>();
  auto common = std::make_shared<CommonOptions>();
  app.add_option("--mesh", a->mesh, "mesh artefact with fibre_direction and gamma (mesh.h5)");
  app.add_option("--kappa", a->kappa, "motor-unit fractions at fe-solve's quadrature points (kappa.h5)");
  app.add_option("--activity", a->activity, "motor-unit activities alpha_i(t) (activity.h5)");
  app.add_option("--activation", a->activation,
                 "alpha_m at the quadrature points over time, in place of --kappa and --activity "
                 "(activation.h5 of mu-activity fibres)");
  app.add_option("--material", a->material,
                 "material JSON: one muscle material, or a law per cell set ({\"materials\": [{\"sets\": [...], "
                 "\"law\": \"muscle\" or \"bone\", ...}]}); omitted: the built-in defaults, see --print-defaults");
  app.add_option("--bc", a->bc, "boundary-condition JSON: fixed, prescribed, traction, sliding, reactions");
  add_common(app, *common, kOutput | kConfig | kQuiet | kPrintDefaults, false);
  app.add_flag("--resume", a->resume, "continue from the last checkpoint of this run (checkpoint.every > 0)");
  app.add_flag("-v,--verbose", a->verbose, "print every Newton iteration's residual and how its system was solved");
  return [a, common]() {
    if (common->print_defaults) {
      mechanics::print_fe_solve_defaults(std::cout, defaults_format(*common));
      return;
    }
    a->config = common->config;
    a->output = common->output;
    a->quiet = common->quiet;
    mechanics::run_fe_solve(*a);
  };
}

}  // namespace mumodel
