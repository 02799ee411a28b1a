// SPDX-License-Identifier: GPL-3.0-or-later
// One kappa for a mesh of several bodies (Eq. 13 per muscle): each part's rows equal the kappa
// of that part's cells homogenised alone (an invariant), muscle rows sum to one (partition of
// unity), cells in no part (bone) have no motor unit.
#include <gtest/gtest.h>

#include <random>

#include "mumodel/anatomy/homogenise.hpp"
#include "mumodel/errors.hpp"

using namespace mumodel;
using namespace mumodel::anatomy;

namespace {

constexpr double kH = 1e-3;  // cell size [m]

// nx x 2 x 2 hex8 cells of kH, cell index i + nx (j + 2 k); "a" for i < 2, "bone" for i = 2, 3,
// "b" for i >= 4.
Mesh bar(int nx) {
  Mesh m;
  m.cell_type = CellType::hex8;
  const int ny = 2, nz = 2;
  auto node = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  m.nodes.resize((nx + 1) * (ny + 1) * (nz + 1), 3);
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.nodes.row(node(i, j, k)) << i * kH, j * kH, k * kH;
  m.cells.resize(nx * ny * nz, 8);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int c = i + nx * (j + ny * k);
        m.cells.row(c) << node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k),
            node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1);
        m.cell_sets[i < 2 ? "a" : (i < 4 ? "bone" : "b")].push_back(c);
      }
  m.fibre_direction = MatX3::Zero(m.n_cells(), 3);
  m.fibre_direction.col(0).setOnes();
  m.gamma = Eigen::VectorXd::Ones(m.n_cells());
  return m;
}

// The cells of `sets` alone (same nodes, cells in their original order).
Mesh only(const Mesh& m, const std::vector<std::string>& sets) {
  std::vector<std::int64_t> keep;
  for (std::int64_t c = 0; c < m.n_cells(); ++c)
    for (const auto& s : sets)
      for (const auto x : m.cell_sets.at(s))
        if (x == c) keep.push_back(c);
  Mesh out = m;
  out.cell_sets.clear();
  out.cells.resize(std::int64_t(keep.size()), 8);
  out.fibre_direction.resize(std::int64_t(keep.size()), 3);
  out.gamma.resize(std::int64_t(keep.size()));
  for (std::size_t i = 0; i < keep.size(); ++i) {
    out.cells.row(std::int64_t(i)) = m.cells.row(keep[i]);
    out.fibre_direction.row(std::int64_t(i)) = m.fibre_direction.row(keep[i]);
    out.gamma[std::int64_t(i)] = m.gamma[keep[i]];
  }
  return out;
}

// `n` straight scaffolds along y of 9 points each, seeds uniform in [x0, x1] x [0, 2 kH] x [0, 2 kH]
// (their points reach beyond the box in y: they still vote, for the nearest point of their part).
Scaffolds scaffolds(int n, double x0, double x1, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Scaffolds s;
  s.seeds.resize(n, 3);
  s.points.resize(9 * n, 3);
  s.offsets.push_back(0);
  for (int f = 0; f < n; ++f) {
    const Vec3 x(x0 + (x1 - x0) * u(g), 2 * kH * u(g), 2 * kH * u(g));
    s.seeds.row(f) = x.transpose();
    for (int p = 0; p < 9; ++p) s.points.row(9 * f + p) = (x + Vec3(0, (p - 4) * 0.6 * kH, 0)).transpose();
    s.offsets.push_back(9 * (f + 1));
    s.seed_index.push_back(4);
  }
  return s;
}

Innervation units(std::int64_t n_scaffolds, int n_units, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  Innervation v;
  v.n_units = n_units;
  for (std::int64_t f = 0; f < n_scaffolds; ++f) v.unit.push_back(f % 7 == 0 ? -1 : int(g() % n_units));
  return v;
}

}  // namespace

