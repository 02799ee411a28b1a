// SPDX-License-Identifier: GPL-3.0-or-later
// The jaw's force-equivalent dynjaw material (pipelines/masseter/config/jaw/material-dynjaw-scaled.json):
// every muscle stress coefficient of a head scaled by the factor its S_max is scaled by, so the
// uniaxial fibre tangent (passive Mooney-Rivlin and fibre terms, Eqs. 2-3, plus the nominal active
// stress of Eqs. 4-5, written out here by hand) is, to the files' rounding (1e-5), the default's times that
// factor at every stretch and activation: the band of stretches where it is negative, and the activation
// where it first appears, are the default material's. The per-head S_max alone (material-dynjaw.json) moves
// that onset to a lower activation.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "mumodel/config.hpp"
#include "mumodel/mechanics/material.hpp"

using namespace mumodel;
using namespace mumodel::mechanics;

namespace {

std::vector<std::pair<std::string, Material>> muscles(const std::string& file) {
  const std::string path = std::string(MUMODEL_SOURCE) + "/pipelines/masseter/config/jaw/" + file;
  std::ifstream in(path);
  const json j = json::parse(in);
  std::vector<std::pair<std::string, Material>> out;
  for (json e : j.at("materials")) {
    if (e.at("law") != "muscle") continue;
    const std::string set = e.at("sets").at(0);
    e.erase("sets"), e.erase("law");
    Config c(e, path);
    out.emplace_back(set, read_material(c));
  }
  return out;
}

// Nominal uniaxial fibre stress of the incompressible muscle (gamma 1) at fibre stretch l:
// 2 c1 (l - l^-2) + 2 c2 (1 - l^-3) + dW_f/dl + alpha S_max f_l(l) / l.
double nominal(const Material& m, double l, double alpha) {
  const TissueParams& t = m.muscle;
  double p = 2 * t.c1 * (l - 1 / (l * l)) + 2 * t.c2 * (1 - 1 / (l * l * l));
  if (l > 1)
    p += 2 * l * (t.c3 * t.c4 * std::pow(l * l - 1, t.c4 - 1) + t.c5 * t.c6 * std::pow(l * l - 1, t.c6 - 1));
  const double x = l / m.lambda_opt - 1;
  const double fl =
      x < 0 ? std::exp(-std::pow(-x / m.w_asc, m.v_asc)) : std::exp(-std::pow(x / m.w_dsc, m.v_dsc));
  return p + alpha * m.s_max * fl / l;
}
double tangent(const Material& m, double l, double alpha) {
  const double h = 1e-6;
  return (nominal(m, l + h, alpha) - nominal(m, l - h, alpha)) / (2 * h);
}
// The smallest activation (0.01 steps) at which the tangent is negative somewhere in [0.9, 1.3].
double onset(const Material& m) {
  for (int a = 0; a <= 100; ++a)
    for (int i = 0; i <= 40; ++i)
      if (tangent(m, 0.9 + 0.01 * i, 0.01 * a) < 0) return 0.01 * a;
  return 2.0;
}

}  // namespace

TEST(JawForceLevel, ScaledDynjawMaterialKeepsTheDefaultsStabilityBand) {
  const auto base = muscles("material.json");
  ASSERT_EQ(base.size(), 1u);
  const Material& d = base[0].second;
  const auto scaled = muscles("material-dynjaw-scaled.json");
  const auto plain = muscles("material-dynjaw.json");
  ASSERT_EQ(scaled.size(), 4u);
  ASSERT_EQ(plain.size(), 4u);
  for (size_t h = 0; h < 4; ++h) {
    const Material& s = scaled[h].second;
    EXPECT_EQ(s.s_max, plain[h].second.s_max) << scaled[h].first;  // the same per-head S_max
    const double k = s.s_max / d.s_max;
    EXPECT_GT(k, 2.0) << scaled[h].first;
    for (double l : {0.9, 1.0, 1.1, 1.2, 1.4})
      for (double alpha : {0.0, 0.3, 1.0})
        EXPECT_NEAR(tangent(s, l, alpha), k * tangent(d, l, alpha),
                    1e-5 * k * std::abs(tangent(d, l, alpha)) + 1e-3)
            << scaled[h].first << " at stretch " << l << ", alpha " << alpha;
    EXPECT_NEAR(s.penalty / s.s_max, d.penalty / d.s_max, 1e-5 * d.penalty / d.s_max) << scaled[h].first;
    EXPECT_NEAR(onset(s), onset(d), 1e-9) << scaled[h].first;
    EXPECT_LT(onset(plain[h].second), 0.5 * onset(d)) << plain[h].first;
  }
  EXPECT_GT(onset(d), 0.3);  // the default: the fibres at rest are stable at the study's activations
}
