// SPDX-License-Identifier: GPL-3.0-or-later
// Several surfaces in one mesh (mesh from-surface with `surfaces`) and node sets by proximity:
// lens volumes of two overlapping spheres against the analytic value and its convergence,
// conforming interfaces (shared nodes, no duplicates), proximity counts derived by hand.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "mesh_measures.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/geometry/box.hpp"
#include "mumodel/geometry/node_sets.hpp"
#include "mumodel/geometry/surface_mesh.hpp"
#include "run_tool.hpp"
#include "sphere_soup.hpp"

using namespace mumodel;

namespace {

constexpr double kPi = 3.14159265358979323846;

using mumodel_test::tet_volume;

double set_volume(const Mesh& m, const std::string& set) {
  double v = 0;
  for (auto c : m.cell_sets.at(set)) v += tet_volume(m, c);
  return v;
}

geometry::SurfaceMeshOptions two_part_options(const std::string& a, const std::string& b, double size) {
  geometry::SurfaceMeshOptions o;
  o.size = size;
  o.parts = {{a, "a", true, 2}, {b, "b", true, 1}};
  return o;
}

// The smallest distance between two distinct nodes (0 for a duplicate).
double closest_pair(const Mesh& m) {
  std::vector<std::int64_t> order(m.n_nodes());
  for (std::int64_t i = 0; i < m.n_nodes(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto x, auto y) { return m.nodes(x, 0) < m.nodes(y, 0); });
  double best = HUGE_VAL;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && m.nodes(order[j], 0) - m.nodes(order[i], 0) < best; ++j)
      best = std::min(best, (m.nodes.row(order[i]) - m.nodes.row(order[j])).norm());
  return best;
}

// Every interface side's face is a face of a cell of the other set (the parts share it).
void expect_conforming(const Mesh& m, const std::string& a, const std::string& b) {
  const std::string name = geometry::interface_set_name(a, b);
  ASSERT_TRUE(m.side_sets.count(name)) << name;
  const auto& other = m.cell_sets.at(std::max(a, b));
  std::set<std::vector<std::int64_t>> faces_of_other;
  for (auto c : other)
    for (int f = 0; f < 4; ++f) {
      std::vector<std::int64_t> k;
      for (int i : face_nodes(m.cell_type, f)) k.push_back(m.cells(c, i));
      std::sort(k.begin(), k.end());
      faces_of_other.insert(k);
    }
  for (const Side& s : m.side_sets.at(name)) {
    std::vector<std::int64_t> k;
    for (int i : face_nodes(m.cell_type, s.face)) k.push_back(m.cells(s.cell, i));
    std::sort(k.begin(), k.end());
    EXPECT_TRUE(faces_of_other.count(k)) << "side of cell " << s.cell;
  }
}

}  // namespace

