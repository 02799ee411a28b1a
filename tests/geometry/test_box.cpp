// SPDX-License-Identifier: GPL-3.0-or-later
// mesh box: hand-counted sets, outward side normals, Kuhn tet split volumes, region fields,
// write_mesh/read_mesh round trip.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "mesh_measures.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/geometry/box.hpp"
#include "run_tool.hpp"

using namespace mumodel;
using namespace mumodel::geometry;

namespace {

// Outward normal of a side by the right-hand rule over its first three nodes (2D: edge normal).
Vec3 side_normal(const Mesh& m, const Side& s) {
  const auto f = face_nodes(m.cell_type, s.face);
  const Vec3 a = m.nodes.row(m.cells(s.cell, f[0])), b = m.nodes.row(m.cells(s.cell, f[1]));
  if (m.dim() == 2) {
    const Vec3 e = b - a;
    return Vec3(e[1], -e[0], 0).normalized();
  }
  const Vec3 c = m.nodes.row(m.cells(s.cell, f[2]));
  return (b - a).cross(c - a).normalized();
}

using mumodel_test::tet_volume;

}  // namespace

TEST(MeshBox, Hex8CountsAndSets) {
  const Mesh m = make_box(box_spec(CellType::hex8, Vec3(0.3, 0.2, 0.4), {3, 2, 4}));
  EXPECT_EQ(m.n_nodes(), 4 * 3 * 5);
  EXPECT_EQ(m.n_cells(), 24);
  EXPECT_EQ(m.node_sets.at("xmin").size(), 3u * 5u);
  EXPECT_EQ(m.node_sets.at("ymax").size(), 4u * 5u);
  EXPECT_EQ(m.node_sets.at("zmin").size(), 4u * 3u);
  EXPECT_EQ(m.side_sets.at("xmax").size(), 2u * 4u);
  EXPECT_EQ(m.side_sets.at("ymin").size(), 3u * 4u);
  EXPECT_EQ(m.side_sets.at("zmax").size(), 3u * 2u);
  EXPECT_EQ(m.node_sets.size(), 6u);
  EXPECT_EQ(m.side_sets.size(), 6u);
  EXPECT_NO_THROW(validate_mesh(m, "box"));
  // Corner node (0.3, 0.2, 0.4) is the last one.
  EXPECT_DOUBLE_EQ(m.nodes(m.n_nodes() - 1, 0), 0.3);
  EXPECT_DOUBLE_EQ(m.nodes(m.n_nodes() - 1, 2), 0.4);
}

TEST(MeshBox, SideNormalsPointOutward) {
  const std::map<std::string, Vec3> out = {{"xmin", -Vec3::UnitX()}, {"xmax", Vec3::UnitX()},
                                           {"ymin", -Vec3::UnitY()}, {"ymax", Vec3::UnitY()},
                                           {"zmin", -Vec3::UnitZ()}, {"zmax", Vec3::UnitZ()}};
  for (CellType t : {CellType::hex8, CellType::tet4, CellType::quad4}) {
    const Mesh m = make_box(box_spec(t, Vec3(1, 1, 1), {2, 3, 2}));
    for (const auto& [name, sides] : m.side_sets) {
      ASSERT_FALSE(sides.empty()) << name;
      for (const Side& s : sides) EXPECT_LT((side_normal(m, s) - out.at(name)).norm(), 1e-12) << name;
    }
  }
}

