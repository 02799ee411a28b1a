// SPDX-License-Identifier: GPL-3.0-or-later
// `metrics bite` as functions over plain series (Sect. 2.3.3, Step 3): the static bite of both
// masseters' insertion loads under every support model, or the bite of one jaw solve from its
// molar's reaction; the peaks, the summary and the bite.csv table.
#pragma once
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "mumodel/masseter/bite.hpp"
#include "mumodel/masseter/jaw.hpp"

namespace mumodel::masseter {

// One reaction set of a finite-element result: per step its force [N] and moment [N m] about
// `point` (x, y, z per step, as the result stores them).
struct ReactionSeries {
  std::vector<double> time, force, moment;
  Vec3 point = Vec3::Zero();
};

// A masseter's insertion reaction as the load it puts on the mandible, moment about the origin.
// `on_muscle`: the reaction is the force on the muscle (fe-solve's), so the mandible gets minus it.
struct LoadSeries {
  std::vector<double> time;
  std::vector<Wrench> load;
};
LoadSeries mandible_load(const ReactionSeries& r, bool on_muscle);
// Several sets' loads summed (e.g. both heads' origins of the finite-element jaw); `parts` share
// their times (not empty).
LoadSeries mandible_load(const std::vector<ReactionSeries>& parts, bool on_muscle);

// The static bite over time: every support model's peak (largest magnitude) with its support
// reactions and contact forces in `summary`, and the series of s.model for bite.csv. `left` and
// `right` must share their times (InputError naming the files).
struct StaticBite {
  std::vector<double> time;
  std::vector<BiteComponents> series;
  json summary;
};
StaticBite static_bite(const BiteSettings& s, const LoadSeries& left, const LoadSeries& right,
                       const std::string& left_path, const std::string& right_path);
// time_s,F_LR_N,F_PA_N,F_CC_N,magnitude_N,angle_deg
void write_static_bite_csv(std::ostream& os, const StaticBite& b);

// The bite of one jaw solve: minus `set`'s reaction at every step; the summary holds the peak,
// every reaction set's force there and their sum (zero in equilibrium when the sets hold every
// support). `forces` are all reaction sets' force series in the result's order `names`.
struct ReactionBite {
  std::vector<double> time;
  std::vector<BiteTable> rows;
  std::size_t peak = 0;
  json summary;
};
ReactionBite bite_from_reactions(const std::vector<double>& time,
                                 const std::map<std::string, std::vector<double>>& forces,
                                 const std::vector<std::string>& names, const std::string& set,
                                 const std::string& result_path);
// time_s,F_LR_N,F_PA_N,F_CC_N,magnitude_N,angle_deg,elevation_deg,sagittal_deg
void write_reaction_bite_csv(std::ostream& os, const ReactionBite& b);

}  // namespace mumodel::masseter