// Sphere a (priority 2) keeps the lens; b is its sphere minus the lens. Lens of two spheres of
// radius R, centres d apart: V = pi (4R + d)(2R - d)^2 / 12. The mesh's surfaces lie within
// facet_distance of the input's, so each set's volume error is bounded by its area times that
// (plus the input polyhedra's own deficit); refinement halves size and facet_distance together.
TEST(MultiSurface, OverlappingSpheresGiveTheLensVolume) {
  mumodel_test::TempDir dir("lens");
  const double R = 0.01, d = 0.01;
  mumodel_test::write_off(dir / "a.off", {mumodel_test::sphere(R, Vec3::Zero(), 6)});
  mumodel_test::write_off(dir / "b.off", {mumodel_test::sphere(R, Vec3(d, 0, 0), 6)});
  const double sphere = 4.0 / 3.0 * kPi * R * R * R;
  const double lens = kPi * (4 * R + d) * (2 * R - d) * (2 * R - d) / 12.0;
  // Measured with 4, 2 and 1 mm: relative errors of b 1.2e-2, 5.1e-3, 2.6e-3 (order 1.2, 1.0:
  // first order, as facet_distance = size / 40); the test runs the first two.
  const std::vector<double> sizes =
      mumodel_test::kSanitized ? std::vector<double>{0.006, 0.004} : std::vector<double>{0.004, 0.002};
  std::vector<double> err_b;
  for (double h : sizes) {
    geometry::SurfaceMeshOptions o = two_part_options(dir / "a.off", dir / "b.off", h);
    const Mesh m = geometry::mesh_surfaces(o);
    const double va = set_volume(m, "a"), vb = set_volume(m, "b");
    const double fd = h / 40, area_b = 4 * kPi * R * R;  // b's surface: its cap plus the lens face
    EXPECT_NEAR(va, sphere, 4 * kPi * R * R * fd + 1e-3 * sphere) << "size " << h;
    EXPECT_NEAR(vb, sphere - lens, area_b * fd + 1e-3 * sphere) << "size " << h;
    EXPECT_NEAR(va + vb, 2 * sphere - lens, 2 * area_b * fd + 2e-3 * sphere) << "size " << h;
    err_b.push_back(std::abs(vb - (sphere - lens)) / (sphere - lens));
    std::printf(
        "[ lens     ] size %.4f m: %ld tets, a %.5e (exact %.5e), b %.5e (exact %.5e), rel. error b %.2e\n",
        h, long(m.n_cells()), va, sphere, vb, sphere - lens, err_b.back());
    expect_conforming(m, "a", "b");
  }
  for (std::size_t i = 1; i < err_b.size(); ++i) {
    std::printf("[ lens     ] observed order %.2f\n", std::log(err_b[i - 1] / err_b[i]) / std::log(2.0));
    EXPECT_LT(err_b[i], err_b[i - 1]) << "no convergence from size " << sizes[i - 1] << " to " << sizes[i];
  }
}

// Two boxes side by side (x in [0, 1] and [1, 2] cm): one conforming mesh, no duplicate nodes,
// the interface sets on the plane x = 1 cm and covering its 1 cm^2.
TEST(MultiSurface, TouchingBoxesShareTheirInterfaceNodes) {
  mumodel_test::TempDir dir("boxes");
  const double L = 0.01;
  mumodel_test::write_off(dir / "a.off", {mumodel_test::box_surface(Vec3(0, 0, 0), Vec3(L, L, L), 4)});
  mumodel_test::write_off(dir / "b.off", {mumodel_test::box_surface(Vec3(L, 0, 0), Vec3(2 * L, L, L), 4)});
  const double h = 0.002;
  const Mesh m = geometry::mesh_surfaces(two_part_options(dir / "a.off", dir / "b.off", h));
  EXPECT_GT(closest_pair(m), 1e-3 * h);  // no coincident nodes: the parts share theirs
  const std::string name = geometry::interface_set_name("a", "b");
  ASSERT_TRUE(m.node_sets.count(name));
  const auto& nodes = m.node_sets.at(name);
  ASSERT_FALSE(nodes.empty());
  for (auto n : nodes) EXPECT_NEAR(m.nodes(n, 0), L, 1e-6) << "node " << n;
  double area = 0;
  for (const Side& s : m.side_sets.at(name)) {
    const auto fn = face_nodes(m.cell_type, s.face);
    const Vec3 p = m.nodes.row(m.cells(s.cell, fn[0])), q = m.nodes.row(m.cells(s.cell, fn[1])),
               r = m.nodes.row(m.cells(s.cell, fn[2]));
    area += 0.5 * (q - p).cross(r - p).norm();
  }
  // Mesh_3 without feature protection rounds the square's corners by about facet_distance.
  EXPECT_NEAR(area, L * L, 0.05 * L * L);
  expect_conforming(m, "a", "b");
  // Every node of a cell of a and of a cell of b is on the interface (and nowhere else).
  std::vector<int> in(m.n_nodes(), 0);
  for (auto c : m.cell_sets.at("a"))
    for (int i = 0; i < 4; ++i) in[m.cells(c, i)] |= 1;
  for (auto c : m.cell_sets.at("b"))
    for (int i = 0; i < 4; ++i) in[m.cells(c, i)] |= 2;
  std::vector<std::int64_t> both;
  for (std::int64_t i = 0; i < m.n_nodes(); ++i)
    if (in[i] == 3) both.push_back(i);
  EXPECT_EQ(both, nodes);
}

