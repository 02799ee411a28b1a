// SPDX-License-Identifier: GPL-3.0-or-later
// Seed points on a cross-section through the middle of the muscle (Step 1, Sect. 2.2.1).
#include "mumodel/geometry/seeds.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "mumodel/errors.hpp"
#include "mumodel/geometry/cell_geometry.hpp"

namespace mumodel::geometry {
namespace {

// Uniform double in [0, 1) from the top 53 bits: the same sequence on every platform.
double uniform01(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53; }

// Lattice candidates beyond this are refused as a spacing far too small for the mesh.
constexpr double kMaxLatticePoints = 1e8;

// Per cell: -1 when not seeded, else the index into opt.cell_sets of its set (0 without sets).
std::vector<std::int64_t> seed_cells(const Mesh& m, const SeedOptions& opt) {
  std::vector<std::int64_t> set(static_cast<std::size_t>(m.n_cells()), opt.cell_sets.empty() ? 0 : -1);
  for (std::size_t i = 0; i < opt.cell_sets.size(); ++i) {
    const std::string& name = opt.cell_sets[i];
    const auto it = m.cell_sets.find(name);
    require_input(it != m.cell_sets.end(), "the mesh has no cell set '" + name + "' to seed in");
    for (const std::int64_t c : it->second) {
      if (set[c] >= 0 && set[c] != std::int64_t(i))
        throw InputError("cell sets '" + opt.cell_sets[set[c]] + "' and '" + name +
                         "' of one seed plane share cell " + std::to_string(c) +
                         " (a seed must lie in one set)");
      set[c] = std::int64_t(i);
    }
  }
  if (!opt.within_sets.empty()) {
    const std::vector<char> in = cells_in_sets(m, opt.within_sets, "within_sets");
    for (std::int64_t c = 0; c < m.n_cells(); ++c)
      if (!in[c]) set[c] = -1;
  }
  if (opt.muscle_only && m.gamma.size() == m.n_cells())
    for (std::int64_t c = 0; c < m.n_cells(); ++c)
      if (!(m.gamma[c] > opt.muscle_threshold)) set[c] = -1;
  return set;
}

std::vector<char> muscle_cells(const Mesh& m, const SeedOptions& opt) {
  const auto set = seed_cells(m, opt);
  std::vector<char> use(set.size());
  for (std::size_t c = 0; c < set.size(); ++c) use[c] = set[c] >= 0;
  return use;
}

}  // namespace

std::vector<char> cells_in_sets(const Mesh& m, const std::vector<std::string>& names,
                                const std::string& key) {
  std::vector<char> in(static_cast<std::size_t>(m.n_cells()), 0);
  for (const auto& name : names) {
    const auto it = m.cell_sets.find(name);
    require_input(it != m.cell_sets.end(), "key '" + key + "': the mesh has no cell set '" + name + "'");
    for (const std::int64_t c : it->second) in[c] = 1;
  }
  return in;
}

Vec3 mean_fibre_direction(const Mesh& m, const std::vector<char>& use) {
  Mat3 S = Mat3::Zero();
  for (std::int64_t c = 0; c < m.n_cells(); ++c) {
    if (!use[c]) continue;
    const auto xi = reference_centroid(m.cell_type);
    const Vec3 a = m.fibre_at(c, xi.data());
    S += cell_measure(m, c) * a * a.transpose();
  }
  require_input(S.trace() > 0, "no muscle cells to take the mean fibre direction from");
  Eigen::SelfAdjointEigenSolver<Mat3> es(S);
  Vec3 d = es.eigenvectors().col(2).normalized();
  Eigen::Index k;
  d.cwiseAbs().maxCoeff(&k);
  if (d[k] < 0) d = -d;
  return d;
}

CrossSection cross_section(const Mesh& m, const SeedOptions& opt) {
  CrossSection cs;
  const auto use = muscle_cells(m, opt);
  if (opt.centre) {
    cs.centre = *opt.centre;
  } else {
    Vec3 sum = Vec3::Zero();
    double vol = 0.0;
    for (std::int64_t c = 0; c < m.n_cells(); ++c) {
      if (!use[c]) continue;
      const double v = cell_measure(m, c);
      sum += v * m.centroid(c);
      vol += v;
    }
    require_input(vol > 0, "the mesh has no muscle cells (gamma > muscle_threshold)");
    cs.centre = sum / vol;
  }
  if (m.dim() == 2) {
    cs.centre[2] = 0.0;
    cs.axis = Vec3::UnitZ();
    cs.u = Vec3::UnitX();
    cs.v = Vec3::UnitY();
    return cs;
  }
  cs.axis = opt.axis ? opt.axis->normalized() : mean_fibre_direction(m, use);
  if (!opt.centre && opt.centre_rule == CentreRule::mid_height) {
    // The middle of the seeded cells' nodes along the normal, keeping the centroid in-plane.
    double h0 = INFINITY, h1 = -INFINITY;
    for (std::int64_t c = 0; c < m.n_cells(); ++c) {
      if (!use[c]) continue;
      for (Eigen::Index a = 0; a < m.cells.cols(); ++a) {
        const double h = (m.nodes.row(m.cells(c, a)).transpose() - cs.centre).dot(cs.axis);
        h0 = std::min(h0, h);
        h1 = std::max(h1, h);
      }
    }
    cs.centre += 0.5 * (h0 + h1) * cs.axis;
  } else if (!opt.centre && !opt.between.empty()) {
    double top = -INFINITY, bottom = INFINITY;
    for (int i = 0; i < 2; ++i) {
      const auto it = m.node_sets.find(opt.between[i]);
      require_input(it != m.node_sets.end() && !it->second.empty(),
                    "key 'centre.between': the mesh has no (non-empty) node set '" + opt.between[i] + "'");
      for (const auto n : it->second) {
        const double h = (m.nodes.row(n).transpose() - cs.centre).dot(cs.axis);
        if (i == 0)
          top = std::max(top, h);
        else
          bottom = std::min(bottom, h);
      }
    }
    require_input(top < bottom, "key 'centre.between': node set '" + opt.between[0] +
                                    "' reaches above the lowest node of '" + opt.between[1] +
                                    "' along the plane's normal: no plane lies between them");
    cs.centre += 0.5 * (top + bottom) * cs.axis;
  }
  // u: the coordinate axis least aligned with the normal, projected into the plane.
  Eigen::Index k;
  cs.axis.cwiseAbs().minCoeff(&k);
  const Vec3 e = Vec3::Unit(k);
  cs.u = (e - e.dot(cs.axis) * cs.axis).normalized();
  cs.v = cs.axis.cross(cs.u);
  return cs;
}

MatX3 make_seeds(const PointLocator& loc, const CrossSection& cs, const SeedOptions& opt,
                 std::vector<std::int64_t>* set_of_seed) {
  const Mesh& m = loc.mesh();
  const auto set = seed_cells(m, opt);
  // Extent of the mesh projected on the plane.
  double s0 = INFINITY, s1 = -INFINITY, t0 = INFINITY, t1 = -INFINITY;
  for (std::int64_t n = 0; n < m.n_nodes(); ++n) {
    const Vec3 d = m.nodes.row(n).transpose() - cs.centre;
    s0 = std::min(s0, d.dot(cs.u));
    s1 = std::max(s1, d.dot(cs.u));
    t0 = std::min(t0, d.dot(cs.v));
    t1 = std::max(t1, d.dot(cs.v));
  }
  std::vector<Vec3> seeds;
  std::vector<std::int64_t> seed_set;
  auto accept = [&](const Vec3& p) {
    const auto l = loc.locate(p);
    if (!l || set[l->cell] < 0) return false;
    seed_set.push_back(set[l->cell]);
    return true;
  };
  if (!opt.random) {
    require_input(opt.spacing > 0, "spacing must be positive");
    const double h = opt.spacing, off = opt.lattice_offset;
    const auto i0 = std::int64_t(std::floor(s0 / h - off)), i1 = std::int64_t(std::ceil(s1 / h - off));
    const auto j0 = std::int64_t(std::floor(t0 / h - off)), j1 = std::int64_t(std::ceil(t1 / h - off));
    require_input(double(i1 - i0 + 1) * double(j1 - j0 + 1) <= kMaxLatticePoints,
                  "spacing " + std::to_string(h) + " m gives more than 1e8 lattice points");
    for (std::int64_t j = j0; j <= j1; ++j)
      for (std::int64_t i = i0; i <= i1; ++i) {
        const Vec3 p = cs.centre + (double(i) + off) * h * cs.u + (double(j) + off) * h * cs.v;
        if (accept(p)) seeds.push_back(p);
      }
  } else {
    require_input(opt.count > 0, "count must be positive");
    std::mt19937_64 gen(opt.seed);
    const std::int64_t max_attempts = opt.count * opt.max_attempts_per_seed;
    for (std::int64_t a = 0; a < max_attempts && std::int64_t(seeds.size()) < opt.count; ++a) {
      const double s = s0 + (s1 - s0) * uniform01(gen), t = t0 + (t1 - t0) * uniform01(gen);
      const Vec3 p = cs.centre + s * cs.u + t * cs.v;
      if (accept(p)) seeds.push_back(p);
    }
    if (std::int64_t(seeds.size()) < opt.count)
      throw InputError("only " + std::to_string(seeds.size()) + " of " + std::to_string(opt.count) +
                       " random seeds fell inside the muscle cross-section");
  }
  MatX3 out(std::int64_t(seeds.size()), 3);
  for (std::size_t k = 0; k < seeds.size(); ++k) out.row(k) = seeds[k].transpose();
  if (set_of_seed) *set_of_seed = std::move(seed_set);
  return out;
}

}  // namespace mumodel::geometry
