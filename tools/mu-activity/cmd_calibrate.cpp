// SPDX-License-Identifier: GPL-3.0-or-later
// `mu-activity calibrate`: per-unit rate scalings whose single-discharge twitch peaks at the
// time-to-peak targets (twitch.time_to_peak_first .. _last, linear over units), written into a config.
#include <atomic>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <thread>

#include "commands.hpp"
#include "mumodel/activity/settings.hpp"
#include "mumodel/activity/twitch.hpp"
#include "mumodel/artefact.hpp"
#include "mumodel/cli.hpp"
#include "mumodel/errors.hpp"

namespace mu_activity {

Action setup_calibrate(CLI::App& sub) {
  struct Opts {
    mumodel::CommonOptions common;
    int threads = 0;
  };
  auto o = std::make_shared<Opts>();
  mumodel::add_common(sub, o->common, mumodel::kOutput | mumodel::kConfig | mumodel::kQuiet, true);
  sub.add_option("--threads", o->threads, "worker threads")->check(CLI::Range(1, 256));
  return [o]() {
    mumodel::Config cfg = o->common.config.empty() ? mumodel::Config::empty("<defaults>")
                                                    : mumodel::Config::from_file(o->common.config);
    const mumodel::activity::Settings s = mumodel::activity::read_settings(cfg);
    cfg.finish();
    mumodel::check_output_path(o->common.output);
    const int n = s.n_units;
    const std::vector<double> targets = mumodel::activity::interpolate_over_units(n, s.ttp_first, s.ttp_last);
    std::vector<double> scaling(static_cast<size_t>(n)), reached(static_cast<size_t>(n));
    std::atomic<int> next{0};
    std::mutex mutex;
    std::string error;
    mumodel::Progress progress(o->common.quiet, "calibrate units", n);
    int finished = 0;
    auto worker = [&]() {
      try {
        mumodel::activity::UnitIntegrator integ(s.model, s.solver);
        for (int i = next++; i < n; i = next++) {
          scaling[i] = mumodel::activity::scaling_for_time_to_peak(integ, s.twitch, targets[i]);
          reached[i] = mumodel::activity::twitch(integ, s.twitch, scaling[i]).time_to_peak;
          std::lock_guard<std::mutex> lock(mutex);
          progress.update(++finished);
        }
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (error.empty()) error = e.what();
        next = n;
      }
    };
    const int nt = std::max(1, std::min(n, o->threads > 0 ? o->threads : s.threads));
    std::vector<std::thread> pool;
    for (int t = 1; t < nt; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (!error.empty()) throw mumodel::RuntimeError(error);
    progress.done();

    mumodel::json out = cfg.effective();
    // A gain derived from the force relation belongs to the old scalings: the calibrated config derives it anew.
    if (s.gain_derived) out["recruitment"].erase("gain");
    // The span's ends (twitch.scaling_first, _last, kca_on_factor_last) stay: they place every
    // per-unit scaling on the line between the slowest and the fastest rate set.
    out["twitch"]["rate_scaling"] = scaling;
    mumodel::TextWriter w(o->common.output);
    w.out() << out.dump(2) << "\n";
    w.commit();
    if (!o->common.quiet) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "mu-activity: calibrated %d units: unit 1 scaling %.6g (time-to-peak %.2f ms), unit %d scaling "
                    "%.6g (%.2f ms); wrote %s\n",
                    n, scaling.front(), 1e3 * reached.front(), n, scaling.back(), 1e3 * reached.back(),
                    o->common.output.c_str());
      std::cerr << buf;
    }
  };
}

}  // namespace mu_activity