// A sphere (radius 4 mm, priority 2) inside a box (1 cm): the box's set has the cavity, the
// interface is the sphere, and the sphere's nodes are shared.
TEST(MultiSurface, SphereInABoxIsConforming) {
  mumodel_test::TempDir dir("sphere-box");
  const double r = 0.004, L = 0.01;
  mumodel_test::write_off(dir / "s.off", {mumodel_test::sphere(r, Vec3(L / 2, L / 2, L / 2), 5)});
  mumodel_test::write_off(dir / "box.off", {mumodel_test::box_surface(Vec3::Zero(), Vec3(L, L, L), 4)});
  const double h = 0.0015;
  const Mesh m = geometry::mesh_surfaces(two_part_options(dir / "s.off", dir / "box.off", h));
  EXPECT_GT(closest_pair(m), 1e-3 * h);
  const auto& nodes = m.node_sets.at(geometry::interface_set_name("a", "b"));
  ASSERT_FALSE(nodes.empty());
  for (auto n : nodes)
    EXPECT_NEAR((m.nodes.row(n).transpose() - Vec3(L / 2, L / 2, L / 2)).norm(), r, 2 * h / 40)
        << "node " << n;
  const double vs = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(set_volume(m, "a"), vs, 4 * kPi * r * r * h / 40 + 1e-3 * vs);
  EXPECT_NEAR(set_volume(m, "b"), L * L * L - vs, 0.03 * L * L * L);
  expect_conforming(m, "a", "b");
}

// Proximity to a cell set on a structured box (4 x 4 x 4 cells of 2.5 mm, halves a: x < 5 mm
// and b): a's surface nodes are 5 x 5 x 3 - 3 x 3 x 1 = 66; those at distance 0 from b are the
// 25 of the plane x = 5 mm, and within 2.5 mm also the 16 ring nodes of the plane x = 2.5 mm.
TEST(ProximitySets, BoxHalvesCountedByHand) {
  geometry::BoxSpec spec = geometry::box_spec(CellType::hex8, Vec3(0.01, 0.01, 0.01), {4, 4, 4});
  Mesh m = geometry::make_box(spec);
  for (std::int64_t c = 0; c < m.n_cells(); ++c)
    m.cell_sets[m.centroid(c)[0] < 0.005 ? "a" : "b"].push_back(c);
  using K = geometry::NodeSetSpec::Kind;
  std::vector<geometry::NodeSetSpec> specs(3);
  specs[0].name = "touch";
  specs[0].of = "a";
  specs[0].kind = K::near_set;
  specs[0].near_set = "b";
  specs[0].within = 0;
  specs[1] = specs[0];
  specs[1].name = "near";
  specs[1].within = 0.0026;
  specs[2].name = "all_a";
  specs[2].of = "a";
  specs[2].kind = K::box;
  specs[2].min = Vec3(-1, -1, -1);
  specs[2].max = Vec3(1, 1, 1);
  geometry::add_node_sets(m, specs, "test");
  EXPECT_EQ(m.node_sets.at("all_a").size(), 66u);
  EXPECT_EQ(m.node_sets.at("touch").size(), 25u);
  EXPECT_EQ(m.node_sets.at("near").size(), 41u);
  geometry::add_interface_sets(m);
  EXPECT_EQ(m.node_sets.at("interface:a:b"), m.node_sets.at("touch"));
  EXPECT_EQ(m.side_sets.at("interface:a:b").size(), 16u);  // the 4 x 4 faces of the plane
}

