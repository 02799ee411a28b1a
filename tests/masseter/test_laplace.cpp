// SPDX-License-Identifier: GPL-3.0-or-later
// mesh fibres --laplace: on a box the potential between two opposite faces is linear, so linear
// FE reproduces it exactly and a0 is the box axis (also where cells lie wholly in a set and take
// their neighbours' a0, and at nodes); on an annular sector node-located a0 carries a fibre along
// the curved surface; on the masseter each head's a0 is its line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "masseter_laplace.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/geometry/box.hpp"
#include "mumodel/geometry/laplace_fibres.hpp"
#include "mumodel/geometry/trace.hpp"
#include "mumodel/masseter/geometry.hpp"
#include "run_tool.hpp"

using namespace mumodel;
using namespace mumodel::masseter;
using namespace mumodel::geometry;

namespace {
Mesh test_box(CellType t) {
  geometry::BoxSpec b;
  b.cell_type = t;
  b.size = Vec3(0.04, 0.01, 0.02);
  b.cells = {6, 3, 4};
  b.fields.fibre_direction = Vec3::UnitZ();
  return geometry::make_box(b);
}
}  // namespace

TEST(LaplaceFibres, BoxPotentialIsLinearAndA0IsTheAxis) {
  for (CellType t : {CellType::hex8, CellType::tet4}) {
    const Mesh m = test_box(t);
    LaplaceOptions o;
    o.from_set = "xmin";
    o.to_set = "xmax";
    o.location = FieldLocation::node;  // also node a0: the axis (already tangent to the side faces)
    const auto r = laplace_fibres(m, o, "box");
    for (std::int64_t n = 0; n < m.n_nodes(); ++n) EXPECT_NEAR(r.phi[n], m.nodes(n, 0) / 0.04, 1e-10);
    ASSERT_EQ(r.node_direction.rows(), m.n_nodes());
    for (std::int64_t n = 0; n < m.n_nodes(); ++n) EXPECT_NEAR(r.node_direction(n, 0), 1.0, 1e-9) << n;
    for (std::int64_t c = 0; c < m.n_cells(); ++c) {
      EXPECT_NEAR(r.direction(c, 0), 1.0, 1e-9);
      EXPECT_NEAR(r.direction.row(c).norm(), 1.0, 1e-12);
    }
    o.from_set = "zmax";
    o.to_set = "zmin";  // reversed: a0 points to -z
    const auto rz = laplace_fibres(m, o, "box");
    for (std::int64_t c = 0; c < m.n_cells(); ++c) EXPECT_NEAR(rz.direction(c, 2), -1.0, 1e-9);
  }
}

TEST(LaplaceFibres, MasseterHeadsGetTheirLinesOfAction) {
  Config cfg(json{{"architecture", "dynjaw_lines"}, {"fibres", "blocks"}}, "test");
  const MasseterSpec s = masseter_spec_from_config(cfg);
  const Mesh m = make_masseter(s, {});  // fibres blocks: the masseter area alone
  const auto r = laplace_fibres(m, LaplaceOptions{}, "masseter");
  // origin -> insertion is minus the stored a0 (insertion -> origin).
  for (std::int64_t c = 0; c < m.n_cells(); ++c) EXPECT_NEAR(r.direction.row(c).dot(m.fibre_direction.row(c)), -1.0, 1e-9);
}

// Sets that reach k cell layers into a 6 x 3 x 4 box along x: the cells of those layers have every
// node in a set, so phi is constant over them. phi is linear between the sets and a0 is +x in
// every other cell; the k layers at each end take it from their neighbours, k waves deep.
TEST(LaplaceFibres, CellsWhollyInASetTakeTheirNeighboursDirection) {
  for (CellType t : {CellType::hex8, CellType::tet4})
    for (int k : {1, 2}) {
      Mesh m = test_box(t);
      const double h = 0.04 / 6;
      auto& from = m.node_sets["deep_from"];
      auto& to = m.node_sets["deep_to"];
      for (std::int64_t n = 0; n < m.n_nodes(); ++n) {
        if (m.nodes(n, 0) <= k * h + 1e-12) from.push_back(n);
        if (m.nodes(n, 0) >= 0.04 - k * h - 1e-12) to.push_back(n);
      }
      LaplaceOptions o;
      o.from_set = "deep_from";
      o.to_set = "deep_to";
      const auto r = laplace_fibres(m, o, "box");
      const int cells_per_layer = 3 * 4 * (t == CellType::tet4 ? 6 : 1);
      EXPECT_EQ(r.cells_from_neighbours, 2 * k * cells_per_layer) << k;
      for (std::int64_t n = 0; n < m.n_nodes(); ++n)
        EXPECT_NEAR(r.phi[n], std::clamp((m.nodes(n, 0) - k * h) / (0.04 - 2 * k * h), 0.0, 1.0), 1e-10);
      for (std::int64_t c = 0; c < m.n_cells(); ++c) EXPECT_NEAR(r.direction(c, 0), 1.0, 1e-9) << c;
    }
}

