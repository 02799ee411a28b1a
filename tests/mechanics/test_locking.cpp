// SPDX-License-Identifier: GPL-3.0-or-later
// Volumetric locking: Cook's membrane in plane strain with a nearly incompressible material
// (K/mu about 2500). F-bar hex8 and F-bar-patch tet4 tip displacements converge under
// refinement and agree at the finest level within 2 %; hex8 on 2x2x2 patches converges to the same
// limit from above; plain tet4 locks.
#include <gtest/gtest.h>

#include <cstdio>

#include "mech_support.hpp"
#include "mumodel/mechanics/activation.hpp"

using namespace mech_test;

// Tip (top right corner) vertical displacement for an n x n x 1 mesh.
static double cook_tip(CellType type, int n, Volumetric volumetric, HexPatch hex_patch = HexPatch::cell) {
  const double s = 1e-3;
  const auto [mesh, bc] = cook_membrane(type, n);
  const Material mat = isotropic(4e4, 0.0, 1e8);
  ActivationField passive(mesh, nullptr, nullptr, false, 4.0, "", "");
  ElementOptions eo;
  eo.volumetric = volumetric;
  eo.hex_patch = hex_patch;
  RunOut r = solve(mesh, mat, bc, passive, {0.5, 1.0}, eo);
  double tip = 0;
  int cnt = 0;
  for (std::int64_t a = 0; a < mesh.n_nodes(); ++a)
    if (std::abs(mesh.nodes(a, 0) - 48 * s) < 1e-9 && std::abs(mesh.nodes(a, 1) - 60 * s) < 1e-9)
      tip += r.u[3 * a + 1], ++cnt;
  EXPECT_EQ(cnt, 2);
  return tip / cnt;
}

TEST(Locking, CooksMembraneConvergesAndElementsAgree) {
  std::vector<int> levels{4, 8, 16, 32};
  std::vector<double> hex, tet, hex4;
  for (int n : levels) {
    hex.push_back(cook_tip(CellType::hex8, n, Volumetric::fbar));
    tet.push_back(cook_tip(CellType::tet4, n, Volumetric::fbar));
    hex4.push_back(
        cook_tip(CellType::hex8, n, Volumetric::fbar, HexPatch::block_2x2x2));  // 2x2x1 blocks in one layer
    std::printf("cook n=%2d: hex8 F-bar %.6f mm, tet4 F-bar-patch %.6f mm, hex8 2x2x2 patches %.6f mm\n", n,
                hex.back() * 1e3, tet.back() * 1e3, hex4.back() * 1e3);
  }
  for (size_t i = 2; i < levels.size(); ++i) {
    EXPECT_LT(std::abs(hex[i] - hex[i - 1]), std::abs(hex[i - 1] - hex[i - 2])) << "hex8 level " << levels[i];
    EXPECT_LT(std::abs(tet[i] - tet[i - 1]), std::abs(tet[i - 1] - tet[i - 2])) << "tet4 level " << levels[i];
  }
  EXPECT_LT(std::abs(hex.back() - tet.back()) / hex.back(), 0.02);
  // 2x2x2 patches are softer than one-cell ones (measured: above them at every level, converging
  // from above) and the two converge to one limit: their gap falls at least as fast as O(h).
  for (size_t i = 0; i < levels.size(); ++i) {
    EXPECT_GT(hex4[i], hex[i]) << "level " << levels[i];
    if (i > 0) {
      EXPECT_LT(hex4[i] - hex[i], 0.55 * (hex4[i - 1] - hex[i - 1])) << "level " << levels[i];
    }
  }
  // The same tets without the patch volume constraint lock: far too stiff.
  const double plain = cook_tip(CellType::tet4, 16, Volumetric::standard);
  std::printf("cook n=16: plain tet4 %.6f mm\n", plain * 1e3);
  EXPECT_LT(plain, 0.7 * tet[2]);
}
