// SPDX-License-Identifier: GPL-3.0-or-later
// Motor-unit territory metrics (Sect. 2.3.3): MUNI (distinct units in 5 x 5 mm windows,
// docs/parameters.md reading 8), MUTA (convex hull of a unit's seeds / cross-section area) and d_c
// (centre of mass to the centroid of the recruited units' fibre points, reading 9).
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/types.hpp"

namespace mumodel::metrics {

// An orthonormal frame of the seeds' cross-section plane: u, v in the plane, normal n.
struct CrossSection {
  Vec3 origin = Vec3::Zero(), u = Vec3::UnitX(), v = Vec3::UnitY(), n = Vec3::UnitZ();
  Eigen::Vector2d project(const Vec3& p) const { return {(p - origin).dot(u), (p - origin).dot(v)}; }
};
// Plane through the seeds' mean, normal = least-variance direction (or `normal` when given);
// u is the coordinate axis least aligned with n projected onto the plane, so a plane z = const
// gets u = x, v = y.
CrossSection fit_cross_section(const MatX3& seeds, const std::optional<Vec3>& normal = std::nullopt);

// Distinct counted units among points (2D) inside the closed square of side `side` centred on
// each centre. unit[k] < 0 or !counted[unit] do not count.
std::vector<int> distinct_units_in_windows(const std::vector<Eigen::Vector2d>& pts,
                                           const std::vector<std::int32_t>& unit,
                                           const std::vector<char>& counted, double side,
                                           const std::vector<Eigen::Vector2d>& centres);

// Area of the convex hull of 2D points (CGAL); 0 for fewer than 3 points or collinear ones.
double hull_area(const std::vector<Eigen::Vector2d>& pts);

// Percentile q in [0, 100] by linear interpolation between order statistics (the "type 7"
// definition of Hyndman and Fan 1996, numpy's default); NaN for an empty sample.
double percentile(std::vector<double> x, double q);

// The initialisers are the config's defaults (read_territory_settings takes them from here).
struct TerritorySettings {
  double window = 0.005;                // MUNI window side [m]
  int windows = 5;                      // random MUNI windows (paper: five)
  bool count_active_only = false;       // MUNI counts only recruited units
  bool per_fibre = true;                // MUNI of the window centred on each fibre
  std::optional<double> area;           // cross-section area [m^2]; empty: hull of all seeds
  std::optional<Vec3> normal;           // cross-section normal; empty: fitted
  std::optional<Vec3> centre_of_mass;   // [m]; empty: mean of all scaffold points
  double active_threshold = 1e-3;       // alpha above which a unit counts as recruited
  std::optional<double> activity_time;  // [s]; empty: recruited at any time
};
TerritorySettings read_territory_settings(Config& cfg);

struct UnitTerritory {
  std::int64_t fibres = 0;
  double hull_area = 0;  // [m^2]
  double muta = 0;       // hull_area / cross-section area
  bool active = false;
  Vec3 centroid = Vec3::Zero();  // of its fibre points [m]
};

struct TerritoryResult {
  CrossSection plane;
  double area = 0;  // cross-section area used [m^2]
  bool area_from_hull = true;
  std::vector<Eigen::Vector2d> window_centres;
  std::vector<int> window_units;
  double muni = 0;              // mean of window_units
  std::vector<int> fibre_muni;  // per fibre (empty unless per_fibre)
  std::vector<UnitTerritory> units;
  double muta_p10 = 0, muta_p90 = 0, muta_mean = 0;
  Vec3 centre_of_mass = Vec3::Zero(), active_centroid = Vec3::Zero();
  double d_c = 0;
  int n_active = 0;
};

// seeds n_sc x 3, points/offsets of the scaffolds' micro points, unit per scaffold (-1: none),
// active per unit.
TerritoryResult territory(const MatX3& seeds, const MatX3& points, const std::vector<std::int64_t>& offsets,
                          const std::vector<std::int32_t>& unit, int n_units, const std::vector<char>& active,
                          const TerritorySettings& s, std::uint64_t seed);

}  // namespace mumodel::metrics
