// SPDX-License-Identifier: GPL-3.0-or-later
// emg: the surface and intramuscular EMG of the motor units, from their fibre scaffolds and
// discharge times through a volume conductor to electrode grids, needles and wires.
//   emg --mesh mesh.h5 --scaffolds scaffolds.h5 --innervation innervation.h5 --activity activity.h5
//       --config emg.json --csv emg.csv --plot emg.png -o emg.h5
#include "mumodel/emg/run.hpp"
#include "mumodel/kernel.hpp"

using namespace mumodel;

namespace {

class Emg : public Kernel {
 public:
  unsigned common_options() const override { return kOutput | kConfig | kSeed | kQuiet | kPrintDefaults; }
  void declare(CLI::App& app) override {
    app.add_option("--mesh", f_.mesh, "mesh.h5 (the conductor's extent, for the electrode checks)");
    app.add_option("--scaffolds", f_.scaffolds, "scaffolds.h5 (from fibre-track)");
    app.add_option("--innervation", f_.innervation, "innervation.h5 (from innervate)");
    app.add_option("--activity", f_.activity, "activity.h5 with discharge times (from mu-activity run)");
    app.add_option("--csv", f_.csv, "also write the signals as CSV (time, one column per channel)");
    app.add_option("--plot", f_.plot, "also draw MUAP maps and a column of signals into this PNG (gnuplot)");
    app.add_option(
        "--bdf", f_.bdf,
        "also write the signals as BDF+ (24-bit, uV, discharge times as annotations) for EMG software");
    app.add_option("--summary", f_.summary,
                   "also write a JSON summary per unit: depth below the first grid, peak-to-peak amplitude, "
                   "conduction velocity from inter-row delays, RMS-map centre");
  }
  void configure(Config& cfg, const CommonOptions&) override { s_ = emg::read_settings(cfg); }
  void check_usage(const RunContext& ctx) const override {
    require_input(!ctx.output().empty(), "-o OUT is required");
    for (const auto* p : {&f_.mesh, &f_.scaffolds, &f_.innervation, &f_.activity})
      require_input(!p->empty(), "--mesh, --scaffolds, --innervation and --activity are all required");
  }
  void run(RunContext& ctx) override { emg::run(ctx, s_, f_); }

 private:
  emg::Files f_;
  emg::Settings s_;
};

}  // namespace

int main(int argc, char** argv) {
  return run_kernel(
      "emg",
      "Simulates the EMG of the motor units (Rosenfalck action potentials along the fibre scaffolds, "
      "anisotropic volume conductor, grids/needles/wires); writes emg.h5. SI units (m, s, V, S/m, Hz)",
      std::make_unique<Emg>(), argc, argv);
}