TEST(HomogeniseParts, EachPartEqualsThatPartAloneAndBoneIsPassive) {
  const Mesh m = bar(6);
  // Part a's scaffolds reach over into the bone and part b (x up to 3.5 mm); b's into a.
  const Scaffolds sa = scaffolds(400, 0.0, 3.5 * kH, 1), sb = scaffolds(500, 0.5 * kH, 6 * kH, 2);
  const Innervation ia = units(sa.size(), 5, 3), ib = units(sb.size(), 5, 4);
  for (const bool quadrature : {true, false}) {
    HomogeniseSettings s;
    s.quadrature = quadrature;
    std::vector<HomogeniseReport> reps;
    const Kappa k = homogenise_parts(m, {{{"a"}, &sa, &ia}, {{"b"}, &sb, &ib}}, s, &reps);
    const Kappa whole = evaluation_points(m, quadrature);
    ASSERT_EQ(k.size(), whole.size());
    EXPECT_EQ(k.points, whole.points);
    EXPECT_EQ(k.n_units, 5);
    ASSERT_EQ(reps.size(), 2u);
    validate_kappa(k, "parts");
    const std::int64_t ppc = k.points_per_cell;
    for (const auto& [set, sc, inn] : {std::tuple{"a", &sa, &ia}, std::tuple{"b", &sb, &ib}}) {
      const Kappa alone = homogenise(only(m, {set}), *sc, *inn, s);
      const auto& cells = m.cell_sets.at(set);
      ASSERT_EQ(alone.size(), std::int64_t(cells.size()) * ppc);
      for (std::size_t i = 0; i < cells.size(); ++i)
        for (std::int64_t q = 0; q < ppc; ++q) {
          const std::int64_t e = cells[i] * ppc + q, r = std::int64_t(i) * ppc + q;
          ASSERT_EQ(k.count[e], alone.count[r]);
          ASSERT_GT(k.count[e], 0) << "muscle point " << e << " got no micro point";
          ASSERT_EQ(k.offsets[e + 1] - k.offsets[e], alone.offsets[r + 1] - alone.offsets[r]);
          double sum = 0;
          for (std::int64_t j = 0; j < k.offsets[e + 1] - k.offsets[e]; ++j) {
            EXPECT_EQ(k.unit[k.offsets[e] + j], alone.unit[alone.offsets[r] + j]);
            EXPECT_EQ(k.fraction[k.offsets[e] + j], alone.fraction[alone.offsets[r] + j]);
            EXPECT_EQ(k.arc_distance[k.offsets[e] + j], alone.arc_distance[alone.offsets[r] + j]);
            sum += k.fraction[k.offsets[e] + j];
          }
          EXPECT_NEAR(sum, 1.0, 1e-14);  // partition of unity
        }
    }
    for (const auto c : m.cell_sets.at("bone"))
      for (std::int64_t q = 0; q < ppc; ++q) {
        const std::int64_t e = c * ppc + q;
        EXPECT_EQ(k.offsets[e + 1], k.offsets[e]);
        EXPECT_EQ(k.count[e], 0);
      }
    // Every innervated point of a part voted in that part: 9 per scaffold with a unit.
    std::int64_t innervated = 0;
    for (const auto u : ia.unit) innervated += u >= 0;
    EXPECT_EQ(reps[0].micro_points, 9 * innervated);
  }
}

TEST(HomogeniseParts, OnePartOverTheWholeMeshIsHomogenise) {
  const Mesh m = bar(6);
  const Scaffolds sc = scaffolds(600, 0, 6 * kH, 5);
  const Innervation inn = units(sc.size(), 4, 6);
  const HomogeniseSettings s;
  const Kappa k = homogenise_parts(m, {{{"a", "bone", "b"}, &sc, &inn}}, s);
  const Kappa h = homogenise(m, sc, inn, s);
  EXPECT_EQ(k.offsets, h.offsets);
  EXPECT_EQ(k.unit, h.unit);
  EXPECT_EQ(k.fraction, h.fraction);
  EXPECT_EQ(k.count, h.count);
  EXPECT_EQ(k.arc_distance, h.arc_distance);
}

TEST(HomogeniseParts, Refusals) {
  Mesh m = bar(6);
  m.cell_sets["ab"] = {0, 5};  // cell 0 is in a, cell 5 in b
  const Scaffolds sc = scaffolds(50, 0, 6 * kH, 7);
  const Innervation i5 = units(sc.size(), 5, 8), i6 = units(sc.size(), 6, 9);
  const HomogeniseSettings s;
  auto refused = [&](const std::vector<HomogenisePart>& parts, const std::string& what) {
    try {
      homogenise_parts(m, parts, s);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused({{{"a"}, &sc, &i5}, {{"ab"}, &sc, &i5}},
          "parts 1 and 2 overlap: cell 0 is in cell sets 'a' and 'ab'");
  refused({{{"a"}, &sc, &i5}, {{"nope"}, &sc, &i5}}, "part 2: the mesh has no cell set 'nope'");
  refused({{{"a"}, &sc, &i5}, {{"b"}, &sc, &i6}}, "part 2 has 6 motor units, part 1 5");
  refused({}, "no part");
  const Scaffolds fewer = scaffolds(10, 0, kH, 1);
  refused({{{"a"}, &fewer, &i5}}, "the innervation is for 50 scaffolds, not 10");
}
