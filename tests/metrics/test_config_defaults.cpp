// SPDX-License-Identifier: GPL-3.0-or-later
// A default-constructed TerritorySettings is what parsing the empty `metrics territory` config
// gives: the defaults live in the struct's initialisers, and the reader keeps no literal of its own.
#include <gtest/gtest.h>

#include "mumodel/config.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/metrics/territory.hpp"

using namespace mumodel;
using namespace mumodel::metrics;

TEST(MetricsConfigDefaults, TerritorySettingsAreTheParsedDefaults) {
  Config c = Config::empty();
  const TerritorySettings p = read_territory_settings(c), d;
  c.finish();
  EXPECT_EQ(p.window, d.window);
  EXPECT_EQ(p.windows, d.windows);
  EXPECT_EQ(p.count_active_only, d.count_active_only);
  EXPECT_EQ(p.per_fibre, d.per_fibre);
  EXPECT_EQ(p.area.has_value(), d.area.has_value());
  EXPECT_EQ(p.normal.has_value(), d.normal.has_value());
  EXPECT_EQ(p.centre_of_mass.has_value(), d.centre_of_mass.has_value());
  EXPECT_EQ(p.active_threshold, d.active_threshold);
  EXPECT_EQ(p.activity_time.has_value(), d.activity_time.has_value());
  EXPECT_EQ(c.effective()["muni_count"], json("all"));
  // The paper's five MUNI windows.
  EXPECT_EQ(d.windows, 5);
}

TEST(MetricsConfigDefaults, MuniCountIsAChoice) {
  Config c(json{{"muni_count", "active"}}, "t.json");
  EXPECT_TRUE(read_territory_settings(c).count_active_only);
  Config bad(json{{"muni_count", "some"}}, "t.json");
  try {
    read_territory_settings(bad);
    FAIL() << "accepted muni_count \"some\"";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'muni_count': expected one of \"all\", \"active\""),
              std::string::npos)
        << e.what();
  }
}
