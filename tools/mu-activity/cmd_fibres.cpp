// SPDX-License-Identifier: GPL-3.0-or-later
// `mu-activity fibres`: the fibre-resolved (CEM) activity of Sect. 2.3.2: the monodomain equation
// on every innervated scaffold, mapped onto fe-solve's quadrature points (activation.h5).
#include <iostream>

#include "commands.hpp"
#include "mumodel/activity/fibres.hpp"
#include "mumodel/activity/settings.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/mesh.hpp"
#include "mumodel/scaffolds.hpp"

namespace {

using namespace mumodel;

class Fibres : public Kernel {
 public:
  bool writes_output() const override { return false; }  // checked in check_usage, with its own message
  void declare(CLI::App& sub) override {
    sub.add_option("--mesh", mesh_,
                   "mesh.h5 whose fe-solve quadrature points receive the activation (required)");
    sub.add_option("--scaffolds", scaffolds_, "scaffolds.h5: the fibres (required unless --part)");
    sub.add_option(
        "--innervation", innervation_,
        "innervation.h5: the unit of every scaffold (required unless --part; replaces pool.innervation)");
    sub.add_option(
           "--part", parts_,
           "SETS SCAFFOLDS INNERVATION: one muscle of several in the mesh, its nodes voting only for "
           "the points of the comma-separated cell sets SETS (repeat per muscle; replaces --scaffolds "
           "and --innervation; points in no part stay passive)")
        ->expected(3)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    std::vector<std::string> names;
    for (const auto& [name, value] : activity::kStimulations) names.push_back(name);
    sub.add_option("--stimulation", stimulation_, "central or instantaneous (replaces fibres.stimulation)")
        ->check(CLI::IsMember(names));
  }
  void configure(Config& cfg, const CommonOptions&) override {
    require_input(parts_.empty() || (scaffolds_.empty() && innervation_.empty()),
                  "fibres: give either --scaffolds and --innervation or --part, not both");
    // With --part the pool is the config's (several muscles share one pool), as mu-activity without
    // --innervation.
    s_ = activity::read_settings(cfg, parts_.empty() ? innervation_ : std::string());
    Config fc = cfg.child("fibres");
    f_ = activity::read_fibre_settings(fc, s_.model);
    if (!stimulation_.empty()) {
      for (const auto& [name, value] : activity::kStimulations)
        if (name == stimulation_) f_.stimulation = value;
      fc.record("stimulation", stimulation_);
    }
  }
  void check_usage(const RunContext& ctx) const override {
    require_input(!mesh_.empty() && (!parts_.empty() || (!scaffolds_.empty() && !innervation_.empty())),
                  "fibres: --mesh and --scaffolds with --innervation (or --part) are required");
    require_input(!ctx.output().empty(), "-o/--output is required (the point-activation artefact to write)");
    check_output_path(ctx.output());
  }
  void run(RunContext& ctx) override;

 private:
  std::string mesh_, scaffolds_, innervation_, stimulation_;
  std::vector<std::string> parts_;
  activity::Settings s_;
  activity::FibreSettings f_;
};

void Fibres::run(RunContext& ctx) {
  const Mesh mesh = read_mesh(mesh_);
  // One part per muscle: the scaffolds and innervation as given (--part), or one for the whole mesh.
  std::vector<std::string> args = parts_;
  if (args.empty()) args = {"", scaffolds_, innervation_};
  const std::size_t n_parts = args.size() / 3;
  std::vector<Scaffolds> sc(n_parts);
  std::vector<Innervation> inv(n_parts);
  std::vector<activity::FibrePart> parts(n_parts);
  for (std::size_t p = 0; p < n_parts; ++p) {
    sc[p] = read_scaffolds(args[3 * p + 1]);
    inv[p] = read_innervation(args[3 * p + 2]);
    parts[p] = {activity::cell_set_list(args[3 * p], "--part"), &sc[p], &inv[p], args[3 * p + 1]};
  }
  const json derived = activity::derived_twitch(s_);
  if (!derived.empty()) ctx.config().record("derived", json{{"twitch", derived}});
  json params = ctx.config().effective();
  params.erase("threads");
  params["fibres"].erase("threads");
  ctx.add_input(mesh_);
  for (std::size_t p = 0; p < n_parts; ++p) {
    ctx.add_input(args[3 * p + 1]);
    ctx.add_input(args[3 * p + 2]);
  }
  const Provenance prov = ctx.provenance(params);
  activity::FibresReport r;
  const PointActivation pa = activity::run_fibres(s_, f_, mesh, parts, ctx.seed(), ctx.quiet(), &r);
  write_point_activation(ctx.output(), pa, prov);
  if (ctx.quiet()) return;
  std::cerr << "mu-activity: " << r.fibres << " fibres (" << name_of(f_.stimulation, activity::kStimulations)
            << ", " << r.simulated << " simulated), " << r.nodes << " nodes, " << r.node_steps
            << " node-steps in " << r.wall_s << " s (" << r.cpu_s << " s CPU, "
            << 1e9 * r.cpu_s / static_cast<double>(std::max<std::int64_t>(1, r.node_steps))
            << " ns CPU each)";
  if (r.speed > 0) std::cerr << "; conduction speed " << r.speed << " m/s on the first fibre";
  std::cerr << "; " << r.empty_points << " of " << pa.n_points() << " quadrature points without a voter"
            << (f_.fill_empty ? " (filled)" : " (passive)") << "; wrote " << ctx.output() << "\n";
}

}  // namespace

std::unique_ptr<mumodel::Kernel> mu_activity::make_fibres() { return std::make_unique<Fibres>(); }
