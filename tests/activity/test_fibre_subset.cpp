// SPDX-License-Identifier: GPL-3.0-or-later
// A number of fibres per unit (fibres.per_unit): which fibres run, which copy which, and the copy
// along the arc from the innervation zone, on hand-made fibres.
#include <gtest/gtest.h>

#include "mumodel/activity/fibres.hpp"

using namespace mumodel::activity;

namespace {
FibreGeometry straight(int unit, double length, double spacing, double junction) {
  FibreGeometry g;
  g.unit = unit;
  const int n = static_cast<int>(std::lround(length / spacing)) + 1;
  g.spacing = length / (n - 1);
  g.nodes = mumodel::MatX3::Zero(n, 3);
  for (int i = 0; i < n; ++i) g.arc.push_back(i * g.spacing);
  g.arc.back() = length;
  g.junction = junction;
  return g;
}
}  // namespace

TEST(FibreSubset, AllFibresRunWithoutALimitOrWhenAUnitHasFewer) {
  std::vector<FibreGeometry> f = {straight(0, 0.02, 1e-3, 0.01), straight(0, 0.03, 1e-3, 0.015),
                                  straight(1, 0.02, 1e-3, 0.01)};
  for (int per_unit : {0, 2, 5}) {
    const auto src = representative_fibres(f, per_unit);
    for (size_t k = 0; k < f.size(); ++k) EXPECT_EQ(src[k], k) << "per_unit " << per_unit;
  }
}

TEST(FibreSubset, OnePerUnitIsTheMedianLengthAndEveryOtherCopiesTheNearestInLength) {
  // Unit 0: lengths 10, 20, 31, 40, 50 mm (given shuffled); unit 1: 25 and 35 mm.
  std::vector<FibreGeometry> f;
  for (double L : {0.031, 0.05, 0.01, 0.04, 0.02}) f.push_back(straight(0, L, 1e-3, 0.5 * L));
  for (double L : {0.025, 0.035}) f.push_back(straight(1, L, 1e-3, 0.5 * L));
  auto src = representative_fibres(f, 1);
  for (size_t k = 0; k < 5; ++k) EXPECT_EQ(src[k], 0u) << k;  // the 31 mm fibre: rank (2*0+1)*5/2 = 2
  EXPECT_EQ(src[5], 6u);  // two fibres, one bin: rank (1 * 2) / 2 = 1, the 35 mm one
  EXPECT_EQ(src[6], 6u);
  // Two per unit of unit 0: ranks (1 * 5) / 4 = 1 and (3 * 5) / 4 = 3, i.e. 20 and 40 mm; the
  // 10 mm fibre copies 20, 31 and 50 copy 40.
  src = representative_fibres(f, 2);
  EXPECT_EQ(src[4], 4u);
  EXPECT_EQ(src[3], 3u);
  EXPECT_EQ(src[2], 4u);
  EXPECT_EQ(src[1], 3u);
  EXPECT_EQ(src[0], 3u);
  // Parts keep their own representatives: unit 1 split over two parts runs both.
  src = representative_fibres(f, 1, {0, 0, 0, 0, 0, 0, 1});
  EXPECT_EQ(src[5], 5u);
  EXPECT_EQ(src[6], 6u);
}

TEST(FibreSubset, CopyAlongTheArcFromTheInnervationZone) {
  // Source: 10 mm, nodes every 1 mm, zone at 4 mm, values 10 * arc[mm]. Target: 6 mm, nodes every
  // 0.5 mm, zone at 1 mm: its node at s sits at 4 + (s - 1) mm of the source, clamped to [0, 10].
  const FibreGeometry src = straight(0, 0.010, 1e-3, 0.004), dst = straight(0, 0.006, 5e-4, 0.001);
  std::vector<double> sv;
  for (double s : src.arc) sv.push_back(1e4 * s);
  std::vector<double> dv(dst.arc.size());
  copy_along_arc(src, sv.data(), dst, dv.data());
  for (size_t i = 0; i < dst.arc.size(); ++i) {
    const double at = std::clamp(0.004 + dst.arc[i] - 0.001, 0.0, 0.010);
    EXPECT_NEAR(dv[i], 1e4 * at, 1e-9) << "node " << i;  // linear data: interpolation is exact
  }
  EXPECT_NEAR(dv.front(), 30.0, 1e-9);
  EXPECT_NEAR(dv.back(), 90.0, 1e-9);
}

TEST(FibreSubset, ValueAtArcKeepsAUniformFieldToTheBitAndLinearDataExactly) {
  // The fibres vote at their scaffold points, between nodes: a uniform field must reach the
  // quadrature points unchanged (the uniform-field test of the voting), linear data exactly.
  const FibreGeometry g = straight(0, 0.010, 1e-3, 0.005);
  const std::vector<double> uniform(g.arc.size(), 0.1);
  std::vector<double> linear;
  for (double s : g.arc) linear.push_back(3.0 + 1e3 * s);
  for (double s : {0.0, 0.00037, 0.0031, 0.0049999, 0.0061, 0.01, -0.002, 0.013}) {
    EXPECT_EQ(value_at_arc(g, uniform.data(), s), 0.1) << s;
    EXPECT_NEAR(value_at_arc(g, linear.data(), s), 3.0 + 1e3 * std::clamp(s, 0.0, 0.01), 1e-12) << s;
  }
}
