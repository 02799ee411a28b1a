// SPDX-License-Identifier: GPL-3.0-or-later
// The whole motor-unit pool: discharge trains, A2max per unit and alpha_i(t) (Eqs. 14-15), units
// integrated independently in worker threads, with checkpoints every N units and resume.
#pragma once
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "mumodel/activity.hpp"
#include "mumodel/activity/settings.hpp"

namespace mumodel::activity {

struct RunOptions {
  std::uint64_t seed = 1;
  int threads = 1;
  std::string checkpoint;        // path of the checkpoint file (empty: none)
  std::string fingerprint;       // identifies the configuration a checkpoint belongs to
  bool resume = false;           // continue from `checkpoint` when it exists
  const std::atomic<int>* stop = nullptr;  // set (to the signal number) to stop after the running units
  bool quiet = true;
};

struct PoolResult {
  Activity activity;
  std::vector<double> a2max;          // per unit
  std::vector<SolverStats> stats;     // per unit (zero for units taken from a checkpoint)
  int resumed_units = 0;              // units read from the checkpoint
};

// Runs every unit; RuntimeError (after writing the checkpoint) when `stop` is raised.
PoolResult run_pool(const Settings& s, const RunOptions& o);

// alpha_i = A2_i / A2max_i; values within `slack` outside [0, 1] (solver noise) are clamped, a
// larger excursion is a RuntimeError naming the unit (the protocol exceeds the tetanic plateau).
double normalise(double a2, double a2max, int unit, double slack = 1e-6);
// The slack run_pool allows, per unit of the solver's relative tolerance: a fast unit's train at
// the tetanic rate settles on its plateau, where CVODE's error shows above 1 by about rtol.
inline constexpr double kNormaliseSlackPerRtol = 10.0;

}  // namespace mumodel::activity
