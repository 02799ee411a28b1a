// SPDX-License-Identifier: GPL-3.0-or-later
// mu-activity speed: 50 units over the 0.6 s masseter protocol at 1 ms output (target < 0.5 s
// wall on 2 cores), then 500 units and a 10 s protocol to show how the cost grows. Medians.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "mumodel/activity/pool.hpp"
#include "mumodel/activity/settings.hpp"

using namespace mumodel::activity;
using mumodel::json;

namespace {
using bench::cpu;
using bench::median;
using bench::now;

struct Figures {
  double wall = 0, cpu = 0, steps = 0, rhs = 0, discharges = 0;
};

Figures measure(const json& j, int threads, int repeats) {
  mumodel::Config cfg(j, "bench");
  const Settings s = read_settings(cfg);
  cfg.finish();
  RunOptions o;
  o.threads = threads;
  std::vector<double> walls, cpus;
  Figures f;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = now(), c0 = cpu();
    const PoolResult res = run_pool(s, o);
    walls.push_back(now() - t0);
    cpus.push_back(cpu() - c0);
    SolverStats total;
    for (const auto& st : res.stats) total += st;
    f.steps = static_cast<double>(total.steps) / s.n_units;
    f.rhs = static_cast<double>(total.rhs_evals) / s.n_units;
    f.discharges = static_cast<double>(res.activity.spike_times.size()) / s.n_units;
  }
  f.wall = median(walls);
  f.cpu = median(cpus);
  return f;
}

// read_settings alone: the thresholds, and the gain with its force calibration (the mean-activity
// table) when gain_from is "force".
Figures settings_cost(const json& j, int repeats) {
  std::vector<double> walls, cpus;
  for (int r = 0; r < repeats; ++r) {
    mumodel::Config cfg(j, "bench");
    const double t0 = now(), c0 = cpu();
    const Settings s = read_settings(cfg);
    walls.push_back(now() - t0);
    cpus.push_back(cpu() - c0);
  }
  Figures f;
  f.wall = median(walls);
  f.cpu = median(cpus);
  return f;
}

void row(const char* what, const Figures& f) {
  std::printf("%-46s %7.3f s wall %7.3f s CPU %6.1f discharges/unit %7.0f steps/unit %7.0f RHS/unit\n", what,
              f.wall, f.cpu, f.discharges, f.steps, f.rhs);
}

json stretched(double T) {
  const double k = T / 0.6;
  return json::array({json::array({0.0, 0.0}), json::array({0.25 * k, 0.375}), json::array({0.35 * k, 0.375}),
                      json::array({0.6 * k, 0.0})});
}
}  // namespace

int main() {
  std::printf("bench_activity: mu-activity pool runs (library, no file output), medians\n");
  const json masseter = json::object();
  row("50 units, 0.6 s masseter, 2 threads (x7)", measure(masseter, 2, 7));
  row("50 units, 0.6 s masseter, 1 thread (x5)", measure(masseter, 1, 5));
  row("50 units, 0.6 s, no variability cv=0 (x5)", measure({{"recruitment", {{"cv", 0.0}}}}, 2, 5));
  row("500 units, 0.6 s masseter, 2 threads (x3)", measure({{"pool", {{"units", 500}}}}, 2, 3));
  row("50 units, 10 s stretched ramp, 2 threads (x3)",
      measure({{"protocol", {{"drive", stretched(10.0)}}}}, 2, 3));
  const Figures force = settings_cost(masseter, 7);
  const Figures full = settings_cost({{"recruitment", {{"gain_from", "full-drive"}}}}, 7);
  // The twitch span given back as a recorded config has it: the force table without the calibration.
  mumodel::Config defaults(masseter, "bench");
  const SlowToFast span = read_settings(defaults).model.bridges.span;
  const json given = {{"twitch",
                       {{"scaling_first", span.slow},
                        {"scaling_last", span.fast},
                        {"kca_on_factor_last", span.kca_on_fast}}}};
  const Figures table = settings_cost(given, 7);
  std::printf("%-46s %7.3f s wall %7.3f s CPU\n", "settings, default (span + 8 x 6 table, x7)", force.wall,
              force.cpu);
  std::printf("%-46s %7.3f s wall %7.3f s CPU\n", "settings, span given (8 x 6 table, x7)", table.wall,
              table.cpu);
  std::printf("%-46s %7.3f s wall %7.3f s CPU\n", "settings, gain_from full-drive (span, x7)", full.wall,
              full.cpu);

  // The whole tool as a user runs it (includes reading the config and writing activity.h5).
  std::vector<double> walls;
  const std::string cmd = std::string(MUMODEL_BIN) + "/mu-activity -q -o /tmp/bench_activity.h5";
  for (int r = 0; r < 7; ++r) {
    const double t0 = now();
    if (std::system(cmd.c_str()) != 0) {
      std::printf("mu-activity failed (built? %s)\n", cmd.c_str());
      return 1;
    }
    walls.push_back(now() - t0);
  }
  std::remove("/tmp/bench_activity.h5");
  std::printf("%-46s %8.3f s  (target < 0.5 s)\n", "mu-activity -o activity.h5 (default), wall (x7)",
              median(walls));
  return 0;
}
