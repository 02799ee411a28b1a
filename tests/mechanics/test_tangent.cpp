// SPDX-License-Identifier: GPL-3.0-or-later
// Consistent tangent: the assembled K equals central differences of the assembled internal
// forces at a deformed, active state, for F-bar hex8 and F-bar-patch tet4 (and plain elements).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <random>

#include "mech_support.hpp"

using namespace mech_test;

static double tangent_error(CellType t, Volumetric volumetric, int tet_patch_size = 8,
                            HexPatch hex_patch = HexPatch::cell) {
  // 3x2x2 for 2x2x2 hex patches: one whole block and a layer of 1x2x2 left over.
  std::array<std::int64_t, 3> cells{2, 2, 1};
  if (hex_patch != HexPatch::cell) cells = {3, 2, 2};
  Mesh mesh = box(t, Vec3(0.02, 0.01, 0.01), cells, Vec3(1, 0.3, 0.2).normalized());
  for (std::int64_t c = 0; c < mesh.n_cells(); ++c) mesh.gamma[c] = c % 3 == 0 ? 0.9 : 1.0;
  Material mat = default_material();
  mat.lambda_opt = 1.05;
  ElementOptions eo;
  eo.volumetric = volumetric;
  eo.threads = 1;
  eo.tet_patch_size = tet_patch_size;
  eo.hex_patch = hex_patch;
  Model model(mesh, mat, eo);
  if (hex_patch != HexPatch::cell) {
    EXPECT_EQ(model.n_patches(), 2);
  }
  std::vector<double> alpha(static_cast<size_t>(model.n_points()));
  for (size_t i = 0; i < alpha.size(); ++i) alpha[i] = 0.3 + 0.6 * double(i % 7) / 6.0;
  model.set_activation(alpha);
  std::mt19937_64 rng(7);
  Eigen::VectorXd u(model.n_dof());
  for (int i = 0; i < u.size(); ++i) u[i] = 4e-4 * (double(rng() % 2001) / 1000.0 - 1.0);
  // A stretch along x so that I4 > 1 at every point (fibre part on).
  for (std::int64_t a = 0; a < mesh.n_nodes(); ++a) u[3 * a] += 0.08 * mesh.nodes(a, 0);
  Eigen::VectorXd f, fp, fm;
  SparseMatrix K = model.pattern();
  EXPECT_TRUE(model.assemble(u, f, &K));
  Eigen::MatrixXd Kd = Eigen::MatrixXd(K);
  const double h = 1e-8;
  double err = 0;
  for (int j = 0; j < u.size(); ++j) {
    Eigen::VectorXd up = u, um = u;
    up[j] += h;
    um[j] -= h;
    model.assemble(up, fp, nullptr);
    model.assemble(um, fm, nullptr);
    err = std::max(err, ((fp - fm) / (2 * h) - Kd.col(j)).cwiseAbs().maxCoeff());
  }
  std::printf("tangent error %s %s: %.3e\n", to_string(t).c_str(), name_of(volumetric, kVolumetrics).c_str(),
              err / Kd.cwiseAbs().maxCoeff());
  return err / Kd.cwiseAbs().maxCoeff();
}

TEST(Tangent, Hex8FbarMatchesFiniteDifferences) {
  EXPECT_LT(tangent_error(CellType::hex8, Volumetric::fbar), 1e-6);
}
TEST(Tangent, Tet4FbarPatchMatchesFiniteDifferences) {
  EXPECT_LT(tangent_error(CellType::tet4, Volumetric::fbar), 1e-6);
}
TEST(Tangent, Hex8FbarOn2x2x2PatchesMatchesFiniteDifferences) {
  EXPECT_LT(tangent_error(CellType::hex8, Volumetric::fbar, 8, HexPatch::block_2x2x2), 1e-6);
}
TEST(Tangent, Hex8StandardMatchesFiniteDifferences) {
  EXPECT_LT(tangent_error(CellType::hex8, Volumetric::standard), 1e-6);
}

TEST(Tangent, AssemblyIsDeterministicAcrossThreadCounts) {
  Mesh mesh = box(CellType::hex8, Vec3(0.04, 0.01, 0.01), {16, 4, 4});
  Material mat = default_material();
  ElementOptions e1, e2;
  e1.threads = 1;
  e2.threads = 2;
  Model m1(mesh, mat, e1), m2(mesh, mat, e2);
  Eigen::VectorXd u(m1.n_dof());
  for (int i = 0; i < u.size(); ++i) u[i] = 1e-4 * std::sin(0.37 * i);
  Eigen::VectorXd f1, f2;
  SparseMatrix K1 = m1.pattern(), K2 = m2.pattern();
  m1.assemble(u, f1, &K1);
  m2.assemble(u, f2, &K2);
  EXPECT_EQ((f1 - f2).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(Eigen::Map<Eigen::VectorXd>(K1.valuePtr(), K1.nonZeros()),
            Eigen::Map<Eigen::VectorXd>(K2.valuePtr(), K2.nonZeros()));
}
// Single-cell tet4 patches take the fixed-size (12-dof) kernel, multi-cell ones the dynamic one.
TEST(Tangent, Tet4SingleCellKernelsMatchFiniteDifferences) {
  EXPECT_LT(tangent_error(CellType::tet4, Volumetric::standard), 1e-6);
  EXPECT_LT(tangent_error(CellType::tet4, Volumetric::fbar, 1), 1e-6);
}
