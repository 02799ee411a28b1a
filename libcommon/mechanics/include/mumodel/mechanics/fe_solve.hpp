// SPDX-License-Identifier: GPL-3.0-or-later
// fe-solve as a library call: reads mesh, kappa, activity, material, boundary conditions and
// the solver config, validates all of it, runs the simulation with checkpoints, and writes
// result.h5 plus its ParaView (.pvd/.vtu) and CSV views.
#pragma once
#include <ostream>
#include <string>

#include "mumodel/config.hpp"
#include "mumodel/print_defaults.hpp"

namespace mumodel::mechanics {

struct FeSolveArgs {
  std::string mesh, kappa, activity, activation, material, bc, config, output;
  bool resume = false, quiet = false, verbose = false;
};

// The defaults of the solver config, the material and the BC file, for --print-defaults: JSON
// {"boundary": ..., "config": ..., "material": ...}, or their schema as a table or Markdown.
void print_fe_solve_defaults(std::ostream& os, DefaultsFormat format);
void run_fe_solve(const FeSolveArgs& args);

}  // namespace mumodel::mechanics
