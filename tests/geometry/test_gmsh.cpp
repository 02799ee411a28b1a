// SPDX-License-Identifier: GPL-3.0-or-later
// mesh import: meshes that the real gmsh generates from testdata/mesh/*.geo during the test.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <filesystem>

#include "mumodel/errors.hpp"
#include "mumodel/geometry/fields.hpp"
#include "mumodel/geometry/gmsh.hpp"
#include "run_tool.hpp"

using namespace mumodel;
using namespace mumodel::geometry;

namespace {

const char* kGmsh = "/usr/bin/gmsh";

bool have_gmsh() { return std::filesystem::exists(kGmsh); }

// Meshes testdata/mesh/<geo>.geo into <dir>/<out> with `flags` (dimension, format, ...).
std::string run_gmsh(const mumodel_test::TempDir& dir, const std::string& geo, const std::string& out,
                     const std::string& flags) {
  const std::string path = dir / out;
  const auto r = mumodel_test::run(std::string(kGmsh) + " " + flags + " " + MUMODEL_TESTDATA + "/mesh/" + geo +
                                   ".geo -o " + path);
  EXPECT_EQ(r.code, 0) << r.err << r.out;
  return path;
}

double measure(const Mesh& m, std::int64_t c) {
  auto x = [&](int k) { return Vec3(m.nodes.row(m.cells(c, k)).transpose()); };
  switch (m.cell_type) {
    case CellType::tet4: {
      Mat3 J;
      J << x(1) - x(0), x(2) - x(0), x(3) - x(0);
      return J.determinant() / 6;
    }
    case CellType::tri3: return 0.5 * (x(1) - x(0)).cross(x(2) - x(0))[2];
    case CellType::quad4: return 0.5 * ((x(2) - x(0)).cross(x(3) - x(1)))[2];
    default: return NAN;
  }
}

double side_measure(const Mesh& m, const Side& s) {
  const auto f = face_nodes(m.cell_type, s.face);
  auto x = [&](int k) { return Vec3(m.nodes.row(m.cells(s.cell, f[k])).transpose()); };
  if (f.size() == 2) return (x(1) - x(0)).norm();
  if (f.size() == 3) return 0.5 * (x(1) - x(0)).cross(x(2) - x(0)).norm();
  return 0.5 * (x(2) - x(0)).cross(x(3) - x(1)).norm();
}

}  // namespace

#define REQUIRE_GMSH() \
  MUMODEL_NEEDS(have_gmsh(), "gmsh not installed at " << kGmsh << " (make deps installs it)")

TEST(GmshImport, StructuredHexBox) {
  REQUIRE_GMSH();
  mumodel_test::TempDir dir("geom-gmsh");
  const Mesh m = read_gmsh(run_gmsh(dir, "hex_box", "box.msh", "-3 -format msh41"));
  EXPECT_EQ(m.cell_type, CellType::hex8);
  EXPECT_EQ(m.n_cells(), 3 * 2 * 2);
  EXPECT_EQ(m.n_nodes(), 4 * 3 * 3);
  EXPECT_EQ(m.cell_sets.at("muscle").size(), 12u);
  EXPECT_EQ(m.side_sets.at("bottom").size(), 6u);
  EXPECT_EQ(m.side_sets.at("top").size(), 6u);
  EXPECT_EQ(m.node_sets.at("bottom").size(), 12u);
  ASSERT_EQ(m.node_sets.at("origin").size(), 1u);
  EXPECT_EQ(m.nodes.row(m.node_sets.at("origin")[0]).norm(), 0.0);
  // Sides of "top" are faces at z = 1 with outward normal +z.
  for (const Side& s : m.side_sets.at("top")) {
    const auto f = face_nodes(m.cell_type, s.face);
    const Vec3 a = m.nodes.row(m.cells(s.cell, f[0])), b = m.nodes.row(m.cells(s.cell, f[1])),
               c = m.nodes.row(m.cells(s.cell, f[2]));
    EXPECT_GT((b - a).cross(c - a)[2], 0);
    for (int k : f) EXPECT_DOUBLE_EQ(m.nodes(m.cells(s.cell, k), 2), 1.0);
  }
  Mesh withf = m;
  FieldSpec spec;
  apply_fields(withf, spec, "box.msh");
  EXPECT_NO_THROW(validate_mesh(withf, "box.msh"));
}

