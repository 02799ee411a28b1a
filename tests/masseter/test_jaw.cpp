// SPDX-License-Identifier: GPL-3.0-or-later
// The finite-element jaw's quantities by hand: the bite force and its Table 2 angles from a molar
// reaction, fibre angles against an occlusal plane (and the BodyParts3D deep head's measured mean
// line, docs in pipelines/masseter/jaw.md), and one Laplace potential per cell set (two boxes,
// each with its own axis).
#include <gtest/gtest.h>

#include <cmath>

#include "masseter_test.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/geometry/box.hpp"
#include "mumodel/geometry/laplace_fibres.hpp"
#include "mumodel/masseter/jaw.hpp"

using namespace mumodel;
using namespace mumodel::masseter;

namespace {
using masseter_test::kDeg;
}

// f = (3, -4, 12) N: |f| = 13; F_LR 3 (left), F_PA 4 (anterior: -y), F_CC 12; horizontal angle
// atan2(-3, 4) = -36.87 deg (towards the left of anterior), elevation asin(12/13), angle to the
// midsagittal plane asin(3/13).
TEST(JawBite, TableTwoQuantitiesByHand) {
  const Vec3 reaction(-3, 4, -12);  // the support's force on the molar
  const Vec3 f = bite_force_from_reaction(reaction);
  EXPECT_EQ(f, Vec3(3, -4, 12));
  const BiteTable t = bite_table(f);
  EXPECT_DOUBLE_EQ(t.components.lr, 3);
  EXPECT_DOUBLE_EQ(t.components.pa, 4);
  EXPECT_DOUBLE_EQ(t.components.cc, 12);
  EXPECT_NEAR(t.components.magnitude, 13, 1e-12);
  EXPECT_NEAR(t.components.angle_deg, -std::atan2(3.0, 4.0) * kDeg, 1e-12);
  EXPECT_NEAR(t.elevation_deg, std::asin(12.0 / 13.0) * kDeg, 1e-12);
  EXPECT_NEAR(t.sagittal_deg, std::asin(3.0 / 13.0) * kDeg, 1e-12);
  // Straight up: elevation 90, in the midsagittal plane.
  const BiteTable up = bite_table(Vec3(0, 0, 100));
  EXPECT_NEAR(up.elevation_deg, 90, 1e-12);
  EXPECT_NEAR(up.sagittal_deg, 0, 1e-12);
  // Posterior: -180 deg by convention.
  EXPECT_NEAR(bite_table(Vec3(0, 1, 0)).components.angle_deg, -180, 1e-12);
}

TEST(JawFibres, LineAnglesByHand) {
  const Vec3 n(0, 0, 1);
  // Up and forwards at 45 deg (anterior is -y); the sign of the line does not matter.
  for (const Vec3& d : {Vec3(0, -1, 1), Vec3(0, 1, -1)}) {
    const LineAngles a = line_angles(d, n, 1);
    EXPECT_NEAR(a.sagittal_deg, 45, 1e-12);
    EXPECT_NEAR(a.frontal_deg, 90, 1e-12);
    EXPECT_NEAR(a.plane_deg, 45, 1e-12);
  }
  // Up and backwards at 60 deg from the vertical: 120 deg sagittal.
  EXPECT_NEAR(line_angles(Vec3(0, std::sqrt(3.0), 1), n, 1).sagittal_deg, 150, 1e-12);
  EXPECT_NEAR(line_angles(Vec3(0, 1, std::sqrt(3.0)), n, 1).sagittal_deg, 120, 1e-12);
  // The top leaning laterally: below 90 deg on its own side, above on the other.
  EXPECT_NEAR(line_angles(Vec3(-1, 0, 1), n, -1).frontal_deg, 45, 1e-12);
  EXPECT_NEAR(line_angles(Vec3(-1, 0, 1), n, 1).frontal_deg, 135, 1e-12);
  EXPECT_THROW(line_angles(Vec3(0, 0, 1), n, 0), InputError);
}

