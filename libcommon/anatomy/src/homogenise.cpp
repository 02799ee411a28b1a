// SPDX-License-Identifier: GPL-3.0-or-later
// Eq. 13 by Voronoi binning: a kd-tree over the evaluation points, nearest queries in parallel
// blocks (each point's answer is independent, so the result does not depend on threads), then
// a counting pass per evaluation point into CSR rows.
#include "mumodel/anatomy/homogenise.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <thread>

#include "mumodel/errors.hpp"
#include "mumodel/kdtree.hpp"

namespace mumodel::anatomy {
namespace {

// Micro point indices bucketed by a uniform grid of about `cells` cells over their bounding
// box (counting sort, stable): an O(n) spatially coherent order.
std::vector<std::int64_t> grid_order(const MatX3& p, std::int64_t cells) {
  const std::int64_t n = p.rows();
  std::vector<std::int64_t> order(n);
  if (n == 0) return order;
  const Vec3 lo = p.colwise().minCoeff().transpose(), hi = p.colwise().maxCoeff().transpose();
  const Vec3 ext = (hi - lo).cwiseMax(1e-300);
  int dims = 0;
  double vol = 1;
  for (int d = 0; d < 3; ++d)
    if (ext[d] > 1e-12 * ext.maxCoeff()) {
      ++dims;
      vol *= ext[d];
    }
  const double h = std::pow(vol / static_cast<double>(std::max<std::int64_t>(1, cells)), 1.0 / std::max(1, dims));
  std::array<std::int64_t, 3> nc{1, 1, 1};
  for (int d = 0; d < 3; ++d)
    if (ext[d] > 1e-12 * ext.maxCoeff()) nc[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>(ext[d] / h));
  std::vector<std::int64_t> cell(n), start(nc[0] * nc[1] * nc[2] + 1, 0);
  for (std::int64_t i = 0; i < n; ++i) {
    std::int64_t c = 0;
    for (int d = 0; d < 3; ++d) {
      const auto k = std::clamp<std::int64_t>(static_cast<std::int64_t>((p(i, d) - lo[d]) / ext[d] * nc[d]), 0, nc[d] - 1);
      c = c * nc[d] + k;
    }
    cell[i] = c;
    ++start[c + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  for (std::int64_t i = 0; i < n; ++i) order[start[cell[i]]++] = i;
  return order;
}

}  // namespace

HomogeniseSettings read_homogenise_settings(Config& cfg) {
  const HomogeniseSettings d;  // the defaults
  HomogeniseSettings s;
  s.quadrature = cfg.choice("points", d.quadrature, {{"quadrature", true}, {"centroid", false}},
                            "evaluation points: fe-solve's quadrature points or cell centroids");
  s.fill_empty = cfg.boolean(
      "fill_empty", d.fill_empty,
      "give evaluation points without micro points the fractions of the nearest point that has some");
  s.arc_distance =
      cfg.boolean("arc_distance", d.arc_distance,
                  "store the mean arc distance from the seed (neuromuscular junction) per unit and point");
  s.threads =
      static_cast<int>(cfg.integer("threads", d.threads, 1, 256, "threads for the nearest-point queries"));
  return s;
}

Kappa evaluation_points(const Mesh& mesh, bool quadrature) {
  Kappa k;
  k.rule = quadrature ? fe_quadrature_name() : "centroid";
  k.points_per_cell = quadrature ? static_cast<std::int64_t>(fe_quadrature(mesh.cell_type).xi.size()) : 1;
  k.points = quadrature_points(mesh, quadrature);
  return k;
}

std::vector<double> arc_from_seed(const Scaffolds& sc) {
  std::vector<double> arc(sc.points.rows(), 0.0);
  for (std::int64_t f = 0; f < sc.size(); ++f) {
    const std::int64_t a = sc.offsets[f], b = sc.offsets[f + 1], s = a + sc.seed_index[f];
    for (std::int64_t p = s + 1; p < b; ++p) arc[p] = arc[p - 1] + (sc.points.row(p) - sc.points.row(p - 1)).norm();
    for (std::int64_t p = s - 1; p >= a; --p) arc[p] = arc[p + 1] + (sc.points.row(p) - sc.points.row(p + 1)).norm();
  }
  return arc;
}

void vote(Kappa& kappa, const MatX3& micro, const std::vector<std::int32_t>& unit,
          const std::vector<double>& arc, const HomogeniseSettings& s, HomogeniseReport* report) {
  const std::int64_t n_eval = kappa.size(), n_micro = micro.rows();
  require_input(n_eval > 0, "no evaluation points");
  require_input(static_cast<std::int64_t>(unit.size()) == n_micro, "one unit per micro point expected");
  const bool with_arc = s.arc_distance && !arc.empty();
  KdTree tree(kappa.points);

  for (std::int64_t p = 0; p < n_micro; ++p)
    if (unit[p] < -1 || unit[p] >= kappa.n_units)
      throw InputError("micro point " + std::to_string(p) + " has no valid unit");
  require_input(micro.allFinite(), "micro point coordinates are not all finite");

  // Queries run in the order of a coarse grid over the micro points, so consecutive queries
  // walk the same branches of the tree (cache locality); each answer is independent of the
  // order, so the result is the same as in input order, with any number of threads.
  const std::vector<std::int64_t> order = grid_order(micro, n_eval);
  std::vector<std::int64_t> nearest(n_micro, -1);
  const int nt = static_cast<int>(std::max<std::int64_t>(1, std::min<std::int64_t>(s.threads, n_micro / 1024 + 1)));
  std::vector<std::thread> pool;
  for (int t = 0; t < nt; ++t) {
    pool.emplace_back([&, t] {
      const std::int64_t a = n_micro * t / nt, b = n_micro * (t + 1) / nt;
      for (std::int64_t q = a; q < b; ++q) {
        const std::int64_t p = order[q];
        if (unit[p] >= 0) nearest[p] = static_cast<std::int64_t>(tree.nearest(micro.row(p).transpose()));
      }
    });
  }
  for (auto& th : pool) th.join();

  // Counting sort of the voting micro points by evaluation point.
  HomogeniseReport rep;
  std::vector<std::int64_t> start(n_eval + 1, 0);
  for (std::int64_t p = 0; p < n_micro; ++p) {
    if (nearest[p] >= 0) {
      ++start[nearest[p] + 1];
      ++rep.micro_points;
    } else {
      ++rep.uninnervated_points;
    }
  }
  for (std::int64_t e = 0; e < n_eval; ++e) start[e + 1] += start[e];
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1), by_eval(rep.micro_points);
  for (std::int64_t p = 0; p < n_micro; ++p)
    if (nearest[p] >= 0) by_eval[fill[nearest[p]]++] = p;

  kappa.offsets.assign(n_eval + 1, 0);
  kappa.count.assign(n_eval, 0);
  kappa.unit.clear();
  kappa.fraction.clear();
  kappa.arc_distance.clear();
  std::vector<std::int64_t> votes(kappa.n_units, 0), stamp(kappa.n_units, -1);
  std::vector<double> arc_sum(kappa.n_units, 0.0);
  std::vector<std::int32_t> seen;
  for (std::int64_t e = 0; e < n_eval; ++e) {
    seen.clear();
    for (std::int64_t q = start[e]; q < start[e + 1]; ++q) {
      const std::int64_t p = by_eval[q];
      const std::int32_t u = unit[p];
      if (stamp[u] != e) {
        stamp[u] = e;
        votes[u] = 0;
        arc_sum[u] = 0.0;
        seen.push_back(u);
      }
      ++votes[u];
      if (with_arc) arc_sum[u] += arc[p];
    }
    std::sort(seen.begin(), seen.end());
    const std::int64_t total = start[e + 1] - start[e];
    kappa.count[e] = total;
    for (std::int32_t u : seen) {
      kappa.unit.push_back(u);
      kappa.fraction.push_back(static_cast<double>(votes[u]) / static_cast<double>(total));
      if (with_arc) kappa.arc_distance.push_back(arc_sum[u] / static_cast<double>(votes[u]));
    }
    kappa.offsets[e + 1] = static_cast<std::int64_t>(kappa.unit.size());
    if (total == 0) ++rep.empty_points;
  }

  if (s.fill_empty && rep.empty_points > 0 && rep.empty_points < n_eval) {
    // Rebuild the rows with every empty point copying the row of its nearest voted point.
    std::vector<std::int64_t> voted;
    for (std::int64_t e = 0; e < n_eval; ++e)
      if (kappa.count[e] > 0) voted.push_back(e);
    MatX3 vp(voted.size(), 3);
    for (std::size_t i = 0; i < voted.size(); ++i) vp.row(i) = kappa.points.row(voted[i]);
    KdTree donors(vp);
    Kappa out = kappa;
    out.offsets.assign(n_eval + 1, 0);
    out.unit.clear();
    out.fraction.clear();
    out.arc_distance.clear();
    for (std::int64_t e = 0; e < n_eval; ++e) {
      std::int64_t src = e;
      if (kappa.count[e] == 0) {
        src = voted[donors.nearest(kappa.points.row(e).transpose())];
        ++rep.filled_points;
      }
      for (std::int64_t j = kappa.offsets[src]; j < kappa.offsets[src + 1]; ++j) {
        out.unit.push_back(kappa.unit[j]);
        out.fraction.push_back(kappa.fraction[j]);
        if (with_arc) out.arc_distance.push_back(kappa.arc_distance[j]);
      }
      out.offsets[e + 1] = static_cast<std::int64_t>(out.unit.size());
    }
    kappa = std::move(out);
  }
  if (report) *report = rep;
}

void vote_scaffolds(Kappa& kappa, const Scaffolds& sc, const Innervation& inn, const HomogeniseSettings& s,
                    HomogeniseReport* report) {
  std::vector<std::int32_t> unit(sc.points.rows(), -1);
  for (std::int64_t f = 0; f < sc.size(); ++f)
    for (std::int64_t p = sc.offsets[f]; p < sc.offsets[f + 1]; ++p) unit[p] = inn.unit[f];
  std::vector<double> arc;
  if (s.arc_distance) arc = arc_from_seed(sc);
  vote(kappa, sc.points, unit, arc, s, report);
}

Kappa homogenise(const Mesh& mesh, const Scaffolds& sc, const Innervation& inn,
                 const HomogeniseSettings& s, HomogeniseReport* report) {
  Kappa k = evaluation_points(mesh, s.quadrature);
  k.n_units = inn.n_units;
  vote_scaffolds(k, sc, inn, s, report);
  return k;
}

}  // namespace mumodel::anatomy
