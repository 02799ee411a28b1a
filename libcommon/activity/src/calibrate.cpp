// SPDX-License-Identifier: GPL-3.0-or-later
// Calibration of the per-unit twitch rate scalings against the time-to-peak targets, one unit
// per worker at a time (an atomic counter hands out the units).
#include "mumodel/activity/calibrate.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include "mumodel/activity/twitch.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/progress.hpp"

namespace mumodel::activity {

Calibration calibrate_rate_scalings(const Settings& s, int threads, Progress* progress) {
  const int n = s.n_units;
  const std::vector<double> targets =
      interpolate_over_units(n, s.twitch_targets.ttp_first, s.twitch_targets.ttp_last);
  Calibration c;
  c.scaling.assign(static_cast<size_t>(n), 0.0);
  c.reached.assign(static_cast<size_t>(n), 0.0);
  std::atomic<int> next{0};
  std::mutex mutex;
  std::string error;
  int finished = 0;
  auto worker = [&]() {
    try {
      UnitIntegrator integ(s.model, s.solver);
      for (int i = next++; i < n; i = next++) {
        c.scaling[i] = scaling_for_time_to_peak(integ, s.twitch, targets[i]);
        c.reached[i] = twitch(integ, s.twitch, c.scaling[i]).time_to_peak;
        std::lock_guard<std::mutex> lock(mutex);
        ++finished;
        if (progress) progress->update(finished);
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex);
      if (error.empty()) error = e.what();
      next = n;
    }
  };
  const int nt = std::max(1, std::min(n, threads));
  std::vector<std::thread> pool;
  for (int t = 1; t < nt; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (!error.empty()) throw RuntimeError(error);
  if (progress) progress->done();
  return c;
}

json calibrated_config(json out, const Settings& s, const std::vector<double>& scaling) {
  // A gain derived from the force relation belongs to the old scalings: the calibrated config derives it
  // anew.
  if (s.gain_derived) out["recruitment"].erase("gain");
  // The span's ends (twitch.scaling_first, _last, kca_on_factor_last) stay: they place every
  // per-unit scaling on the line between the slowest and the fastest rate set.
  out["twitch"]["rate_scaling"] = scaling;
  return out;
}

}  // namespace mumodel::activity