// The BodyParts3D right deep head's mean line, insertion (-39.6, -125.0, 1464.3) mm to origin
// (-58.7, -118.8, 1511.4) mm, against the occlusal plane with normal (0.001, -0.172, 0.985):
// 107 deg sagittal, 67 deg frontal, 62 deg to the plane, as measured independently from the same
// surfaces (pipelines/masseter/jaw.md, rounded to a degree).
TEST(JawFibres, MeasuredDeepHeadLine) {
  const Vec3 d = Vec3(-58.7, -118.8, 1511.4) - Vec3(-39.6, -125.0, 1464.3);
  const LineAngles a = line_angles(d, Vec3(0.001, -0.172, 0.985), -1);
  EXPECT_NEAR(a.sagittal_deg, 107, 0.5);
  EXPECT_NEAR(a.frontal_deg, 67, 0.5);
  EXPECT_NEAR(a.plane_deg, 62, 0.5);
}

// Two boxes side by side along x as two cell sets: A (x < 10 mm) between its faces x = 0 and
// x = 10 mm, B (x > 10 mm) between its faces y = 0 and y = 10 mm. Each potential is linear in its
// own box, so a0 is +x in every cell of A and +y in every cell of B, and a run on one set leaves
// the other's cells alone (zero rows).
TEST(JawFibres, OnePotentialPerCellSet) {
  for (CellType t : {CellType::hex8, CellType::tet4}) {
    geometry::BoxSpec b = geometry::box_spec(t, Vec3(0.02, 0.01, 0.01), {4, 2, 2});
    Mesh m = geometry::make_box(b);
    const double mid = 0.01, eps = 1e-12;
    for (std::int64_t c = 0; c < m.n_cells(); ++c) {
      double x = 0;
      for (int a = 0; a < nodes_per_cell(t); ++a) x += m.nodes(m.cells(c, a), 0) / nodes_per_cell(t);
      m.cell_sets[x < mid ? "A" : "B"].push_back(c);
    }
    for (std::int64_t n = 0; n < m.n_nodes(); ++n) {
      const double x = m.nodes(n, 0), y = m.nodes(n, 1);
      if (x < eps) m.node_sets["a_from"].push_back(n);
      if (std::abs(x - mid) < eps) m.node_sets["a_to"].push_back(n);
      if (x > mid - eps && y < eps) m.node_sets["b_from"].push_back(n);
      if (x > mid - eps && y > 0.01 - eps) m.node_sets["b_to"].push_back(n);
    }
    geometry::LaplaceOptions o;
    o.of = "A";
    o.from_set = "a_from";
    o.to_set = "a_to";
    const auto ra = geometry::laplace_fibres(m, o, "boxes");
    EXPECT_EQ(ra.cells, m.cell_sets["A"]);
    for (auto c : m.cell_sets["A"]) EXPECT_NEAR(ra.direction(c, 0), 1.0, 1e-9) << c;
    for (auto c : m.cell_sets["B"]) EXPECT_EQ(ra.direction.row(c).norm(), 0.0) << c;
    o.of = "B";
    o.from_set = "b_from";
    o.to_set = "b_to";
    const auto rb = geometry::laplace_fibres(m, o, "boxes");
    for (auto c : m.cell_sets["B"]) EXPECT_NEAR(rb.direction(c, 1), 1.0, 1e-9) << c;
    for (auto c : m.cell_sets["A"]) EXPECT_EQ(rb.direction.row(c).norm(), 0.0) << c;
    // phi is y / 10 mm on B's nodes, including those on the face B shares with A.
    for (std::int64_t n = 0; n < m.n_nodes(); ++n)
      if (m.nodes(n, 0) > mid - eps) {
        EXPECT_NEAR(rb.phi[n], m.nodes(n, 1) / 0.01, 1e-10) << n;
      }
    o.of = "C";  // no such cell set
    EXPECT_THROW(geometry::laplace_fibres(m, o, "boxes"), InputError);
  }
}
