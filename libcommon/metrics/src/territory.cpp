// SPDX-License-Identifier: GPL-3.0-or-later
// MUNI, MUTA and d_c of a motor-unit territory distribution (Sect. 2.3.3, readings 8-9).
#include "mumodel/metrics/territory.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/convex_hull_2.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "mumodel/errors.hpp"
#include "mumodel/random.hpp"

namespace mumodel::metrics {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Upper bound on grid cells for the window search: beyond it cells are made larger (the
// search stays exact, only slower), so a huge extent cannot exhaust memory.
constexpr double kMaxGridCells = 1 << 24;

std::optional<Vec3> optional_vec3(Config& cfg, const std::string& key, const std::string& unit,
                                  const std::string& doc) {
  auto v = cfg.numbers_optional(key, 3, Range::any(), unit, doc);
  if (!v) return std::nullopt;
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}
}  // namespace

CrossSection fit_cross_section(const MatX3& seeds, const std::optional<Vec3>& normal) {
  require_input(seeds.rows() > 0, "no seed points");
  CrossSection c;
  c.origin = seeds.colwise().mean().transpose();
  if (normal) {
    require_input(normal->norm() > 0 && normal->allFinite(),
                  "the cross-section normal must be a non-zero vector");
    c.n = normal->normalized();
  } else {
    const MatX3 d = seeds.rowwise() - c.origin.transpose();
    Eigen::SelfAdjointEigenSolver<Mat3> es(d.transpose() * d);
    c.n = es.eigenvectors().col(0);  // eigenvalues ascending: least variance first
  }
  int big = 0, small = 0;
  for (int j = 1; j < 3; ++j) {
    if (std::abs(c.n[j]) > std::abs(c.n[big])) big = j;
    if (std::abs(c.n[j]) < std::abs(c.n[small])) small = j;
  }
  if (c.n[big] < 0) c.n = -c.n;  // a deterministic sign
  Vec3 e = Vec3::Unit(small);
  c.u = (e - e.dot(c.n) * c.n).normalized();
  c.v = c.n.cross(c.u);
  return c;
}

std::vector<int> distinct_units_in_windows(const std::vector<Eigen::Vector2d>& pts,
                                           const std::vector<std::int32_t>& unit,
                                           const std::vector<char>& counted, double side,
                                           const std::vector<Eigen::Vector2d>& centres) {
  std::vector<int> out(centres.size(), 0);
  if (pts.empty()) return out;
  Eigen::Vector2d lo = pts[0], hi = pts[0];
  for (const auto& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double cell = side;
  auto dims = [&](double c) {
    return std::array<std::int64_t, 2>{static_cast<std::int64_t>((hi.x() - lo.x()) / c) + 1,
                                       static_cast<std::int64_t>((hi.y() - lo.y()) / c) + 1};
  };
  while (static_cast<double>(dims(cell)[0]) * static_cast<double>(dims(cell)[1]) > kMaxGridCells) cell *= 2;
  const auto [nx, ny] = dims(cell);
  auto cell_of = [&](double x, double x0, std::int64_t nmax) {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((x - x0) / cell)), 0, nmax - 1);
  };
  // Points bucketed by grid cell (counting sort), only those that count.
  std::vector<std::int64_t> start(nx * ny + 1, 0), idx;
  std::vector<std::int64_t> cell_id(pts.size(), -1);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (unit[k] < 0 || !counted[unit[k]]) continue;
    cell_id[k] = cell_of(pts[k].x(), lo.x(), nx) * ny + cell_of(pts[k].y(), lo.y(), ny);
    ++start[cell_id[k] + 1];
  }
  for (std::int64_t c = 0; c < nx * ny; ++c) start[c + 1] += start[c];
  idx.resize(start.back());
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (cell_id[k] >= 0) idx[fill[cell_id[k]]++] = static_cast<std::int64_t>(k);

  const double h = 0.5 * side;
  std::vector<std::int64_t> stamp(counted.size(), -1);
  for (std::size_t w = 0; w < centres.size(); ++w) {
    const Eigen::Vector2d& c = centres[w];
    if (c.x() + h < lo.x() || c.x() - h > hi.x() || c.y() + h < lo.y() || c.y() - h > hi.y()) continue;
    const std::int64_t x0 = cell_of(c.x() - h, lo.x(), nx), x1 = cell_of(c.x() + h, lo.x(), nx);
    const std::int64_t y0 = cell_of(c.y() - h, lo.y(), ny), y1 = cell_of(c.y() + h, lo.y(), ny);
    int n = 0;
    for (std::int64_t ix = x0; ix <= x1; ++ix)
      for (std::int64_t iy = y0; iy <= y1; ++iy)
        for (std::int64_t q = start[ix * ny + iy]; q < start[ix * ny + iy + 1]; ++q) {
          const std::int64_t k = idx[q];
          if (std::abs(pts[k].x() - c.x()) > h || std::abs(pts[k].y() - c.y()) > h) continue;
          const std::int32_t u = unit[k];
          if (stamp[u] != static_cast<std::int64_t>(w)) {
            stamp[u] = static_cast<std::int64_t>(w);
            ++n;
          }
        }
    out[w] = n;
  }
  return out;
}

double hull_area(const std::vector<Eigen::Vector2d>& pts) {
  if (pts.size() < 3) return 0.0;
  std::vector<Kernel::Point_2> in, hull;
  in.reserve(pts.size());
  for (const auto& p : pts) in.emplace_back(p.x(), p.y());
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(hull));
  if (hull.size() < 3) return 0.0;
  return std::abs(CGAL::to_double(CGAL::polygon_area_2(hull.begin(), hull.end(), Kernel())));
}

