// SPDX-License-Identifier: GPL-3.0-or-later
// metrics fibre-angles' computation (masseter::fibre_angles) on a two-tet mesh by hand: the
// volume-weighted mean a0 (signs made to point up), the origin and insertion centroids, their
// angles against a horizontal occlusal plane on either side, the JSON and the bad sets.
#include <gtest/gtest.h>

#include <cmath>

#include "masseter_test.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/masseter/fibre_angles.hpp"

using namespace mumodel;
using namespace mumodel::masseter;

namespace {

using masseter_test::kDeg;

// Tet A: the unit corner tet (volume 1/6), a0 = +z given as -z. Tet B: A scaled by 2 and moved
// to x = 5 (volume 8/6), a0 = (0, -1, 1)/sqrt(2) (up and forwards) given as its negative.
// Origin: nodes (1, 0, 0) and (0, 0, 1); insertion: node (0, 0, 0).
Mesh two_tets() {
  Mesh m;
  m.cell_type = CellType::tet4;
  m.nodes.resize(8, 3);
  const double corner[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 4; ++i) {
    m.nodes.row(i) << corner[i][0], corner[i][1], corner[i][2];
    m.nodes.row(4 + i) << 5 + 2 * corner[i][0], 2 * corner[i][1], 2 * corner[i][2];
  }
  m.cells.resize(2, 4);
  m.cells.row(0) << 0, 1, 2, 3;
  m.cells.row(1) << 4, 5, 6, 7;
  m.fibre_location = FieldLocation::cell;
  m.fibre_direction.resize(2, 3);
  m.fibre_direction.row(0) << 0, 0, -1;
  m.fibre_direction.row(1) << 0, 1 / std::sqrt(2.0), -1 / std::sqrt(2.0);
  m.gamma = Eigen::VectorXd::Ones(2);
  m.cell_sets["head"] = {0, 1};
  m.cell_sets["empty"] = {};
  m.node_sets["head_origin"] = {1, 3};
  m.node_sets["head_insertion"] = {0};
  return m;
}

}  // namespace

// Mean a0 ~ (1/6) (0, 0, 1) + (8/6) (0, -1, 1)/sqrt(2): anterior part 8/sqrt(2), up part
// 1 + 8/sqrt(2) (times 1/6), no lateral part. Line: (0.5, 0, 0.5), length sqrt(0.5), up and
// towards +x (the left): 45 deg frontal on the left, 135 on the right, 90 sagittal, 45 to the plane.
TEST(FibreAngles, TwoTetHeadByHand) {
  const Mesh m = two_tets();
  const double ant = 8 / std::sqrt(2.0), up = 1 + 8 / std::sqrt(2.0);
  const FibreAngles r =
      fibre_angles(m, {{"head", "head_origin", "head_insertion", 1}}, Vec3(0, 0, 2), "m.h5");
  ASSERT_EQ(r.heads.size(), 1u);
  const HeadAngles& h = r.heads[0];
  EXPECT_EQ(h.cells, 2u);
  EXPECT_NEAR(h.fibre_direction.x(), 0, 1e-15);
  EXPECT_NEAR(h.fibre_direction.y(), -ant / std::hypot(ant, up), 1e-14);
  EXPECT_NEAR(h.fibre_direction.z(), up / std::hypot(ant, up), 1e-14);
  EXPECT_NEAR(h.fibres.sagittal_deg, std::atan2(up, ant) * kDeg, 1e-12);
  EXPECT_NEAR(h.fibres.frontal_deg, 90, 1e-12);
  EXPECT_NEAR(h.fibres.plane_deg, std::asin(up / std::hypot(ant, up)) * kDeg, 1e-12);
  EXPECT_NEAR((h.origin_centroid - Vec3(0.5, 0, 0.5)).norm(), 0, 1e-15);
  EXPECT_NEAR(h.insertion_centroid.norm(), 0, 1e-15);
  EXPECT_NEAR(h.line_length, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(h.line.sagittal_deg, 90, 1e-12);
  EXPECT_NEAR(h.line.frontal_deg, 45, 1e-12);
  EXPECT_NEAR(h.line.plane_deg, 45, 1e-12);

  // The tool's JSON carries the same figures; the right side's frontal angle is the supplement.
  const json& j = r.summary["heads"]["head"];
  EXPECT_EQ(r.summary["mesh"], "m.h5");
  EXPECT_EQ(j["cells"], 2);
  EXPECT_DOUBLE_EQ(j["fibres"]["sagittal_deg"].get<double>(), h.fibres.sagittal_deg);
  EXPECT_DOUBLE_EQ(j["line_length_m"].get<double>(), h.line_length);
  EXPECT_DOUBLE_EQ(j["line"]["direction"][0].get<double>(), std::sqrt(0.5));
  EXPECT_EQ(r.line, "head 49.6/90.0 deg (line 90.0/45.0)");
  const FibreAngles right =
      fibre_angles(m, {{"head", "head_origin", "head_insertion", -1}}, Vec3(0, 0, 1), "m.h5");
  EXPECT_NEAR(right.heads[0].line.frontal_deg, 135, 1e-12);
  EXPECT_NEAR(right.heads[0].fibres.sagittal_deg, h.fibres.sagittal_deg, 1e-12);
}

TEST(FibreAngles, MissingOrEmptySetNamesTheMesh) {
  const Mesh m = two_tets();
  for (const HeadSets& bad : {HeadSets{"nope", "head_origin", "head_insertion", 1},
                              HeadSets{"empty", "head_origin", "head_insertion", 1},
                              HeadSets{"head", "head_insertion", "nope", 1}}) {
    try {
      fibre_angles(m, {bad}, Vec3(0, 0, 1), "m.h5");
      ADD_FAILURE() << "accepted " << bad.set << "/" << bad.insertion;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("m.h5: no (or an empty) ", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(fibre_angles(m, {{"head", "head_origin", "head_insertion", 1}}, Vec3::Zero(), "m.h5"),
               InputError);
}
