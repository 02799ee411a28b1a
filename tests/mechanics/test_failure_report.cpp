// SPDX-License-Identifier: GPL-3.0-or-later
// fe-solve's failure report: an over-activated thin tet4 column that cannot converge exits 1,
// names the cell with the smallest J, and leaves the last converged state and the failing
// iterate in <out>.failure.h5 (+ .xdmf); the cell it names is the one the written displacements
// give by an independent volume computation. The shape quality of hand-made cells.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <filesystem>
#include <fstream>
#include <regex>

#include "mech_support.hpp"
#include "mumodel/activity.hpp"
#include "mumodel/artefact.hpp"
#include "mumodel/cell_quality.hpp"
#include "run_tool.hpp"

using namespace mech_test;
using mumodel_test::bin;
using mumodel_test::exists;
using mumodel_test::run;
using mumodel_test::TempDir;

TEST(CellQuality, IdealCellsAreOneAndDegenerateOnesZero) {
  Mesh m;
  m.cell_type = CellType::tet4;
  m.nodes.resize(4, 3);
  // The regular tetrahedron: alternate corners of a cube.
  m.nodes << 0, 0, 0, 1, 0, 1, 1, 1, 0, 0, 1, 1;
  m.cells.resize(1, 4);
  m.cells << 0, 1, 2, 3;
  EXPECT_NEAR(cell_quality(m, m.nodes, 0), 1.0, 1e-12);
  // A corner tetrahedron of the unit cube (edges 1, 1, 1, sqrt 2 x3): 6 sqrt 2 (1/6) / (3/2)^1.5.
  m.nodes << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  EXPECT_NEAR(cell_quality(m, m.nodes, 0), std::sqrt(2.0) / std::pow(1.5, 1.5), 1e-12);
  // A sliver: four nearly coplanar corners; inverted: negative.
  m.nodes << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1e-3;
  EXPECT_LT(std::abs(cell_quality(m, m.nodes, 0)), 2e-3);
  m.nodes << 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_NEAR(cell_quality(m, m.nodes, 0), -std::sqrt(2.0) / std::pow(1.5, 1.5), 1e-12);
  // hex8: a box of any proportions is 1; shearing the top by s gives 1 / sqrt(1 + s^2) at the
  // corners whose vertical edge leans.
  Mesh h = box(CellType::hex8, Vec3(3.0, 1.0, 0.2), {1, 1, 1});
  EXPECT_NEAR(cell_quality(h, h.nodes, 0), 1.0, 1e-12);
  MatX3 x = h.nodes;
  for (Eigen::Index a = 0; a < x.rows(); ++a) x(a, 0) += 0.5 * x(a, 2);  // dx/dz = 0.5
  EXPECT_NEAR(cell_quality(h, x, 0), 1.0 / std::sqrt(1.25), 1e-12);
}