double percentile(std::vector<double> x, double q) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(x.begin(), x.end());
  const double h = (static_cast<double>(x.size()) - 1.0) * q / 100.0;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= x.size()) return x.back();
  return x[lo] + (h - static_cast<double>(lo)) * (x[lo + 1] - x[lo]);
}

TerritorySettings read_territory_settings(Config& cfg) {
  TerritorySettings s;
  s.window =
      cfg.number("muni_window", s.window, Range::positive(), "m", "side of the square MUNI tissue sample");
  s.windows = static_cast<int>(cfg.integer("muni_windows", s.windows, 1, 100000000,
                                           "random MUNI windows, each centred on a fibre drawn uniformly"));
  s.count_active_only =
      cfg.choice("muni_count", s.count_active_only, {{"all", false}, {"active", true}},
                 "which units MUNI counts: all innervated units or only the recruited ones");
  s.per_fibre =
      cfg.boolean("muni_per_fibre", s.per_fibre, "also compute MUNI of the window centred on each fibre");
  s.area = cfg.number_optional("cross_section_area", Range::positive(), "m^2",
                               "cross-section area dividing MUTA (absent: convex hull of all seeds)");
  s.normal = optional_vec3(cfg, "plane_normal", "1", "normal of the seeds' cross-section (absent: fitted)");
  s.centre_of_mass = optional_vec3(cfg, "centre_of_mass", "m",
                                   "muscle centre of mass for d_c (absent: mean of all scaffold points)");
  s.active_threshold = cfg.number("active_threshold", s.active_threshold, Range::closed(0, 1), "1",
                                  "alpha_i above which a unit counts as recruited (activity input)");
  s.activity_time = cfg.number_optional(
      "activity_time", Range::any(), "s",
      "time at which recruitment is read from the activity (absent: recruited at any time)");
  return s;
}

TerritoryResult territory(const MatX3& seeds, const MatX3& points, const std::vector<std::int64_t>& offsets,
                          const std::vector<std::int32_t>& unit, int n_units, const std::vector<char>& active,
                          const TerritorySettings& s, std::uint64_t seed) {
  const std::int64_t n = seeds.rows();
  require_input(n > 0, "no scaffolds");
  require_input(static_cast<std::int64_t>(unit.size()) == n, "one unit per scaffold expected");
  require_input(static_cast<int>(active.size()) == n_units, "one active flag per unit expected");
  TerritoryResult r;
  r.plane = fit_cross_section(seeds, s.normal);
  std::vector<Eigen::Vector2d> p2(n);
  for (std::int64_t k = 0; k < n; ++k) p2[k] = r.plane.project(seeds.row(k).transpose());

  r.area_from_hull = !s.area;
  r.area = s.area ? *s.area : hull_area(p2);
  require_input(r.area > 0, "the cross-section has no area (seeds collinear?): give cross_section_area");

  // MUTA and centroids per unit.
  std::vector<std::vector<Eigen::Vector2d>> by_unit(n_units);
  r.units.assign(n_units, {});
  std::vector<std::int64_t> unit_points(n_units, 0);
  Vec3 all_sum = Vec3::Zero(), active_sum = Vec3::Zero();
  std::int64_t active_points = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    for (std::int64_t p = offsets[k]; p < offsets[k + 1]; ++p) all_sum += points.row(p).transpose();
    const std::int32_t u = unit[k];
    if (u < 0) continue;
    by_unit[u].push_back(p2[k]);
    ++r.units[u].fibres;
    for (std::int64_t p = offsets[k]; p < offsets[k + 1]; ++p) {
      r.units[u].centroid += points.row(p).transpose();
      ++unit_points[u];
      if (active[u]) {
        active_sum += points.row(p).transpose();
        ++active_points;
      }
    }
  }
  std::vector<double> muta(n_units);
  for (int u = 0; u < n_units; ++u) {
    auto& t = r.units[u];
    t.active = active[u] != 0;
    r.n_active += t.active;
    if (unit_points[u] > 0) t.centroid /= static_cast<double>(unit_points[u]);
    t.hull_area = hull_area(by_unit[u]);
    t.muta = muta[u] = t.hull_area / r.area;
    r.muta_mean += t.muta / n_units;
  }
  r.muta_p10 = percentile(muta, 10);
  r.muta_p90 = percentile(muta, 90);

  // MUNI: random windows centred on uniformly drawn fibres, and one window per fibre.
  std::vector<char> counted(n_units, 1);
  if (s.count_active_only) counted = active;
  std::mt19937_64 rng(seed);
  for (int w = 0; w < s.windows; ++w) r.window_centres.push_back(p2[uniform_index(rng, n)]);
  r.window_units = distinct_units_in_windows(p2, unit, counted, s.window, r.window_centres);
  for (int c : r.window_units) r.muni += static_cast<double>(c) / s.windows;
  if (s.per_fibre) r.fibre_muni = distinct_units_in_windows(p2, unit, counted, s.window, p2);

  // d_c (reading 9).
  r.centre_of_mass =
      s.centre_of_mass ? *s.centre_of_mass : Vec3(all_sum / static_cast<double>(points.rows()));
  if (active_points > 0) {
    r.active_centroid = active_sum / static_cast<double>(active_points);
    r.d_c = (r.active_centroid - r.centre_of_mass).norm();
  } else {
    r.d_c = std::numeric_limits<double>::quiet_NaN();
  }
  return r;
}

}  // namespace mumodel::metrics