TEST(GmshImport, TwoTetVolumesWithRegionsByCellSet) {
  REQUIRE_GMSH();
  mumodel_test::TempDir dir("geom-gmsh");
  const std::string path = run_gmsh(dir, "two_volumes_tet", "tet.msh", "-3 -format msh41");
  Mesh m = read_gmsh(path, 1e-3);  // file in mm
  EXPECT_EQ(m.cell_type, CellType::tet4);
  const auto& tendon = m.cell_sets.at("tendon");
  const auto& muscle = m.cell_sets.at("muscle");
  EXPECT_EQ(std::int64_t(tendon.size() + muscle.size()), m.n_cells());
  double vol = 0, vt = 0;
  for (std::int64_t c = 0; c < m.n_cells(); ++c) {
    const double v = measure(m, c);
    EXPECT_GT(v, 0);
    vol += v;
  }
  for (auto c : tendon) {
    vt += measure(m, c);
    EXPECT_LE(m.centroid(c)[0], 1e-3);
  }
  EXPECT_NEAR(vol, 2e-9, 1e-20);
  EXPECT_NEAR(vt, 1e-9, 1e-20);
  double area = 0;
  for (const Side& s : m.side_sets.at("xmin")) {
    area += side_measure(m, s);
    for (int k : face_nodes(m.cell_type, s.face)) EXPECT_NEAR(m.nodes(m.cells(s.cell, k), 0), 0.0, 1e-15);
  }
  EXPECT_NEAR(area, 1e-6, 1e-18);
  // gamma by cell set: tendon 0, muscle 1.
  FieldSpec spec;
  Region r;
  r.cell_set = "tendon";
  r.gamma = 0.0;
  spec.regions = {r};
  apply_fields(m, spec, "tet.msh");
  EXPECT_NEAR(m.gamma.sum(), double(muscle.size()), 0);
  for (auto c : tendon) EXPECT_EQ(m.gamma[c], 0.0);
  EXPECT_NO_THROW(validate_mesh(m, path));
}

TEST(GmshImport, TrianglesAndQuadsInThePlane) {
  REQUIRE_GMSH();
  mumodel_test::TempDir dir("geom-gmsh");
  const Mesh tri = read_gmsh(run_gmsh(dir, "rectangle", "tri.msh", "-2 -format msh41"));
  const Mesh quad = read_gmsh(run_gmsh(dir, "rectangle", "quad.msh", "-2 -setnumber Mesh.RecombineAll 1 -format msh41"));
  EXPECT_EQ(tri.cell_type, CellType::tri3);
  EXPECT_EQ(quad.cell_type, CellType::quad4);
  for (const Mesh* m : {&tri, &quad}) {
    double area = 0, left = 0;
    for (std::int64_t c = 0; c < m->n_cells(); ++c) {
      EXPECT_GT(measure(*m, c), 0);
      area += measure(*m, c);
    }
    for (const Side& s : m->side_sets.at("left")) left += side_measure(*m, s);
    EXPECT_NEAR(area, 2.0, 1e-12);
    EXPECT_NEAR(left, 1.0, 1e-12);
    EXPECT_EQ(std::int64_t(m->cell_sets.at("plate").size()), m->n_cells());
  }
}

TEST(GmshImport, RefusesWhatItCannotRead) {
  REQUIRE_GMSH();
  mumodel_test::TempDir dir("geom-gmsh");
  auto expect_error = [](const std::string& path, const std::string& needle) {
    try {
      read_gmsh(path);
      FAIL() << "accepted " << path;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(needle), std::string::npos) << what;
    }
  };
  expect_error(run_gmsh(dir, "hex_box", "bin.msh", "-3 -bin -format msh41"), "binary");
  expect_error(run_gmsh(dir, "hex_box", "old.msh", "-3 -format msh22"), "4.1");
  expect_error(run_gmsh(dir, "two_volumes_tet", "p2.msh", "-3 -order 2 -format msh41"), "not supported");
  expect_error(dir / "missing.msh", "cannot open");
  // A file cut in the middle of $Elements.
  const std::string full = run_gmsh(dir, "hex_box", "cut.msh", "-3 -format msh41");
  std::string text = mumodel_test::slurp(full);
  text.resize(text.find("$Elements") + 60);
  { std::ofstream(full, std::ios::binary) << text; }
  expect_error(full, "$Elements");
}
