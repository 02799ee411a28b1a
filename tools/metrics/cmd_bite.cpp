// SPDX-License-Identifier: GPL-3.0-or-later
// metrics bite: the static-bite molar force (Sect. 2.3.3, Step 3) from both masseters' insertion
// reactions (fe-solve result.h5) on a rigid mandible held by a support model, or (--reactions) the
// molar reaction of one finite-element solve of the whole jaw; bite.csv over time.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "mumodel/artefact.hpp"
#include "mumodel/cli.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/masseter/bite.hpp"
#include "mumodel/masseter/jaw.hpp"
#include "mumodel/mechanics/result.hpp"
#include "mumodel/print_defaults.hpp"

namespace {

using namespace mumodel;

struct BiteArgs {
  CommonOptions common;
  std::string left, right, reactions, set, summary, model;
};

struct MuscleSeries {
  std::vector<double> time;
  std::vector<masseter::Wrench> load;  // on the mandible, moment about the global origin
};

// Insertion reaction of one masseter as the load it puts on the mandible.
MuscleSeries read_muscle(const std::string& path, const std::string& set, bool on_muscle) {
  const mechanics::Result r = mechanics::read_result(path);
  const auto& h = r.history;
  auto f = h.force.find(set);
  if (f == h.force.end()) {
    std::string names;
    for (const auto& s : h.reaction_sets) names += (names.empty() ? "" : ", ") + s;
    throw InputError(path + ": no reaction set '" + set + "' (it has: " + (names.empty() ? "none" : names) +
                     "); list it under 'reactions' in fe-solve's boundary conditions");
  }
  const auto& mv = h.moment.at(set);
  const Vec3 p = r.reaction_points.count(set) ? r.reaction_points.at(set) : Vec3::Zero();
  MuscleSeries s;
  s.time = h.time;
  const double sign = on_muscle ? -1.0 : 1.0;
  for (size_t k = 0; k < h.n_steps(); ++k) {
    const Vec3 F(f->second[3 * k], f->second[3 * k + 1], f->second[3 * k + 2]);
    const Vec3 M(mv[3 * k], mv[3 * k + 1], mv[3 * k + 2]);
    masseter::Wrench w;
    w.force = sign * F;
    w.moment = sign * (M + p.cross(F));
    s.load.push_back(w);
  }
  require_input(!s.time.empty(), path + ": the result has no time steps");
  return s;
}

json peak_json(const masseter::BiteComponents& b, double t) {
  return {{"time_s", t},
          {"magnitude_N", b.magnitude},
          {"angle_deg", b.angle_deg},
          {"F_LR_N", b.lr},
          {"F_PA_N", b.pa},
          {"F_CC_N", b.cc}};
}

const std::vector<double>& reaction_of(const mechanics::Result& r, const std::string& path,
                                       const std::string& set) {
  auto f = r.history.force.find(set);
  if (f == r.history.force.end()) {
    std::string names;
    for (const auto& s : r.history.reaction_sets) names += (names.empty() ? "" : ", ") + s;
    throw InputError(path + ": no reaction set '" + set + "' (it has: " + (names.empty() ? "none" : names) +
                     "); list it under 'reactions' in fe-solve's boundary conditions");
  }
  return f->second;
}

// --reactions: the finite-element jaw. The bite force is minus the molar's reaction (the support's
// force on the molar) at every step; the summary holds the peak (largest magnitude), every reaction
// set's force there and their sum (zero in equilibrium when the sets hold every support).
void bite_from_reactions(const BiteArgs& a) {
  const std::string set = a.set.empty() ? "right_occlusal" : a.set;
  const mechanics::Result r = mechanics::read_result(a.reactions);
  const auto& h = r.history;
  const auto& f = reaction_of(r, a.reactions, set);
  require_input(h.n_steps() > 0, a.reactions + ": the result has no time steps");
  std::vector<masseter::BiteTable> rows;
  size_t peak = 0;
  for (size_t k = 0; k < h.n_steps(); ++k) {
    const Vec3 R(f[3 * k], f[3 * k + 1], f[3 * k + 2]);
    rows.push_back(masseter::bite_table(masseter::bite_force_from_reaction(R)));
    if (!std::isfinite(rows.back().components.magnitude))
      throw RuntimeError("bite force is not finite at t = " + std::to_string(h.time[k]) + " s");
    if (rows[k].components.magnitude > rows[peak].components.magnitude) peak = k;
  }
  const auto& b = rows[peak];
  json pk = peak_json(b.components, h.time[peak]);
  pk["elevation_deg"] = b.elevation_deg;
  pk["sagittal_deg"] = b.sagittal_deg;
  Vec3 sum = Vec3::Zero();
  double largest = 0;
  for (const auto& name : h.reaction_sets) {
    const auto& g = h.force.at(name);
    const Vec3 F(g[3 * peak], g[3 * peak + 1], g[3 * peak + 2]);
    pk["reactions_at_peak_N"][name] = {F[0], F[1], F[2]};
    sum += F;
    largest = std::max(largest, F.norm());
  }
  pk["sum_of_reactions_at_peak_N"] = {sum[0], sum[1], sum[2]};
  pk["largest_reaction_at_peak_N"] = largest;
  json summary = {
      {"source", "reactions"},
      {"result", a.reactions},
      {"set", set},
      {"sign", "bite force = minus the reaction of the set (the force the molar exerts on its support)"},
      {"peak", pk}};
  TextWriter csv(a.common.output);
  csv.out() << "time_s,F_LR_N,F_PA_N,F_CC_N,magnitude_N,angle_deg,elevation_deg,sagittal_deg\n"
            << std::setprecision(10);
  for (size_t k = 0; k < rows.size(); ++k) {
    const auto& c = rows[k].components;
    csv.out() << h.time[k] << "," << c.lr << "," << c.pa << "," << c.cc << "," << c.magnitude << ","
              << c.angle_deg << "," << rows[k].elevation_deg << "," << rows[k].sagittal_deg << "\n";
  }
  std::unique_ptr<TextWriter> js;
  if (!a.summary.empty()) {
    js = std::make_unique<TextWriter>(a.summary);
    js->out() << summary.dump(2) << "\n";
  }
  csv.commit();
  if (js) js->commit();
  std::ostringstream msg;
  msg.precision(4);
  msg << "bite ('" << set << "' of " << a.reactions << "): peak " << b.components.magnitude << " N at "
      << h.time[peak] << " s, angle " << b.components.angle_deg << " deg, elevation " << b.elevation_deg
      << " deg -> " << a.common.output;
  Progress(a.common.quiet, "bite").message(msg.str());
}

std::function<void()> setup_bite(CLI::App& sub) {
  auto a = std::make_shared<BiteArgs>();
  add_common(sub, a->common, kOutput | kConfig | kQuiet | kPrintDefaults, false);
  sub.add_option("--left", a->left, "fe-solve result.h5 of the left masseter");
  sub.add_option("--right", a->right, "fe-solve result.h5 of the right masseter");
  sub.add_option("--reactions", a->reactions,
                 "fe-solve result.h5 of the whole jaw: the bite force is minus the reaction of --set");
  sub.add_option("--set", a->set,
                 "reaction set: the insertion in both results (default insertion), or with --reactions the "
                 "molar's (default right_occlusal)");
  sub.add_option("--support-model", a->model, "support model of bite.csv (overrides config 'support_model')");
  sub.add_option("--summary", a->summary,
                 "also write a JSON summary: peak bite force under every support model");
  return [a]() {
    Config cfg = a->common.config.empty() ? Config::empty() : Config::from_file(a->common.config);
    masseter::BiteSettings s = masseter::read_bite_settings(cfg);
    if (!a->model.empty()) {
      bool found = false;
      for (const auto& m : s.models) found = found || m.name == a->model;
      require_input(found, "--support-model: no support model '" + a->model + "' in the config");
      s.model = a->model;
      cfg.record("support_model", a->model);
    }
    cfg.finish();
    if (mumodel::print_defaults_if_asked(cfg, a->common)) return;
    require_input(!a->common.output.empty(), "-o: an output bite.csv is required");
    check_output_path(a->common.output);
    if (!a->summary.empty()) check_output_path(a->summary);
    if (!a->reactions.empty()) {
      require_input(a->left.empty() && a->right.empty(),
                    "--reactions: give either one jaw result or --left and --right, not both");
      bite_from_reactions(*a);
      return;
    }
    require_input(!a->left.empty() && !a->right.empty(),
                  "--left and --right: both masseters' result.h5 are required");
    const bool on_muscle = s.reaction_sign == "on_muscle";
    const std::string set = a->set.empty() ? "insertion" : a->set;
    const MuscleSeries L = read_muscle(a->left, set, on_muscle), R = read_muscle(a->right, set, on_muscle);
    require_input(L.time.size() == R.time.size(), a->left + ", " + a->right + ": the results have " +
                                                      std::to_string(L.time.size()) + " and " +
                                                      std::to_string(R.time.size()) +
                                                      " time steps; both masseters need the same times");
    for (size_t k = 0; k < L.time.size(); ++k)
      require_input(std::abs(L.time[k] - R.time[k]) <= 1e-9 * std::max(1.0, std::abs(L.time[k])),
                    a->left + ", " + a->right + ": time step " + std::to_string(k) + " differs (" +
                        std::to_string(L.time[k]) + " s vs " + std::to_string(R.time[k]) + " s)");

    json summary = {{"support_model", s.model},
                    {"bite_point_m", {s.bite_point[0], s.bite_point[1], s.bite_point[2]}},
                    {"models", json::object()}};
    std::vector<masseter::BiteComponents> series;
    for (const auto& model : s.models) {
      masseter::BiteComponents best;
      double t_best = L.time.front();
      std::vector<Vec3> peak_reactions;
      std::vector<double> peak_contacts, min_contacts(model.supports.size(), INFINITY);
      for (size_t k = 0; k < L.time.size(); ++k) {
        masseter::Wrench w;
        w.force = L.load[k].force + R.load[k].force;
        w.moment = L.load[k].moment + R.load[k].moment;
        const auto sol = masseter::solve_supports(model, w);
        const int molar = masseter::bite_support(model, s.bite_point, s.bite_tolerance);
        const auto b = masseter::bite_components(-sol.reactions[molar]);
        if (!std::isfinite(b.magnitude))
          throw RuntimeError("bite force is not finite at t = " + std::to_string(L.time[k]) + " s");
        if (model.name == s.model) series.push_back(b);
        const auto contacts = masseter::contact_forces(model, sol);
        for (size_t i = 0; i < contacts.size(); ++i) min_contacts[i] = std::min(min_contacts[i], contacts[i]);
        if (k == 0 || b.magnitude > best.magnitude) {
          best = b;
          t_best = L.time[k];
          peak_reactions = sol.reactions;
          peak_contacts = contacts;
        }
      }
      json j = peak_json(best, t_best);
      j["doc"] = model.doc;
      for (size_t i = 0; i < model.supports.size(); ++i) {
        const auto& sp = model.supports[i];
        j["reactions_at_peak_N"][sp.name] = {peak_reactions[i][0], peak_reactions[i][1],
                                             peak_reactions[i][2]};
        if (sp.push.squaredNorm() == 0) continue;
        // One-sided contacts: how hard they press at the peak, and the least over time (< 0: the
        // contact would have to pull, so the model does not hold there).
        j["contact_force_at_peak_N"][sp.name] = peak_contacts[i];
        j["least_contact_force_N"][sp.name] = min_contacts[i];
      }
      summary["models"][model.name] = j;
    }
    summary["peak"] = summary["models"][s.model];

    TextWriter csv(a->common.output);
    csv.out() << "time_s,F_LR_N,F_PA_N,F_CC_N,magnitude_N,angle_deg\n" << std::setprecision(10);
    for (size_t k = 0; k < series.size(); ++k) {
      const auto& b = series[k];
      csv.out() << L.time[k] << "," << b.lr << "," << b.pa << "," << b.cc << "," << b.magnitude << ","
                << b.angle_deg << "\n";
    }
    std::unique_ptr<TextWriter> js;
    if (!a->summary.empty()) {
      js = std::make_unique<TextWriter>(a->summary);
      js->out() << summary.dump(2) << "\n";
    }
    csv.commit();
    if (js) js->commit();
    const auto& pk = summary["peak"];
    std::ostringstream msg;
    msg.precision(4);
    msg << "bite (" << s.model << "): peak " << pk["magnitude_N"].get<double>() << " N at "
        << pk["time_s"].get<double>() << " s, angle " << pk["angle_deg"].get<double>() << " deg -> "
        << a->common.output;
    Progress(a->common.quiet, "bite").message(msg.str());
  };
}

mumodel::Subcommand reg("bite",
                        "static-bite molar force: on a rigid mandible from both masseters' insertion "
                        "reactions, or (--reactions) the molar "
                        "reaction of one jaw solve",
                        setup_bite);

}  // namespace
