// SPDX-License-Identifier: GPL-3.0-or-later
// The default command: read the config, run the pool (checkpointing, resumable, stoppable by
// SIGINT/SIGTERM), then write activity.h5 and optionally a CSV and a PNG (Fig. 2a-like).
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "mumodel/activity.hpp"
#include "mumodel/activity/output.hpp"
#include "mumodel/activity/pool.hpp"
#include "mumodel/activity/settings.hpp"

namespace {

using namespace mumodel;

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
    out += (out.empty() ? "" : " ") + shell_quote(a);
  }
  return out;
}

class Run : public Kernel {
 public:
  explicit Run(std::vector<std::string> argv) : argv_(std::move(argv)) {}
  bool writes_output() const override { return false; }  // checked in check_usage, with its own message
  void declare(CLI::App& app) override {
    app.add_option("--innervation", innervation_,
                   "innervation.h5 whose ratios set the unit sizes (replaces pool.innervation)");
    app.add_option("--threads", threads_,
                   "worker threads (replaces the config's threads; results do not depend on it)")
        ->check(CLI::Range(1, 256));
    app.add_option("--csv", csv_, "also write time, drive and alpha_i as CSV");
    app.add_option("--plot", plot_, "also draw output.plot_units and the drive into this PNG (gnuplot)");
    app.add_option("--checkpoint", checkpoint_,
                   "checkpoint file (default: -o with .h5 replaced by .checkpoint.h5, as fe-solve's)");
    app.add_flag("--resume", resume_,
                 "continue from the checkpoint of an interrupted run with the same inputs");
  }
  void configure(Config& cfg, const CommonOptions& o) override {
    s_ = activity::read_settings(cfg, innervation_);
    quiet_ = o.quiet;
  }
  // The settings' notes come after the config is checked, before anything else.
  void print_defaults(std::ostream& os, const Config& cfg, DefaultsFormat format) const override {
    notes();
    Kernel::print_defaults(os, cfg, format);
  }
  void check_usage(const RunContext& ctx) const override {
    notes();
    require_input(!ctx.output().empty(), "-o/--output is required (the activity artefact to write)");
    check_output_path(ctx.output());
    ctx.check_output(csv_);
    ctx.check_output(plot_);
  }
  void run(RunContext& ctx) override;

 private:
  void notes() const {
    if (!quiet_)
      for (const auto& note : s_.notes) std::cerr << "mu-activity: note: " << note << "\n";
  }

  std::vector<std::string> argv_;
  std::string innervation_, csv_, plot_, checkpoint_;
  int threads_ = 0;
  bool resume_ = false, quiet_ = false;
  activity::Settings s_;
};

void Run::run(RunContext& ctx) {
  const std::string& out = ctx.output();
  const json derived = activity::derived_twitch(s_);
  if (!derived.empty()) ctx.config().record("derived", json{{"twitch", derived}});
  json params = ctx.config().effective();
  params.erase("threads");
  if (!s_.innervation.empty()) ctx.add_input(s_.innervation);
  Provenance prov = ctx.provenance(params);
  prov.command = result_command(argv_);

  activity::RunOptions ro;
  ro.seed = ctx.seed();
  ro.threads = threads_ > 0 ? threads_ : s_.threads;
  ro.checkpoint = ctx.checkpoint_path(checkpoint_);
  ro.fingerprint = ctx.fingerprint(params, true);
  ro.resume = resume_;
  ro.quiet = ctx.quiet();
  ro.stop = &ctx.stop();
  const activity::PoolResult r = activity::run_pool(s_, ro);

  if (!csv_.empty()) activity::write_activity_csv(csv_, r.activity);
  if (!plot_.empty())
    activity::plot_activity(plot_, r.activity, s_.plot_units, "motor-unit activity (mu-activity)");
  write_activity(out, r.activity, prov);
  std::error_code ec;
  std::filesystem::remove(ro.checkpoint, ec);

  if (ctx.quiet()) return;
  activity::SolverStats total;
  for (const auto& st : r.stats) total += st;
  const int computed = s_.n_units - r.resumed_units;
  const double per = computed > 0 ? 1.0 / computed : 0.0;
  std::cerr << "mu-activity: " << s_.n_units << " units, " << r.activity.spike_times.size() << " discharges";
  if (s_.protocol.kind == activity::ProtocolKind::drive) {
    const auto& d = s_.protocol.drive.value();
    std::cerr << ", " << activity::count_recruited(s_.thresholds, *std::max_element(d.begin(), d.end()))
              << " recruited at the peak drive";
  }
  std::cerr << "; per unit " << total.steps * per << " CVODE steps, " << total.rhs_evals * per
            << " RHS evaluations";
  if (r.resumed_units) std::cerr << " (" << r.resumed_units << " units from the checkpoint)";
  std::cerr << "; wrote " << out << "\n";
}

}  // namespace

std::unique_ptr<mumodel::Kernel> mu_activity::make_run(std::vector<std::string> argv) {
  return std::make_unique<Run>(std::move(argv));
}
