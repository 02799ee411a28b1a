// SPDX-License-Identifier: GPL-3.0-or-later
// The static bite over time (Sect. 2.3.3, Step 3): equilibrium of the rigid mandible under both
// masseters' loads at every step and support model, and the bite of a jaw solve's molar reaction.
#include "mumodel/masseter/bite_run.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iomanip>

#include "mumodel/errors.hpp"

namespace mumodel::masseter {

namespace {

json peak_json(const BiteComponents& b, double t) {
  return {{"time_s", t},
          {"magnitude_N", b.magnitude},
          {"angle_deg", b.angle_deg},
          {"F_LR_N", b.lr},
          {"F_PA_N", b.pa},
          {"F_CC_N", b.cc}};
}

Vec3 at(const std::vector<double>& flat, std::size_t k) {
  return Vec3(flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]);
}

void require_same_times(const LoadSeries& L, const LoadSeries& R, const std::string& lp,
                        const std::string& rp) {
  require_input(L.time.size() == R.time.size(),
                lp + ", " + rp + ": the results have " + std::to_string(L.time.size()) + " and " +
                    std::to_string(R.time.size()) + " time steps; both masseters need the same times");
  for (size_t k = 0; k < L.time.size(); ++k)
    require_input(std::abs(L.time[k] - R.time[k]) <= 1e-9 * std::max(1.0, std::abs(L.time[k])),
                  lp + ", " + rp + ": time step " + std::to_string(k) + " differs (" +
                      std::to_string(L.time[k]) + " s vs " + std::to_string(R.time[k]) + " s)");
}

// One support model over time: its peak in JSON, and its bite series when `series` is given.
json model_peak(const BiteSettings& s, const SupportModel& model, const LoadSeries& L, const LoadSeries& R,
                std::vector<BiteComponents>* series) {
  BiteComponents best;
  double t_best = L.time.front();
  std::vector<Vec3> peak_reactions;
  std::vector<double> peak_contacts, min_contacts(model.supports.size(), INFINITY);
  for (size_t k = 0; k < L.time.size(); ++k) {
    Wrench w;
    w.force = L.load[k].force + R.load[k].force;
    w.moment = L.load[k].moment + R.load[k].moment;
    const auto sol = solve_supports(model, w);
    const int molar = bite_support(model, s.bite_point, s.bite_tolerance);
    const auto b = bite_components(-sol.reactions[molar]);
    if (!std::isfinite(b.magnitude))
      throw RuntimeError("bite force is not finite at t = " + std::to_string(L.time[k]) + " s");
    if (series) series->push_back(b);
    const auto contacts = contact_forces(model, sol);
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
    j["reactions_at_peak_N"][sp.name] = {peak_reactions[i][0], peak_reactions[i][1], peak_reactions[i][2]};
    if (sp.push.squaredNorm() == 0) continue;
    // One-sided contacts: how hard they press at the peak, and the least over time (< 0: the
    // contact would have to pull, so the model does not hold there).
    j["contact_force_at_peak_N"][sp.name] = peak_contacts[i];
    j["least_contact_force_N"][sp.name] = min_contacts[i];
  }
  return j;
}

}  // namespace

LoadSeries mandible_load(const ReactionSeries& r, bool on_muscle) {
  LoadSeries s;
  s.time = r.time;
  const double sign = on_muscle ? -1.0 : 1.0;
  for (size_t k = 0; k < r.time.size(); ++k) {
    const Vec3 F = at(r.force, k), M = at(r.moment, k);
    Wrench w;
    w.force = sign * F;
    w.moment = sign * (M + r.point.cross(F));
    s.load.push_back(w);
  }
  return s;
}

LoadSeries mandible_load(const std::vector<ReactionSeries>& parts, bool on_muscle) {
  LoadSeries sum = mandible_load(parts.front(), on_muscle);
  for (size_t p = 1; p < parts.size(); ++p) {
    const LoadSeries l = mandible_load(parts[p], on_muscle);
    for (size_t k = 0; k < sum.load.size(); ++k) {
      sum.load[k].force += l.load[k].force;
      sum.load[k].moment += l.load[k].moment;
    }
  }
  return sum;
}

