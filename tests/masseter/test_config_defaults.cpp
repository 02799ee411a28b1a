// SPDX-License-Identifier: GPL-3.0-or-later
// A default-constructed MasseterSpec or BiteSettings is what parsing the empty config gives: the
// defaults live in the structs' initialisers (the heads' in kSuperficialHead and kDeepHead), and
// no reader keeps a literal of its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mumodel/config.hpp"
#include "mumodel/masseter/bite.hpp"
#include "mumodel/masseter/geometry.hpp"

using namespace mumodel;
using namespace mumodel::masseter;

namespace {
void expect_same(const HeadSpec& a, const HeadSpec& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.origin, b.origin) << a.name;
  EXPECT_EQ(a.insertion, b.insertion) << a.name;
  EXPECT_EQ(a.width, b.width) << a.name;
  EXPECT_EQ(a.thickness, b.thickness) << a.name;
  EXPECT_EQ(a.lateral_offset, b.lateral_offset) << a.name;
  EXPECT_EQ(a.tilt_deg, b.tilt_deg) << a.name;
  EXPECT_EQ(a.angle_lateral_deg, b.angle_lateral_deg) << a.name;
  EXPECT_EQ(a.angle_medial_deg, b.angle_medial_deg) << a.name;
}
}  // namespace

TEST(MasseterConfigDefaults, MasseterSpecIsTheParsedDefault) {
  Config c = Config::empty();
  const MasseterSpec p = masseter_spec_from_config(c), d;
  c.finish();
  EXPECT_EQ(p.side, d.side);
  EXPECT_EQ(p.architecture, d.architecture);
  EXPECT_EQ(p.fibres, d.fibres);
  EXPECT_EQ(p.occlusal_slope_deg, d.occlusal_slope_deg);
  EXPECT_EQ(p.tendon_origin, d.tendon_origin);
  EXPECT_EQ(p.tendon_insertion, d.tendon_insertion);
  EXPECT_EQ(p.tendon_gamma, d.tendon_gamma);
  EXPECT_EQ(p.muscle_gamma, d.muscle_gamma);
  EXPECT_EQ(p.cell_size, d.cell_size);
  expect_same(p.heads[0], d.heads[0]);
  expect_same(p.heads[1], d.heads[1]);
  expect_same(d.heads[0], kSuperficialHead);
  expect_same(d.heads[1], kDeepHead);
  EXPECT_EQ(c.effective()["side"], json("left"));
  EXPECT_EQ(c.effective()["architecture"], json("crossed"));
  EXPECT_EQ(c.effective()["fibres"], json("laplace"));
  // The cross-sections total the paper's 626 mm^2; the occlusal plane through the dynjaw incisor
  // and molar points rises by atan(5.236 / 26.558).
  EXPECT_NEAR(total_cross_section(d) * 1e6, 626.0, 0.05);
  EXPECT_NEAR(d.occlusal_slope_deg, std::atan(5.236 / 26.558) * 180.0 / M_PI, 0.005);
}

TEST(MasseterConfigDefaults, BiteSettingsAreTheParsedDefaults) {
  Config c = Config::empty();
  const BiteSettings p = read_bite_settings(c), d;
  c.finish();
  EXPECT_EQ(p.bite_point, d.bite_point);
  EXPECT_EQ(p.bite_tolerance, d.bite_tolerance);
  EXPECT_EQ(p.reaction_sign, d.reaction_sign);
  ASSERT_FALSE(p.models.empty());
  EXPECT_EQ(p.model, p.models.front().name);
  EXPECT_EQ(c.effective()["reaction_sign"], json("on_muscle"));
  // The default support models are read as if the file held them: their keys are in the schema.
  std::vector<std::string> keys;
  for (const ParamSpec& s : c.schema()) keys.push_back(s.key);
  for (const char* k : {"support_models[].name", "support_models[].supports[].stiffness"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
}
