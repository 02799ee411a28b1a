// SPDX-License-Identifier: GPL-3.0-or-later
// metrics bite: the static-bite molar force (Sect. 2.3.3, Step 3) from both masseters' insertion
// reactions (fe-solve result.h5) on a rigid mandible held by a support model, or (--reactions) the
// molar reaction of one finite-element solve of the whole jaw; bite.csv over time.
#include <sstream>

#include "commands.hpp"
#include "mumodel/masseter/bite_run.hpp"
#include "mumodel/mechanics/result.hpp"

namespace {

using namespace mumodel;

std::string set_names(const mechanics::History& h) {
  std::string names;
  for (const auto& s : h.reaction_sets) names += (names.empty() ? "" : ", ") + s;
  return names.empty() ? "none" : names;
}

// One masseter's reactions from its result: `sets` names one set or several joined by '+' (e.g.
// both heads' origins of the finite-element jaw), which mandible_load sums.
std::vector<masseter::ReactionSeries> read_reactions(const std::string& path, const std::string& sets) {
  const mechanics::Result r = mechanics::read_result(path);
  const auto& h = r.history;
  require_input(!h.time.empty(), path + ": the result has no time steps");
  std::vector<masseter::ReactionSeries> parts;
  std::stringstream names(sets);
  for (std::string set; std::getline(names, set, '+');) {
    auto f = h.force.find(set);
    if (f == h.force.end())
      throw InputError(path + ": no reaction set '" + set + "' (it has: " + set_names(h) +
                       "); list it under 'reactions' in fe-solve's boundary conditions");
    parts.push_back({h.time, f->second, h.moment.at(set),
                     r.reaction_points.count(set) ? r.reaction_points.at(set) : Vec3::Zero()});
  }
  require_input(!parts.empty(), path + ": no reaction set named");
  return parts;
}

class Bite : public Kernel {
 public:
  unsigned common_options() const override { return kOutput | kConfig | kQuiet | kPrintDefaults; }
  void declare(CLI::App& sub) override {
    sub.add_option("--left", left_, "fe-solve result.h5 of the left masseter");
    sub.add_option("--right", right_, "fe-solve result.h5 of the right masseter");
    sub.add_option("--reactions", reactions_,
                   "fe-solve result.h5 of the whole jaw: the bite force is minus the reaction of --set");
    sub.add_option("--set", set_,
                   "reaction set: the insertion in both results (default insertion), or with --reactions the "
                   "molar's (default right_occlusal)");
    sub.add_option("--left-set", left_set_,
                   "the left result's reaction set(s), several joined by '+' and summed (default --set)");
    sub.add_option("--right-set", right_set_, "the right result's reaction set(s), as --left-set");
    sub.add_option("--support-model", model_, "support model of bite.csv (overrides config 'support_model')");
    sub.add_option("--summary", summary_,
                   "also write a JSON summary: peak bite force under every support model");
  }
  void configure(Config& cfg, const CommonOptions&) override {
    s_ = masseter::read_bite_settings(cfg);
    if (model_.empty()) return;
    bool found = false;
    for (const auto& m : s_.models) found = found || m.name == model_;
    require_input(found, "--support-model: no support model '" + model_ + "' in the config");
    s_.model = model_;
    cfg.record("support_model", model_);
  }
  void check_usage(const RunContext& ctx) const override {
    require_input(!ctx.output().empty(), "-o: an output bite.csv is required");
  }
  void run(RunContext& ctx) override {
    ctx.check_output(summary_);
    if (!reactions_.empty()) {
      require_input(left_.empty() && right_.empty() && left_set_.empty() && right_set_.empty(),
                    "--reactions: give either one jaw result or --left and --right, not both");
      from_reactions(ctx);
      return;
    }
    require_input(!left_.empty() && !right_.empty(),
                  "--left and --right: both masseters' result.h5 are required");
    const bool on_muscle = s_.reaction_sign == masseter::ReactionSign::on_muscle;
    const std::string set = set_.empty() ? "insertion" : set_;
    const masseter::LoadSeries L =
        masseter::mandible_load(read_reactions(left_, left_set_.empty() ? set : left_set_), on_muscle);
    const masseter::LoadSeries R =
        masseter::mandible_load(read_reactions(right_, right_set_.empty() ? set : right_set_), on_muscle);
    const masseter::StaticBite b = masseter::static_bite(s_, L, R, left_, right_);
    write(ctx, b.summary, [&](std::ostream& os) { masseter::write_static_bite_csv(os, b); });
    const auto& pk = b.summary["peak"];
    std::ostringstream msg;
    msg.precision(4);
    msg << "bite (" << s_.model << "): peak " << pk["magnitude_N"].get<double>() << " N at "
        << pk["time_s"].get<double>() << " s, angle " << pk["angle_deg"].get<double>() << " deg -> "
        << ctx.output();
    ctx.message(msg.str());
  }

 private:
  // --reactions: the finite-element jaw.
  void from_reactions(RunContext& ctx) {
    const std::string set = set_.empty() ? "right_occlusal" : set_;
    const mechanics::Result r = mechanics::read_result(reactions_);
    const auto& h = r.history;
    const masseter::ReactionBite b =
        masseter::bite_from_reactions(h.time, h.force, h.reaction_sets, set, reactions_);
    write(ctx, b.summary, [&](std::ostream& os) { masseter::write_reaction_bite_csv(os, b); });
    const auto& pk = b.rows[b.peak];
    std::ostringstream msg;
    msg.precision(4);
    msg << "bite ('" << set << "' of " << reactions_ << "): peak " << pk.components.magnitude << " N at "
        << h.time[b.peak] << " s, angle " << pk.components.angle_deg << " deg, elevation " << pk.elevation_deg
        << " deg -> " << ctx.output();
    ctx.message(msg.str());
  }
  // bite.csv and the optional summary, committed together.
  template <class Table>
  void write(RunContext& ctx, const json& summary, Table&& table) {
    TextWriter csv(ctx.output());
    table(csv.out());
    std::unique_ptr<TextWriter> js;
    if (!summary_.empty()) {
      js = std::make_unique<TextWriter>(summary_);
      js->out() << summary.dump(2) << "\n";
    }
    csv.commit();
    if (js) js->commit();
  }

  std::string left_, right_, reactions_, set_, left_set_, right_set_, summary_, model_;
  masseter::BiteSettings s_;
};

}  // namespace

std::unique_ptr<mumodel::Kernel> metrics_tool::make_bite() { return std::make_unique<Bite>(); }
