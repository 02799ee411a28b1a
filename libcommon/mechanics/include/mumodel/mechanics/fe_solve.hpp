// SPDX-License-Identifier: GPL-3.0-or-later
// fe-solve as library calls: the solver config's schema (read_solver_config, which the tool's
// kernel runs on its --config), and the run: read mesh, kappa, activity, material and boundary
// conditions, validate all of it, simulate with checkpoints, and write result.h5 plus its
// ParaView (.pvd/.vtu) and CSV views.
#pragma once
#include <optional>
#include <ostream>
#include <string>

#include "mumodel/config.hpp"
#include "mumodel/mechanics/model.hpp"
#include "mumodel/mechanics/parallel_options.hpp"
#include "mumodel/mechanics/solver.hpp"
#include "mumodel/print_defaults.hpp"

namespace mumodel {
class RunContext;
}

namespace mumodel::mechanics {

enum class TimeGrid { activity, uniform };

// The solver config. The initialisers are its defaults (read_solver_config takes them from here).
struct SolverConfig {
  TimeGrid grid = TimeGrid::activity;
  long long stride = 1;
  double dt = 1e-3, t_start = 0;
  std::optional<double> t_end;
  bool propagate = false;
  double velocity = 4.0;
  NewtonOptions newton;
  ParallelOptions parallel;
  ElementOptions element;
  OutputOptions output;
  bool xdmf = true, failure = true, unit_fractions = true, vtk = true, vtk_binary = true, csv = true;
  long long checkpoint_every = 0;
  std::string checkpoint_path;
  double kappa_tol = 1e-6;
};
SolverConfig read_solver_config(Config& cfg);

// The files of a run besides the solver config (the run context's --config) and -o.
struct FeSolveFiles {
  std::string mesh, kappa, activity, activation, material, bc;
};
struct FeSolveRun {
  FeSolveFiles files;
  bool resume = false, verbose = false;
};

// What --print-defaults prints: the solver config `config` (read by read_solver_config), the
// default material and the BC file's keys, as JSON {"boundary": ..., "config": ..., "material":
// ...} or their schema as a table or Markdown.
void print_fe_solve_defaults(std::ostream& os, const Config& config, DefaultsFormat format);
// The same for the built-in solver config.
void print_fe_solve_defaults(std::ostream& os, DefaultsFormat format);

// The run, with `sc` read from ctx.config(): every input is checked before anything is written;
// checkpoints every N steps, a clean stop on SIGINT/SIGTERM (checkpoint kept, no result) through
// the context's stop flag, and a bit-identical resume. On N ranks every rank calls it.
void run_fe_solve(RunContext& ctx, const SolverConfig& sc, const FeSolveRun& run);

}  // namespace mumodel::mechanics