TEST(FeSolveFailure, NamesTheCellWithTheSmallestJAndWritesBothStates) {
  TempDir d("fe-failure");
  // A thin column of tets, fixed at one end, its fibres along it, activated a hundred times
  // beyond the default S_max in one step that may be bisected twice: the linearised first
  // correction inverts cells.
  Mesh m = box(CellType::tet4, Vec3(0.02, 0.002, 0.002), {10, 1, 1});
  for (std::int64_t c = 0; c < m.n_cells(); ++c) m.cell_sets["column"].push_back(c);
  write_mesh(d / "mesh.h5", m, Provenance::current());
  write_activity(d / "activity.h5", ramp_activity(1), Provenance::current());
  std::ofstream(d / "material.json") << R"({"S_max": 3e7})";
  std::ofstream(d / "bc.json") << R"({"fixed": [{"set": "xmin"}]})";
  std::ofstream(d / "c.json") << R"({"newton": {"max_cutbacks": 2, "max_iterations": 8},
    "output": {"vtk": false, "csv": false}})";
  const std::string args = "--mesh " + d / "mesh.h5" + " --activity " + d / "activity.h5" + " --material " +
                           d / "material.json" + " --bc " + d / "bc.json" + " -c " + d / "c.json" +
                           " -q -o " + d / "result.h5";
  const auto r = run(bin("fe-solve") + " " + args);
  ASSERT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_FALSE(exists(d / "result.h5"));
  const std::string report = d / "result.failure.h5";
  ASSERT_TRUE(exists(report)) << r.err;
  ASSERT_TRUE(exists(d / "result.failure.xdmf"));
  EXPECT_NE(r.err.find(report), std::string::npos) << r.err;
  std::smatch hit;
  ASSERT_TRUE(
      std::regex_search(r.err, hit, std::regex("smallest J (\\S+) in cell ([0-9]+) \\(set ([a-z_]+)")))
      << r.err;
  const double named_J = std::stod(hit[1]);
  const std::int64_t named = std::stoll(hit[2]);

  ArtefactReader f(report, "mumodel.fe-failure", 1);
  const auto t = f.doubles("states/time", {2});
  EXPECT_LT(t[0], t[1]);  // the last converged state comes before the failing iterate
  const auto nn = static_cast<long long>(m.n_nodes()), nc = static_cast<long long>(m.n_cells());
  const auto u = f.doubles("states/displacement", {2, nn, 3}, true);
  const auto J = f.doubles("states/J_min", {2, nc}, true);
  const auto alpha = f.doubles("states/alpha_m", {2, nc});
  const auto update = f.doubles("states/update", {2, nn}, true);
  // Independently: a tet's J is its deformed over its reference volume.
  const auto volume = [&](std::int64_t c, int state) {
    Eigen::Matrix3d e;
    for (int k = 1; k < 4; ++k)
      for (int i = 0; i < 3; ++i) {
        const auto a = m.cells(c, k), o = m.cells(c, 0);
        const double du = state < 0 ? 0.0
                                    : u[static_cast<size_t>(state * nn * 3 + 3 * a + i)] -
                                          u[static_cast<size_t>(state * nn * 3 + 3 * o + i)];
        e(i, k - 1) = m.nodes(a, i) - m.nodes(o, i) + du;
      }
    return e.determinant();
  };
  std::int64_t worst = 0;
  double worst_J = 1e300;
  for (std::int64_t c = 0; c < m.n_cells(); ++c) {
    const double Jc = volume(c, 1) / volume(c, -1);
    EXPECT_NEAR(J[static_cast<size_t>(nc + c)], Jc, 1e-9 * std::max(1.0, std::abs(Jc))) << "cell " << c;
    if (Jc < worst_J) worst_J = Jc, worst = c;
    EXPECT_GT(volume(c, 0), 0.0) << "the converged state has an inverted cell " << c;
  }
  EXPECT_NEAR(volume(named, 1) / volume(named, -1), worst_J, 1e-9 * std::abs(worst_J))
      << "named cell " << named << ", independently the worst is " << worst;
  EXPECT_NEAR(named_J, worst_J, 1e-3 * std::abs(worst_J));
  EXPECT_LE(worst_J, 0.0) << "the failing iterate of this case inverts a cell";
  EXPECT_EQ(std::string(hit[3]), "column");
  // The failing iterate's activation is the failing substep's (the ramp at its time), the
  // converged state's its own; the update is non-zero where the iterate moved.
  EXPECT_NEAR(alpha[static_cast<size_t>(nc)], t[1], 1e-12);
  EXPECT_NEAR(alpha[0], t[0], 1e-12);
  double moved = 0;
  for (long long a = 0; a < nn; ++a) moved = std::max(moved, update[static_cast<size_t>(nn + a)]);
  EXPECT_GT(moved, 0.0);
  const std::string xdmf = [&] {
    std::ifstream in(d / "result.failure.xdmf");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  for (const char* field : {"J_min", "quality", "alpha_m", "newton_update", "residual", "cell_set"})
    EXPECT_NE(xdmf.find("Name=\"" + std::string(field) + "\""), std::string::npos) << field;

  // A run of the same output that converges (the passive column, unloaded) removes the stale report.
  std::ofstream(d / "material.json") << R"({"S_max": 0})";
  const auto ok = run(bin("fe-solve") + " " + args);
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_FALSE(exists(report));
  EXPECT_FALSE(exists(d / "result.failure.xdmf"));
}