// An annular sector of tets (r from 20 to 30 mm, theta from 0 to 1 rad, 5 mm thick) between its two
// radial faces: phi = theta exactly (theta is harmonic), so a0 = e_theta, tangent to both curved
// faces. Node-located a0 is tangent to the faceted faces; a fibre seeded 0.2 mm inside the outer
// face then follows it to both radial faces, along the arc of radius 29.8 mm. (With the cells' a0
// the same fibre leaves through the outer face a third of a radian early.)
TEST(LaplaceFibres, NodeLocatedA0CarriesAFibreAlongACurvedSurface) {
  geometry::BoxSpec b;
  b.cell_type = CellType::tet4;
  b.size = Vec3(1, 1, 1);
  b.cells = {12, 4, 2};
  b.fields.fibre_direction = Vec3::UnitX();
  Mesh m = geometry::make_box(b);
  const double r0 = 0.02, r1 = 0.03, theta = 1.0, h = 0.005;
  for (std::int64_t n = 0; n < m.n_nodes(); ++n) {
    const double t = theta * m.nodes(n, 0), r = r1 - (r1 - r0) * m.nodes(n, 1), z = h * m.nodes(n, 2);
    m.nodes.row(n) << r * std::cos(t), r * std::sin(t), z;  // r falls with y: cells stay positive
  }
  LaplaceOptions o;
  o.from_set = "xmin";
  o.to_set = "xmax";
  o.location = FieldLocation::node;
  const auto r = laplace_fibres(m, o, "sector");
  for (std::int64_t n = 0; n < m.n_nodes(); ++n) {
    const double t = std::atan2(m.nodes(n, 1), m.nodes(n, 0));
    EXPECT_GT(std::abs(r.node_direction.row(n).dot(Vec3(-std::sin(t), std::cos(t), 0).transpose())), 0.99) << n;
  }
  Mesh node_mesh = m;
  node_mesh.fibre_location = FieldLocation::node;
  node_mesh.fibre_direction = r.node_direction;
  const geometry::PointLocator loc(node_mesh);
  geometry::MeshDirectionField field(loc);
  const double rs = r1 - 0.0002;
  const Vec3 seed(rs * std::cos(0.5), rs * std::sin(0.5), 0.5 * h);
  for (double sense : {1.0, -1.0}) {
    const auto tr = geometry::trace(field.as_function(), seed, sense * Vec3(-std::sin(0.5), std::cos(0.5), 0), {});
    ASSERT_FALSE(tr.points.empty());
    const Vec3 end = tr.points.back();
    EXPECT_NEAR(std::atan2(end.y(), end.x()), sense > 0 ? theta : 0.0, 1e-3) << "the fibre left through the side";
    EXPECT_NEAR(std::hypot(end.x(), end.y()), rs, 2e-4);
  }
}

TEST(LaplaceFibres, RefusesUnknownSharedOrMissingSets) {
  const Mesh m = test_box(CellType::hex8);
  LaplaceOptions o;
  o.from_set = "nope";
  o.to_set = "xmax";
  EXPECT_THROW(laplace_fibres(m, o, "box"), InputError);
  o.from_set = "xmin";
  o.to_set = "ymin";  // shares the edge nodes with xmin
  EXPECT_THROW(laplace_fibres(m, o, "box"), InputError);
  o.from_set = o.to_set = "xmin";
  EXPECT_THROW(laplace_fibres(m, o, "box"), InputError);
}

TEST(LaplaceFibres, EveryConnectedPartNeedsBothSets) {
  // Superficial head alone holds the sets: the deep head touches neither.
  Config cfg = Config::empty();
  const Mesh m = mumodel_test::masseter_mesh(masseter_spec_from_config(cfg));
  LaplaceOptions o;
  o.from_set = "superficial_origin";
  o.to_set = "superficial_insertion";
  try {
    laplace_fibres(m, o, "masseter");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("neither set"), std::string::npos) << e.what();
  }
}

TEST(MeshFibresTool, ReplacesA0AndRefusesBadSets) {
  mumodel_test::TempDir dir("fibres");
  auto r = mumodel_test::run(mumodel_test::bin("mesh") + " box --cells 4 2 2 -o " + (dir / "box.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  r = mumodel_test::run(mumodel_test::bin("mesh") + " fibres --laplace " + (dir / "box.h5") +
                        " --from zmin --to zmax -o " + (dir / "f.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  const Mesh m = read_mesh(dir / "f.h5");
  for (std::int64_t c = 0; c < m.n_cells(); ++c) EXPECT_NEAR(m.fibre_direction(c, 2), 1.0, 1e-9);
  r = mumodel_test::run(mumodel_test::bin("mesh") + " fibres --laplace " + (dir / "box.h5") + " --from origin -o " +
                        (dir / "g.h5"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("no node set 'origin'"), std::string::npos) << r.err;
  EXPECT_FALSE(mumodel_test::exists(dir / "g.h5"));
}
