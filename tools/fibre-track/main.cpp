// SPDX-License-Identifier: GPL-3.0-or-later
// fibre-track: mesh.h5 (with a0) -> scaffolds.h5; seeds on the mid cross-section traced both
// ways by Eq. 8 (Euler) or RK4 (Step 1 of Sect. 2.2.1).
#include <iostream>
#include <memory>

#include "mumodel/cli.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/geometry/fibre_track.hpp"
#include "mumodel/print_defaults.hpp"

namespace {

using namespace mumodel;

struct Args {
  CommonOptions common;
  std::string mesh;
  std::optional<double> step, spacing;
  std::optional<long long> count;
  std::string method;
};

}  // namespace

int main(int argc, char** argv) {
  return run_tool("fibre-track", "Trace fibre scaffolds through the fibre field a0 of a mesh (Eq. 8, RK4)",
                  argc, argv, [](CLI::App& app) {
    auto a = std::make_shared<Args>();
    app.add_option("mesh", a->mesh, "mesh artefact with fibre_direction (mesh.h5)");
    add_common(app, a->common, kAllCommon, false);
    app.add_option("--step", a->step, "step Delta_f [m] (overrides config 'step')")->check(positive_finite());
    app.add_option("--spacing", a->spacing, "lattice spacing of the seeds [m] (overrides 'spacing')")
        ->check(positive_finite());
    app.add_option("--count", a->count, "N random seeds instead of a lattice (sets 'seeding' to random)")
        ->check(CLI::Range(1LL, 100000000LL));
    app.add_option("--method", a->method, "rk4 or euler (overrides config 'method')")
        ->check(CLI::IsMember({"rk4", "euler"}));
    return [a]() {
      Config cfg = a->common.config.empty() ? Config::empty() : Config::from_file(a->common.config);
      auto opt = geometry::fibre_track_options_from_config(cfg, a->common.seed);
      if (a->step) { opt.trace.step = *a->step; cfg.record("step", *a->step); }
      if (a->spacing) { opt.seeds.spacing = *a->spacing; cfg.record("spacing", *a->spacing); }
      if (a->count) {
        opt.seeds.random = true;
        opt.seeds.count = *a->count;
        cfg.record("count", *a->count);
        cfg.record("seeding", "random");
      }
      if (!a->method.empty()) {
        opt.trace.method = a->method == "euler" ? geometry::TrackMethod::euler : geometry::TrackMethod::rk4;
        cfg.record("method", a->method);
      }
      cfg.finish();
      if (mumodel::print_defaults_if_asked(cfg, a->common)) return;
      if (a->mesh.empty()) throw InputError("no input mesh given (fibre-track mesh.h5 -o scaffolds.h5)");
      check_output_path(a->common.output);
      const Mesh m = read_mesh(a->mesh);
      Scaffolds s;
      try {
        s = geometry::track_fibres(m, opt, a->common.quiet);
      } catch (const InputError& e) {
        throw InputError(a->mesh + ": " + e.what());  // name the mesh the seeds did not fit
      }
      json params = cfg.effective();
      params["seed"] = a->common.seed;  // --seed is not a config key but decides the random seeds
      Provenance prov = Provenance::current(params);
      prov.add_input(a->mesh);
      write_scaffolds(a->common.output, s, prov);
    };
  });
}