TEST(MeshBox, Tet4SplitPositiveAndFillsTheBox) {
  const Vec3 size(0.4, 0.1, 0.1);
  const Mesh m = make_box(box_spec(CellType::tet4, size, {4, 2, 3}));
  EXPECT_EQ(m.n_cells(), 6 * 24);
  double vol = 0;
  for (std::int64_t c = 0; c < m.n_cells(); ++c) {
    const double v = tet_volume(m, c);
    EXPECT_GT(v, 0) << "tet " << c;
    vol += v;
  }
  EXPECT_NEAR(vol, size.prod(), 1e-15);
  // Each hex face is two triangles: xmin has 2 * ny * nz sides.
  EXPECT_EQ(m.side_sets.at("xmin").size(), 2u * 2u * 3u);
  EXPECT_EQ(m.side_sets.at("zmax").size(), 2u * 4u * 2u);
  // Conforming: every interior triangle is shared by exactly two tets, boundary ones by one.
  std::map<std::array<std::int64_t, 3>, int> count;
  for (std::int64_t c = 0; c < m.n_cells(); ++c)
    for (int f = 0; f < 4; ++f) {
      std::array<std::int64_t, 3> k;
      const auto fn = face_nodes(CellType::tet4, f);
      for (int i = 0; i < 3; ++i) k[i] = m.cells(c, fn[i]);
      std::sort(k.begin(), k.end());
      ++count[k];
    }
  std::size_t boundary = 0;
  for (const auto& [k, n] : count) {
    EXPECT_LE(n, 2);
    boundary += (n == 1);
  }
  std::size_t sides = 0;
  for (const auto& [name, s] : m.side_sets) sides += s.size();
  EXPECT_EQ(boundary, sides);  // 2 * 2 * (4*2 + 4*3 + 2*3) = 104
  EXPECT_EQ(sides, 104u);
}

TEST(MeshBox, Quad4CrossSection) {
  const Mesh m = make_box(box_spec(CellType::quad4, Vec3(0.05, 0.04, 1.0), {5, 4, 9}));
  EXPECT_EQ(m.n_nodes(), 6 * 5);
  EXPECT_EQ(m.n_cells(), 20);
  EXPECT_EQ(m.dim(), 2);
  EXPECT_EQ(m.side_sets.count("zmin"), 0u);
  EXPECT_EQ(m.side_sets.at("xmin").size(), 4u);
  EXPECT_EQ(m.node_sets.at("ymax").size(), 6u);
  EXPECT_EQ(m.nodes.col(2).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NO_THROW(validate_mesh(m, "quad"));
}

TEST(MeshBox, TendonRegionsAndFibreRegions) {
  // A 40 mm x 10 mm x 10 mm cuboid, 8 x 2 x 2 cells of 5 mm; tendon in the first and last 5 mm.
  BoxSpec s = box_spec(CellType::hex8, Vec3(0.04, 0.01, 0.01), {8, 2, 2});
  Region a, b, f;
  a.name = "tendon_xmin";
  a.max = Vec3(0.005, 1, 1);
  a.gamma = 0.0;
  b.name = "tendon_xmax";
  b.min = Vec3(0.035, -1, -1);
  b.gamma = 0.0;
  f.min = Vec3(-1, 0.005, -1);  // upper half in y: fibres along (1, 1, 0)/sqrt 2
  f.fibre_direction = Vec3(1, 1, 0).normalized();
  s.fields.regions = {a, b, f};
  const Mesh m = make_box(s);
  EXPECT_EQ(m.cell_sets.at("tendon_xmin").size(), 4u);
  EXPECT_EQ(m.cell_sets.at("tendon_xmax").size(), 4u);
  EXPECT_EQ(m.cell_sets.size(), 2u);
  int tendon = 0, tilted = 0;
  for (std::int64_t c = 0; c < m.n_cells(); ++c) {
    tendon += m.gamma[c] == 0.0;
    EXPECT_TRUE(m.gamma[c] == 0.0 || m.gamma[c] == 1.0);
    tilted += std::abs(m.fibre_direction(c, 1) - std::sqrt(0.5)) < 1e-15;
    EXPECT_NEAR(m.fibre_direction.row(c).norm(), 1.0, 1e-15);
  }
  EXPECT_EQ(tendon, 8);
  EXPECT_EQ(tilted, 16);
}

TEST(MeshBox, NodeLocatedFibres) {
  BoxSpec s = box_spec(CellType::hex8, Vec3(1, 1, 1), {2, 2, 2});
  s.fields.fibre_location = FieldLocation::node;
  s.fields.fibre_direction = Vec3(0, 0, 2);
  const Mesh m = make_box(s);
  EXPECT_EQ(m.fibre_direction.rows(), 27);
  EXPECT_EQ(m.fibre_direction(5, 2), 1.0);
}

TEST(MeshBox, ConfigErrorsNameTheKey) {
  auto expect_key = [](json j, const std::string& key) {
    Config cfg(j, "box.json");
    try {
      box_spec_from_config(cfg);
      cfg.finish();
      FAIL() << "accepted " << j.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("box.json"), std::string::npos) << e.what();
    }
  };
  expect_key({{"size", {0.1, -0.1, 0.1}}}, "size");
  expect_key({{"cells", {2, 2.5, 1}}}, "cells");
  expect_key({{"cell_type", "hex27"}}, "cell_type");
  expect_key({{"fibre_direction", {0, 0, 0}}}, "fibre_direction");
  expect_key({{"gamma", 1.5}}, "gamma");
  expect_key({{"regions", {{{"min", {0, 0, 0}}, {"max", {1, -1, 1}}}}}}, "max");
  expect_key({{"regions", {{{"gama", 0}}}}}, "gama");
  expect_key({{"sizes", {1, 1, 1}}}, "sizes");
}

