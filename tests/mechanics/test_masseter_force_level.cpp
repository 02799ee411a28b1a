// SPDX-License-Identifier: GPL-3.0-or-later
// Force level of the masseter study (its force-level calibration): each head of the crossed masseter, fixed
// at both ends and every unit tetanic, pulls on its insertion with S_max f_l(1) times its
// cross-section (Eqs. 4-5: fibres at rest on the ascending limb, lambda_opt = 1.12); the heads'
// cross-sections keep the dynjaw maximal forces' ratio (superficial 190.4 N, deep 81.6 N,
// JawModel.java after Peck et al.), and config/material.json's S_max gives those forces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "masseter_laplace.hpp"
#include "mech_support.hpp"
#include "mumodel/masseter/geometry.hpp"
#include "mumodel/mechanics/activation.hpp"

using namespace mech_test;

namespace {

Material study_material() {
  Config c = Config::from_file(std::string(MUMODEL_SOURCE) + "/pipelines/masseter/config/material.json");
  return read_material(c);
}

// Eq. 5 (with its minus sign, docs/parameters.md) on the ascending limb, written out here by hand.
double f_l_ascending(const Material& m, double lambda) {
  return std::exp(-std::pow(std::abs((lambda / m.lambda_opt - 1.0) / m.w_asc), m.v_asc));
}

}  // namespace

TEST(MasseterForceLevel, TetanicHeadsPullWithSmaxFlTimesTheirCrossSections) {
  const Material mat = study_material();
  Config gcfg(json{{"cell_size", 0.006}}, "test");  // the study's reduced size: 6 mm hexes
  const masseter::MasseterSpec spec = masseter::masseter_spec_from_config(gcfg, "right");
  const Mesh mesh = mumodel_test::masseter_mesh(spec);
  Boundary bc;
  for (const char* set : {"origin", "insertion"})
    for (int k = 0; k < 3; ++k) bc.dirichlet.push_back(fix(mesh, set, k));
  for (const auto& h : spec.heads) bc.reactions.push_back(reaction(mesh, h.name + "_insertion"));
  // Uniaxial tangent of the fibre at rest, passive 6 (c1 + c2) plus d/dlambda of Eq. 4's nominal
  // active stress S_max alpha f_l / lambda: with lambda_opt = 1 it would be 6 (c1 + c2) - alpha
  // S_max < 0 at this level (no unique isometric state); on the ascending limb f_l' keeps it > 0.
  const double alpha = 1.0, dl = 1e-6;
  const double active_tangent = alpha * mat.s_max *
                                (f_l_ascending(mat, 1 + dl) / (1 + dl) - f_l_ascending(mat, 1 - dl) / (1 - dl)) / (2 * dl);
  ASSERT_GT(6 * (mat.muscle.c1 + mat.muscle.c2) + active_tangent, 0.0);
  ASSERT_LT(6 * (mat.muscle.c1 + mat.muscle.c2) - alpha * mat.s_max, 0.0);
  const Activity act = ramp_activity(4, alpha);
  ActivationField field(mesh, nullptr, &act, false, 4.0, "", "");
  const RunOut r = solve(mesh, mat, bc, field, {0.25, 0.5, 0.75, 1.0});
  double f[2];
  for (int h = 0; h < 2; ++h) {
    const auto& hs = spec.heads[h];
    f[h] = last_force(r.h, hs.name + "_insertion").norm();
    const double expected = alpha * mat.s_max * f_l_ascending(mat, 1.0) * hs.width * hs.thickness;
    std::printf("%s: insertion force %.3f N at alpha %.1f, alpha S_max f_l(1) A = %.3f N\n", hs.name.c_str(), f[h],
                alpha, expected);
    // Fixed ends keep the fibres near their rest length; the aponeuroses stretch a little.
    EXPECT_NEAR(f[h], expected, 0.03 * expected) << hs.name;
  }
  EXPECT_NEAR(f[0] / f[1], 190.4 / 81.6, 0.03 * 190.4 / 81.6);
}

TEST(MasseterForceLevel, SmaxGivesTheDynjawMaximalForces) {
  const Material mat = study_material();
  Config gcfg = Config::empty();
  const masseter::MasseterSpec spec = masseter::masseter_spec_from_config(gcfg);
  const double expected[2] = {190.4, 81.6};
  const double fl = f_l_ascending(mat, 1.0);
  EXPECT_NEAR(fl, 0.9717, 1e-4);  // exp(-((1 / 1.12 - 1) / 0.35)^3) by hand
  for (int h = 0; h < 2; ++h)
    EXPECT_NEAR(mat.s_max * fl * spec.heads[h].width * spec.heads[h].thickness, expected[h], 0.005 * expected[h]);
}
