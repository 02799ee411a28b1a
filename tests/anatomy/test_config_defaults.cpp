// SPDX-License-Identifier: GPL-3.0-or-later
// A default-constructed innervate or homogenise settings struct is what parsing the empty config
// gives (the Eq. 9 ratios ir_1 and ir_tot are derived: recorded after parsing).
#include <gtest/gtest.h>

#include "mumodel/anatomy/homogenise.hpp"
#include "mumodel/anatomy/innervate.hpp"
#include "mumodel/config.hpp"

using namespace mumodel;
using namespace mumodel::anatomy;

TEST(AnatomyConfigDefaults, InnervateSettingsAreTheParsedDefaults) {
  Config c = Config::empty();
  const InnervateSettings p = read_innervate_settings(c), d;
  c.finish();
  EXPECT_EQ(p.pool.n_units, d.pool.n_units);
  EXPECT_EQ(p.R, d.R);
  EXPECT_EQ(p.D, d.D);
  EXPECT_EQ(p.delta_R, d.delta_R);
  EXPECT_EQ(p.delta_D, d.delta_D);
  EXPECT_EQ(p.W, d.W);
  EXPECT_EQ(p.anchor.has_value(), d.anchor.has_value());
  EXPECT_TRUE(p.explicit_ratios.empty());
  // Sect. 2.3.1: 50 units, radii of a quarter of the 40 mm muscle.
  EXPECT_EQ(d.pool.n_units, 50);
  EXPECT_DOUBLE_EQ(d.R, 0.25 * 0.04);
}

TEST(AnatomyConfigDefaults, HomogeniseSettingsAreTheParsedDefaults) {
  Config c = Config::empty();
  const HomogeniseSettings p = read_homogenise_settings(c), d;
  c.finish();
  EXPECT_EQ(p.quadrature, d.quadrature);
  EXPECT_EQ(p.fill_empty, d.fill_empty);
  EXPECT_EQ(p.arc_distance, d.arc_distance);
  EXPECT_EQ(p.threads, d.threads);
  EXPECT_EQ(c.effective()["points"], json("quadrature"));
}