// Proximity to a surface file: the boundary nodes of the same box within 1 mm of (or inside) a
// sphere of radius 6 mm around the corner (0, 0, 0), counted by hand below.
TEST(ProximitySets, SphereAroundACornerCountedByHand) {
  mumodel_test::TempDir dir("prox-sphere");
  const double rho = 0.006;
  mumodel_test::write_off(dir / "s.off", {mumodel_test::sphere(rho, Vec3::Zero(), 6)});
  Mesh m = geometry::make_box(geometry::box_spec(CellType::hex8, Vec3(0.01, 0.01, 0.01), {4, 4, 4}));
  geometry::NodeSetSpec near;
  near.name = "near";
  near.kind = geometry::NodeSetSpec::Kind::near_surface;
  near.surface = dir / "s.off";
  near.within = 0.001;
  geometry::add_node_sets(m, {near}, "test");
  // By hand: grid indices (i, j, k) in 0..4 with some index 0 or 4 (the boundary) and
  // 2.5 sqrt(i^2 + j^2 + k^2) <= 7 mm (inside, or within 1 mm outside), i.e. i^2 + j^2 + k^2 <= 7.84.
  // Entries are then 0..2 with at most one 2: {0,1}^3 (8) and one 2 with the others in {0,1}
  // (3 x 4 = 12), 20 triples, of which (1,1,1) and the three (2,1,1) have no zero index: 16 on
  // the boundary. No node lies within the sphere polyhedron's 0.01 mm of the 7 mm threshold: the
  // nearest are at 2.5 sqrt(8) = 7.07 mm and 2.5 sqrt(6) = 6.12 mm.
  EXPECT_EQ(m.node_sets.at("near").size(), 16u);
  for (auto n : m.node_sets.at("near")) EXPECT_LE(m.nodes.row(n).norm(), rho + 0.001 + 1e-9);
}

// Two spheres (radius 5 mm, centres 11 mm apart, a gap of 1 mm) meshed as two sets: the
// surface nodes of a within 1.5 mm of b lie on a's cap facing b; their count lies between the
// counts of a's surface nodes whose analytic distance to b's sphere is at most 1.5 mm minus and
// plus the meshed surfaces' error.
TEST(ProximitySets, TwoSpheresAgainstTheAnalyticDistance) {
  mumodel_test::TempDir dir("prox-two");
  const double r = 0.005, D = 0.011, within = 0.0015, h = 0.0015;
  mumodel_test::write_off(dir / "a.off", {mumodel_test::sphere(r, Vec3::Zero(), 5)});
  mumodel_test::write_off(dir / "b.off", {mumodel_test::sphere(r, Vec3(D, 0, 0), 5)});
  geometry::SurfaceMeshOptions o = two_part_options(dir / "a.off", dir / "b.off", h);
  o.parts[0].has_priority = o.parts[1].has_priority = false;  // apart: no priority needed
  Mesh m = geometry::mesh_surfaces(o);
  EXPECT_FALSE(m.node_sets.count(geometry::interface_set_name("a", "b")));  // not joined
  geometry::NodeSetSpec s;
  s.name = "facing";
  s.of = "a";
  s.kind = geometry::NodeSetSpec::Kind::near_set;
  s.near_set = "b";
  s.within = within;
  geometry::add_node_sets(m, {s}, "test");
  const auto surface = geometry::side_nodes(m, geometry::set_surface_sides(m, m.cell_sets.at("a")));
  const double band = 3 * h / 40;  // both meshed spheres within facet_distance of theirs
  std::size_t surely = 0, possibly = 0;
  for (auto n : surface) {
    const double dist = (m.nodes.row(n).transpose() - Vec3(D, 0, 0)).norm() - r;
    surely += dist <= within - band;
    possibly += dist <= within + band;
  }
  EXPECT_GT(surely, 0u);
  EXPECT_GE(m.node_sets.at("facing").size(), surely);
  EXPECT_LE(m.node_sets.at("facing").size(), possibly);
  for (auto n : m.node_sets.at("facing")) EXPECT_GT(m.nodes(n, 0), 0.0) << "node " << n << " not facing b";
}