TEST(MeshBox, WriteReadRoundTrip) {
  mumodel_test::TempDir dir("geom-rt");
  BoxSpec s = box_spec(CellType::tet4, Vec3(0.03, 0.02, 0.02), {3, 2, 2});
  Region t;
  t.name = "tendon";
  t.max = Vec3(0.01, 1, 1);
  t.gamma = 0.0;
  s.fields.regions = {t};
  s.fields.fibre_direction = Vec3(0, 1, 0);
  const Mesh m = make_box(s);
  const std::string path = dir / "mesh.h5";
  write_mesh(path, m, Provenance::current());
  const Mesh r = read_mesh(path);
  EXPECT_EQ(r.cell_type, m.cell_type);
  EXPECT_EQ(r.nodes, m.nodes);
  EXPECT_EQ(r.cells, m.cells);
  EXPECT_EQ(r.fibre_direction, m.fibre_direction);
  EXPECT_EQ(r.gamma, m.gamma);
  EXPECT_EQ(r.node_sets, m.node_sets);
  EXPECT_EQ(r.cell_sets, m.cell_sets);
  ASSERT_EQ(r.side_sets.size(), m.side_sets.size());
  for (const auto& [name, sides] : m.side_sets) {
    const auto& rs = r.side_sets.at(name);
    ASSERT_EQ(rs.size(), sides.size()) << name;
    for (std::size_t i = 0; i < sides.size(); ++i) {
      EXPECT_EQ(rs[i].cell, sides[i].cell);
      EXPECT_EQ(rs[i].face, sides[i].face);
    }
  }
}

TEST(MeshBox, TendonEndRegionsHaveTheMuscleToTendonRatio) {
  // 28 cells of 40/28 mm along x, ratio 2.5: L_t = 40/7 mm, exactly 4 cells at each end; a box
  // that does not start at 0 gets the same ends.
  for (double x0 : {0.0, -0.013}) {
    BoxSpec s = box_spec(CellType::hex8, Vec3(0.04, 0.01, 0.01), {28, 1, 1}, Vec3(x0, 0, 0));
    s.fields.regions = tendon_end_regions(s, 2.5);
    const Mesh m = make_box(s);
    int first = 0, last = 0, muscle = 0;
    for (std::int64_t c = 0; c < 28; ++c) {
      if (m.gamma[c] == 1.0)
        ++muscle;
      else
        (c < 14 ? first : last)++;
    }
    EXPECT_EQ(first, 4);
    EXPECT_EQ(last, 4);
    EXPECT_DOUBLE_EQ(double(muscle) / (first + last), 2.5);
  }
}