StaticBite static_bite(const BiteSettings& s, const LoadSeries& left, const LoadSeries& right,
                       const std::string& left_path, const std::string& right_path) {
  require_same_times(left, right, left_path, right_path);
  StaticBite b;
  b.time = left.time;
  b.summary = {{"support_model", s.model},
               {"bite_point_m", {s.bite_point[0], s.bite_point[1], s.bite_point[2]}},
               {"models", json::object()}};
  for (const auto& model : s.models)
    b.summary["models"][model.name] =
        model_peak(s, model, left, right, model.name == s.model ? &b.series : nullptr);
  b.summary["peak"] = b.summary["models"][s.model];
  return b;
}

void write_static_bite_csv(std::ostream& os, const StaticBite& b) {
  os << "time_s,F_LR_N,F_PA_N,F_CC_N,magnitude_N,angle_deg\n" << std::setprecision(10);
  for (size_t k = 0; k < b.series.size(); ++k) {
    const auto& c = b.series[k];
    os << b.time[k] << "," << c.lr << "," << c.pa << "," << c.cc << "," << c.magnitude << "," << c.angle_deg
       << "\n";
  }
}

ReactionBite bite_from_reactions(const std::vector<double>& time,
                                 const std::map<std::string, std::vector<double>>& forces,
                                 const std::vector<std::string>& names, const std::string& set,
                                 const std::string& result_path) {
  const auto f = forces.find(set);
  if (f == forces.end()) {
    std::string have;
    for (const auto& s : names) have += (have.empty() ? "" : ", ") + s;
    throw InputError(result_path + ": no reaction set '" + set +
                     "' (it has: " + (have.empty() ? "none" : have) +
                     "); list it under 'reactions' in fe-solve's boundary conditions");
  }
  require_input(!time.empty(), result_path + ": the result has no time steps");
  ReactionBite b;
  b.time = time;
  for (size_t k = 0; k < time.size(); ++k) {
    b.rows.push_back(bite_table(bite_force_from_reaction(at(f->second, k))));
    if (!std::isfinite(b.rows.back().components.magnitude))
      throw RuntimeError("bite force is not finite at t = " + std::to_string(time[k]) + " s");
    if (b.rows[k].components.magnitude > b.rows[b.peak].components.magnitude) b.peak = k;
  }
  const auto& row = b.rows[b.peak];
  json pk = peak_json(row.components, time[b.peak]);
  pk["elevation_deg"] = row.elevation_deg;
  pk["sagittal_deg"] = row.sagittal_deg;
  Vec3 sum = Vec3::Zero();
  double largest = 0;
  for (const auto& name : names) {
    const Vec3 F = at(forces.at(name), b.peak);
    pk["reactions_at_peak_N"][name] = {F[0], F[1], F[2]};
    sum += F;
    largest = std::max(largest, F.norm());
  }
  pk["sum_of_reactions_at_peak_N"] = {sum[0], sum[1], sum[2]};
  pk["largest_reaction_at_peak_N"] = largest;
  b.summary = {
      {"source", "reactions"},
      {"result", result_path},
      {"set", set},
      {"sign", "bite force = minus the reaction of the set (the force the molar exerts on its support)"},
      {"peak", pk}};
  return b;
}

void write_reaction_bite_csv(std::ostream& os, const ReactionBite& b) {
  os << "time_s,F_LR_N,F_PA_N,F_CC_N,magnitude_N,angle_deg,elevation_deg,sagittal_deg\n"
     << std::setprecision(10);
  for (size_t k = 0; k < b.rows.size(); ++k) {
    const auto& c = b.rows[k].components;
    os << b.time[k] << "," << c.lr << "," << c.pa << "," << c.cc << "," << c.magnitude << "," << c.angle_deg
       << "," << b.rows[k].elevation_deg << "," << b.rows[k].sagittal_deg << "\n";
  }
}

}  // namespace mumodel::masseter
