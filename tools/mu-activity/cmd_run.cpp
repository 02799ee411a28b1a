// SPDX-License-Identifier: GPL-3.0-or-later
// The default command: read the config, run the pool (checkpointing, resumable, stoppable by
// SIGINT/SIGTERM), then write activity.h5 and optionally a CSV and a PNG (Fig. 2a-like).
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <numeric>

#include "commands.hpp"
#include "mumodel/activity.hpp"
#include "mumodel/activity/output.hpp"
#include "mumodel/activity/pool.hpp"
#include "mumodel/activity/settings.hpp"
#include "mumodel/artefact.hpp"
#include "mumodel/cli.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/print_defaults.hpp"

namespace mu_activity {

namespace {
std::atomic<int> g_stop{0};
extern "C" void on_signal(int sig) { g_stop.store(sig); }

void install_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// Options that change how a run executes but never its result stay out of the recorded command,
// so that 1 or 2 threads, or an interrupted and resumed run, give the same bytes.
std::string result_command(const std::vector<std::string>& argv) {
  std::string out;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--resume" || a == "-q" || a == "--quiet") continue;
    if (a == "--threads" || a == "--checkpoint") {
      ++i;
      continue;
    }
    if (a.rfind("--threads=", 0) == 0 || a.rfind("--checkpoint=", 0) == 0) continue;
    out += (out.empty() ? "" : " ") + quote(a);
  }
  return out;
}
}  // namespace

std::string quote(const std::string& a) {
  if (!a.empty() && a.find_first_of(" \t'\"\\$") == std::string::npos) return a;
  std::string q = "'";
  for (char c : a) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

Action setup_run(CLI::App& app, std::vector<std::string> argv) {
  struct Opts {
    mumodel::CommonOptions common;
    std::string innervation, csv, plot, checkpoint;
    int threads = 0;
    bool resume = false;
  };
  auto o = std::make_shared<Opts>();
  mumodel::add_common(app, o->common, mumodel::kAllCommon, false);
  app.add_option("--innervation", o->innervation, "innervation.h5 whose ratios set the unit sizes (replaces pool.innervation)");
  app.add_option("--threads", o->threads, "worker threads (replaces the config's threads; results do not depend on it)")
      ->check(CLI::Range(1, 256));
  app.add_option("--csv", o->csv, "also write time, drive and alpha_i as CSV");
  app.add_option("--plot", o->plot, "also draw output.plot_units and the drive into this PNG (gnuplot)");
  app.add_option("--checkpoint", o->checkpoint, "checkpoint file (default: <output>.ckpt)");
  app.add_flag("--resume", o->resume, "continue from the checkpoint of an interrupted run with the same inputs");
  return [o, argv]() {
    mumodel::Config cfg = o->common.config.empty() ? mumodel::Config::empty("<defaults>")
                                                    : mumodel::Config::from_file(o->common.config);
    mumodel::activity::Settings s = mumodel::activity::read_settings(cfg, o->innervation);
    cfg.finish();
    if (!o->common.quiet)
      for (const auto& note : s.notes) std::cerr << "mu-activity: note: " << note << "\n";
    if (mumodel::print_defaults_if_asked(cfg, o->common)) return;
    const std::string& out = o->common.output;
    mumodel::require_input(!out.empty(), "-o/--output is required (the activity artefact to write)");
    mumodel::check_output_path(out);
    if (!o->csv.empty()) mumodel::check_output_path(o->csv);
    if (!o->plot.empty()) mumodel::check_output_path(o->plot);

    const mumodel::json derived = mumodel::activity::derived_twitch(s);
    if (!derived.empty()) cfg.record("derived", mumodel::json{{"twitch", derived}});
    mumodel::json params = cfg.effective();
    params.erase("threads");
    mumodel::Provenance prov = mumodel::Provenance::current(params);
    prov.command = result_command(argv);
    if (!s.innervation.empty()) prov.add_input(s.innervation);

    mumodel::activity::RunOptions ro;
    ro.seed = o->common.seed;
    ro.threads = o->threads > 0 ? o->threads : s.threads;
    ro.checkpoint = o->checkpoint.empty() ? out + ".ckpt" : o->checkpoint;
    ro.fingerprint = params.dump() + "|seed=" + std::to_string(ro.seed) + "|inputs=" + prov.inputs.dump();
    ro.resume = o->resume;
    ro.stop = &g_stop;
    ro.quiet = o->common.quiet;
    install_handlers();
    const mumodel::activity::PoolResult r = mumodel::activity::run_pool(s, ro);

    if (!o->csv.empty()) mumodel::activity::write_activity_csv(o->csv, r.activity);
    if (!o->plot.empty())
      mumodel::activity::plot_activity(o->plot, r.activity, s.plot_units, "motor-unit activity (mu-activity)");
    mumodel::write_activity(out, r.activity, prov);
    std::error_code ec;
    std::filesystem::remove(ro.checkpoint, ec);

    if (!o->common.quiet) {
      mumodel::activity::SolverStats total;
      for (const auto& st : r.stats) total += st;
      const int computed = s.n_units - r.resumed_units;
      const double per = computed > 0 ? 1.0 / computed : 0.0;
      std::cerr << "mu-activity: " << s.n_units << " units, " << r.activity.spike_times.size() << " discharges";
      if (s.protocol.kind == "drive") {
        const auto& d = s.protocol.drive.value();
        std::cerr << ", " << mumodel::activity::count_recruited(s.thresholds, *std::max_element(d.begin(), d.end()))
                  << " recruited at the peak drive";
      }
      std::cerr << "; per unit " << total.steps * per << " CVODE steps, " << total.rhs_evals * per
                << " RHS evaluations";
      if (r.resumed_units) std::cerr << " (" << r.resumed_units << " units from the checkpoint)";
      std::cerr << "; wrote " << out << "\n";
    }
  };
}

}  // namespace mu_activity
