// SPDX-License-Identifier: GPL-3.0-or-later
// mesh from-surface: CGAL Mesh_3 tet meshes keep the enclosed volume of the surface (computed
// here independently by the divergence theorem), are deterministic, and open or self-
// intersecting surfaces are refused with one line and no output.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "mumodel/geometry/surface_mesh.hpp"
#include "obj_soup.hpp"
#include "run_tool.hpp"
#include "sphere_soup.hpp"

using namespace mumodel;

namespace {

using mumodel_test::read_obj;
using mumodel_test::Soup;

using mumodel_test::sphere;
using mumodel_test::write_off;

// Enclosed volume by the divergence theorem: sum of signed tetrahedra (0, a, b, c) / 6.
double soup_volume(const Soup& s) {
  double v = 0;
  for (const auto& f : s.f) v += s.v[f[0]].dot(s.v[f[1]].cross(s.v[f[2]])) / 6.0;
  return std::abs(v);
}

std::string mesh_cmd() { return mumodel_test::bin("mesh") + " from-surface "; }

}  // namespace

TEST(FromSurface, SphereVolumeMatchesTheSurface) {
  mumodel_test::TempDir dir("surface");
  const Soup s = sphere(0.01, Vec3(0.001, -0.002, 0.003), 3);
  write_off(dir / "sphere.off", {s});
  geometry::SurfaceMeshOptions o;
  o.size = 0.002;
  o.facet_distance = 2e-5;  // chords within 0.02 mm of the surface: volume within ~3 * 0.02 / 10
  geometry::SurfaceInfo info;
  const Mesh m = geometry::mesh_surface(dir / "sphere.off", o, &info);
  EXPECT_EQ(m.cell_type, CellType::tet4);
  for (std::int64_t c = 0; c < m.n_cells(); ++c) {  // every tet positively oriented
    const Vec3 a = m.nodes.row(m.cells(c, 0)), b = m.nodes.row(m.cells(c, 1)), d = m.nodes.row(m.cells(c, 2)),
               e = m.nodes.row(m.cells(c, 3));
    ASSERT_GT((b - a).cross(d - a).dot(e - a), 0.0) << "cell " << c;
  }
  const double v = soup_volume(s);
  EXPECT_NEAR(info.enclosed_volume, v, 1e-12 * v);
  EXPECT_NEAR(geometry::mesh_volume(m), v, 0.01 * v);
  // The boundary side set covers the surface: its area is the surface's within 2 %.
  double surface_area = 0;
  for (const auto& f : s.f) surface_area += 0.5 * (s.v[f[1]] - s.v[f[0]]).cross(s.v[f[2]] - s.v[f[0]]).norm();
  double area = 0;
  for (const Side& sd : m.side_sets.at("boundary")) {
    const auto fn = face_nodes(m.cell_type, sd.face);
    const Vec3 a = m.nodes.row(m.cells(sd.cell, fn[0])), b = m.nodes.row(m.cells(sd.cell, fn[1])),
               c = m.nodes.row(m.cells(sd.cell, fn[2]));
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  EXPECT_NEAR(area, surface_area, 0.02 * surface_area);
}

// Same surface and seed give the same bytes (the command line is part of provenance, so both
// runs use the same relative paths, in two folders).
TEST(FromSurface, RepeatedRunsGiveIdenticalBytes) {
  mumodel_test::TempDir dir("surface-rep");
  for (const char* sub : {"a", "b"}) {
    std::filesystem::create_directories(dir / sub);
    write_off(dir / (std::string(sub) + "/s.off"), {sphere(0.01, Vec3::Zero(), 2)});
    const auto r = mumodel_test::run("cd " + (dir / sub) + " && " + mesh_cmd() +
                                     "s.off --size 0.004 --seed 7 --quiet -o m.h5");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  EXPECT_EQ(mumodel_test::slurp(dir / "a/m.h5"), mumodel_test::slurp(dir / "b/m.h5"));
}

TEST(FromSurface, OpenAndSelfIntersectingSurfacesAreRefused) {
  mumodel_test::TempDir dir("surface-bad");
  Soup open = sphere(0.01, Vec3::Zero(), 1);
  open.f.pop_back();
  write_off(dir / "open.off", {open});
  write_off(dir / "twice.off", {sphere(0.01, Vec3::Zero(), 1), sphere(0.01, Vec3(0.005, 0, 0), 1)});
  for (auto [file, words] :
       {std::pair<std::string, std::string>{"open.off", "open"}, {"twice.off", "intersects itself"}}) {
    const auto r = mumodel_test::run(mesh_cmd() + (dir / file) + " --size 0.004 -o " + (dir / "out.h5"));
    EXPECT_EQ(r.code, 2) << file << ": " << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_FALSE(mumodel_test::exists(dir / "out.h5"));
  }
}

TEST(FromSurface, RealMandibleVolumeWithinOnePercent) {
  const std::string obj = std::string(MUMODEL_DATA_DIR) + "/artisynth-dynjaw/jaw_smooth.obj";
  if (!mumodel_test::exists(obj))
    GTEST_SKIP() << "no " << obj
                 << " (not distributed with mumodel: configure with -DMUMODEL_DATA_DIR=FOLDER)";
  mumodel_test::TempDir dir("mandible");
  std::ofstream(dir / "cfg.json") << R"({"scale": 0.001, "size": 0.004, "facet_distance": 0.0001})";
  const auto r =
      mumodel_test::run(mesh_cmd() + obj + " --config " + (dir / "cfg.json") + " -o " + (dir / "jaw.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  const double expected = soup_volume(read_obj(obj, 1e-3));
  EXPECT_NEAR(expected, 5.764e-5, 0.001 * 5.764e-5);  // meshcheck.txt of the data folder: 5.764e4 mm^3
  const Mesh m = read_mesh(dir / "jaw.h5");
  EXPECT_NEAR(geometry::mesh_volume(m), expected, 0.01 * expected);
}
