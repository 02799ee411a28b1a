// SPDX-License-Identifier: GPL-3.0-or-later
// The F-bar volume patches of hex8 meshes (element.hex_patch): 2x2x2 blocks where the grid
// allows, every cell in exactly one patch otherwise; a homogeneous deformation, where every
// point's J is the patch's J_bar, gives the same forces whatever the patches.
#include <gtest/gtest.h>

#include <set>

#include "mech_support.hpp"

using namespace mech_test;

namespace {

ElementOptions blocks() {
  ElementOptions eo;
  eo.hex_patch = HexPatch::block_2x2x2;
  eo.threads = 1;
  return eo;
}

// The cells of a box numbered x fastest, then y, then z (mesh box's order).
std::array<std::int64_t, 3> ijk(std::int64_t c, const std::array<std::int64_t, 3>& n) {
  return {c % n[0], (c / n[0]) % n[1], c / (n[0] * n[1])};
}

}  // namespace

TEST(VolumePatches, EvenHexGridIsTiledWith2x2x2Blocks) {
  const std::array<std::int64_t, 3> n{4, 6, 2};
  const Mesh mesh = box(CellType::hex8, Vec3(0.04, 0.01, 0.01), n);
  const auto patches = volume_patches(mesh, blocks());
  ASSERT_EQ(patches.size(), 6u);  // 2 x 3 x 1 blocks
  for (const auto& p : patches) {
    ASSERT_EQ(p.size(), 8u);
    // A 2x2x2 block: its cells' indices take two consecutive values, the lower one even, on every axis.
    for (int k = 0; k < 3; ++k) {
      std::set<std::int64_t> v;
      for (std::int64_t c : p) v.insert(ijk(c, n)[k]);
      ASSERT_EQ(v.size(), 2u);
      EXPECT_EQ(*v.begin() % 2, 0);
      EXPECT_EQ(*v.rbegin(), *v.begin() + 1);
    }
  }
  // The default, and any mesh with element.volumetric "standard": one cell per patch.
  EXPECT_EQ(volume_patches(mesh, ElementOptions{}).size(), static_cast<size_t>(mesh.n_cells()));
  ElementOptions plain = blocks();
  plain.volumetric = Volumetric::standard;
  EXPECT_EQ(volume_patches(mesh, plain).size(), static_cast<size_t>(mesh.n_cells()));
}

TEST(VolumePatches, OddHexGridsAndOneCellLayersAreCoveredOnce) {
  for (const std::array<std::int64_t, 3> n :
       {std::array<std::int64_t, 3>{5, 4, 3}, {3, 3, 3}, {6, 5, 1}, {1, 1, 1}, {7, 1, 1}}) {
    const Mesh mesh = box(CellType::hex8, Vec3(0.04, 0.01, 0.01), n);
    const auto patches = volume_patches(mesh, blocks());
    std::vector<int> seen(static_cast<size_t>(mesh.n_cells()), 0);
    for (const auto& p : patches) {
      for (std::int64_t c : p) ++seen[static_cast<size_t>(c)];
      // No patch is a lone cell unless the mesh is one cell; none is larger than a block and
      // what joined it.
      if (mesh.n_cells() > 1) {
        EXPECT_GE(p.size(), 2u) << n[0] << "x" << n[1] << "x" << n[2];
      }
      EXPECT_LE(p.size(), 12u) << n[0] << "x" << n[1] << "x" << n[2];
    }
    for (int s : seen) ASSERT_EQ(s, 1) << n[0] << "x" << n[1] << "x" << n[2];
  }
  // A layer one cell thick (Cook's membrane) gets 2x2x1 blocks.
  const std::array<std::int64_t, 3> n{4, 4, 1};
  const auto layer = volume_patches(box(CellType::hex8, Vec3(0.04, 0.04, 0.01), n), blocks());
  ASSERT_EQ(layer.size(), 4u);
  for (const auto& p : layer) EXPECT_EQ(p.size(), 4u);
}

TEST(VolumePatches, HomogeneousDeformationGivesTheSameForcesWhateverThePatches) {
  const Mesh mesh = box(CellType::hex8, Vec3(0.04, 0.01, 0.01), {5, 4, 2}, Vec3(1, 0.2, 0.1).normalized());
  const Material mat = default_material();
  ElementOptions cell;
  cell.threads = 1;
  Model one(mesh, mat, cell), eight(mesh, mat, blocks());
  ASSERT_LT(eight.n_patches(), one.n_patches());
  std::vector<double> alpha(static_cast<size_t>(one.n_points()), 0.6);
  one.set_activation(alpha);
  eight.set_activation(alpha);
  // u = (F - I) X with a volume change (det F = 1.02), so J_bar = J at every point.
  Mat3 F;
  F << 1.03, 0.01, -0.02, 0.00, 0.99, 0.015, 0.01, -0.005, 1.0;
  Eigen::VectorXd u(one.n_dof());
  for (std::int64_t a = 0; a < mesh.n_nodes(); ++a)
    u.segment<3>(3 * a) = (F - Mat3::Identity()) * mesh.nodes.row(a).transpose();
  Eigen::VectorXd f1, f8;
  ASSERT_TRUE(one.assemble(u, f1, nullptr));
  ASSERT_TRUE(eight.assemble(u, f8, nullptr));
  EXPECT_LT((f1 - f8).cwiseAbs().maxCoeff(), 1e-12 * f1.cwiseAbs().maxCoeff());
  EXPECT_GT(f1.cwiseAbs().maxCoeff(), 0.0);
}
