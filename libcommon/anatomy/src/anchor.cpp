// SPDX-License-Identifier: GPL-3.0-or-later
// The anchor c_a of Eq. 11 named by a region: the seed of one cell set (e.g. a muscle's deep head)
// nearest to that set's seed centroid moved a given distance in a given direction.
#include <cmath>
#include <limits>

#include "mumodel/anatomy/innervate.hpp"
#include "mumodel/errors.hpp"

namespace mumodel::anatomy {

std::int64_t resolve_anchor_rule(const Scaffolds& sc, InnervateSettings& s, Vec3* target) {
  if (!s.anchor_rule) return -1;
  const auto& rule = *s.anchor_rule;
  require_input(sc.has_seed_sets(),
                "key 'anchor.cell_set': the scaffolds record no cell set per seed "
                "(seed them with fibre-track 'planes')");
  const auto& names = sc.set_names();
  std::int64_t set = -1;
  std::string known;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == rule.cell_set) set = std::int64_t(i);
    known += (i ? ", " : "") + names[i];
  }
  require_input(set >= 0, "key 'anchor.cell_set': no seed lies in cell set '" + rule.cell_set +
                              "' (the scaffolds' sets: " + known + ")");
  // The centroid of the set's seeds: on a lattice, the centroid of its part of the section.
  Vec3 centroid = Vec3::Zero();
  std::int64_t n = 0;
  for (std::int64_t k = 0; k < sc.size(); ++k)
    if (sc.set_of(k) == set) {
      centroid += sc.seeds.row(k).transpose();
      ++n;
    }
  require_input(n > 0, "key 'anchor.cell_set': cell set '" + rule.cell_set + "' holds no seed");
  const Vec3 p = centroid / double(n) + rule.offset * rule.toward;
  // Snapped in the metric of Eq. 12, as the other anchors are; only to seeds of the set, so an
  // offset beyond the set's edge still anchors in it. Ties go to the lower index.
  std::int64_t best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::int64_t k = 0; k < sc.size(); ++k) {
    if (sc.set_of(k) != set) continue;
    const Vec3 d = sc.seeds.row(k).transpose() - p;
    const double d2 = d.dot(s.W * d);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = k;
    }
  }
  s.anchor = sc.seeds.row(best).transpose();
  if (target) *target = p;
  return best;
}

}  // namespace mumodel::anatomy