// A gap of 1 mm between two spheres is closed with gap 1.2 mm (the parts then touch, the
// interface exists and is conforming) and left open with gap 0.8 mm.
TEST(MultiSurface, NarrowGapIsClosedOnRequest) {
  mumodel_test::TempDir dir("gap");
  const double r = 0.005, D = 0.011, h = 0.0015;
  mumodel_test::write_off(dir / "a.off", {mumodel_test::sphere(r, Vec3::Zero(), 5)});
  mumodel_test::write_off(dir / "b.off", {mumodel_test::sphere(r, Vec3(D, 0, 0), 5)});
  for (double gap : {0.0008, 0.0012}) {
    geometry::SurfaceMeshOptions o = two_part_options(dir / "a.off", dir / "b.off", h);
    o.gap = gap;
    const Mesh m = geometry::mesh_surfaces(o);
    const bool joined = m.node_sets.count(geometry::interface_set_name("a", "b")) > 0;
    EXPECT_EQ(joined, gap > 0.001) << "gap " << gap;
    if (joined) {
      expect_conforming(m, "a", "b");
      // The bridge is split at the mid-plane x = D / 2 between the two nearest surfaces.
      for (auto n : m.node_sets.at(geometry::interface_set_name("a", "b")))
        EXPECT_NEAR(m.nodes(n, 0), D / 2, 0.0006) << "node " << n;
    }
  }
}

// The same box: the interface plane x = 5 mm holds 5 x 5 nodes (every 2.5 mm); clipped to
// z <= 2.5 mm it keeps the rows z = 0 and 2.5 mm (5 x 2 = 10 nodes), and 'exclude' leaves the
// other 15. Read from a config as mesh from-surface reads it.
TEST(ProximitySets, ClippedToABoxAndExcludingAnEarlierSet) {
  Mesh m = geometry::make_box(geometry::box_spec(CellType::hex8, Vec3(0.01, 0.01, 0.01), {4, 4, 4}));
  for (std::int64_t c = 0; c < m.n_cells(); ++c)
    m.cell_sets[m.centroid(c)[0] < 0.005 ? "a" : "b"].push_back(c);
  Config cfg(
      json{{"node_sets",
            {{{"name", "low"},
              {"of", "a"},
              {"near_set", "b"},
              {"within", 0},
              {"min", {-1, -1, -1}},
              {"max", {1, 1, 0.0026}}},
             {{"name", "high"}, {"of", "a"}, {"near_set", "b"}, {"within", 0}, {"exclude", {"low"}}}}}},
      "test");
  const auto specs = geometry::node_set_specs_from_config(cfg, "node_sets", 1.0);
  cfg.finish();
  geometry::add_node_sets(m, specs, "test");
  const auto& low = m.node_sets.at("low");
  const auto& high = m.node_sets.at("high");
  EXPECT_EQ(low.size(), 10u);
  EXPECT_EQ(high.size(), 15u);
  for (auto n : low) EXPECT_LE(m.nodes(n, 2), 0.0026);
  for (auto n : high) EXPECT_GT(m.nodes(n, 2), 0.0026);
  for (auto n : high) EXPECT_NEAR(m.nodes(n, 0), 0.005, 1e-12);
  // An exclude that names no earlier set is refused.
  Config bad(json{{"node_sets",
                   {{{"name", "x"}, {"min", {-1, -1, -1}}, {"max", {1, 1, 1}}, {"exclude", {"nope"}}}}}},
             "test");
  const auto bs = geometry::node_set_specs_from_config(bad, "node_sets", 1.0);
  EXPECT_THROW(geometry::add_node_sets(m, bs, "test"), InputError);
}
