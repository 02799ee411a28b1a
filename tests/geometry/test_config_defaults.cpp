// SPDX-License-Identifier: GPL-3.0-or-later
// A default-constructed FibreTrackOptions is what parsing the empty fibre-track config gives.
#include <gtest/gtest.h>

#include "mumodel/config.hpp"
#include "mumodel/geometry/fibre_track.hpp"

using namespace mumodel;
using namespace mumodel::geometry;

TEST(GeometryConfigDefaults, FibreTrackOptionsAreTheParsedDefaults) {
  Config c = Config::empty();
  const FibreTrackOptions p = fibre_track_options_from_config(c, 1), d;
  c.finish();
  EXPECT_EQ(p.trace.method, d.trace.method);
  EXPECT_EQ(p.trace.step, d.trace.step);
  EXPECT_EQ(p.trace.max_steps, d.trace.max_steps);
  EXPECT_EQ(p.trace.end_at_boundary, d.trace.end_at_boundary);
  EXPECT_EQ(p.seeds.random, d.seeds.random);
  EXPECT_EQ(p.seeds.spacing, d.seeds.spacing);
  EXPECT_EQ(p.seeds.lattice_offset, d.seeds.lattice_offset);
  EXPECT_EQ(p.seeds.count, d.seeds.count);
  EXPECT_EQ(p.seeds.muscle_only, d.seeds.muscle_only);
  EXPECT_EQ(p.seeds.muscle_threshold, d.seeds.muscle_threshold);
  EXPECT_EQ(p.seeds.axis.has_value(), d.seeds.axis.has_value());
  EXPECT_EQ(p.seeds.centre.has_value(), d.seeds.centre.has_value());
  EXPECT_EQ(p.seeds.seed, d.seeds.seed);
  EXPECT_EQ(p.stop_outside_muscle, d.stop_outside_muscle);
  EXPECT_TRUE(p.planes.empty());
  EXPECT_EQ(c.effective()["method"], json("rk4"));
  EXPECT_EQ(c.effective()["seeding"], json("lattice"));
}
