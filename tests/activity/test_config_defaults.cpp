// SPDX-License-Identifier: GPL-3.0-or-later
// A default-constructed Settings holds what parsing the empty config gives for every value that
// is not derived (the sizes, thresholds, peak rates, gain and scalings are, after parsing).
#include <gtest/gtest.h>

#include "mumodel/activity/settings.hpp"
#include "mumodel/config.hpp"

using namespace mumodel::activity;

TEST(ActivityConfigDefaults, SettingsAreTheParsedDefaults) {
  // full-drive: the gain without the force calibration's table (a derived value either way).
  mumodel::Config cfg(mumodel::json::parse(R"({"recruitment": {"gain_from": "full-drive"}})"), "test");
  const Settings p = read_settings(cfg), d;
  cfg.finish();
  EXPECT_EQ(p.pool.min_rate, d.pool.min_rate);
  EXPECT_EQ(p.pool.cv, d.pool.cv);
  EXPECT_EQ(p.pool.z_clip, d.pool.z_clip);
  EXPECT_EQ(p.force_calibration.fraction, d.force_calibration.fraction);
  EXPECT_EQ(p.force_calibration.reference, d.force_calibration.reference);
  EXPECT_EQ(p.force_calibration.table.rate_nodes, d.force_calibration.table.rate_nodes);
  EXPECT_EQ(p.force_calibration.table.scaling_nodes, d.force_calibration.table.scaling_nodes);
  const MembraneParams& m = p.model.membrane;
  EXPECT_EQ(m.k, d.model.membrane.k);
  EXPECT_EQ(m.a, d.model.membrane.a);
  EXPECT_EQ(m.eps0, d.model.membrane.eps0);
  EXPECT_EQ(m.mu1, d.model.membrane.mu1);
  EXPECT_EQ(m.mu2, d.model.membrane.mu2);
  EXPECT_EQ(m.time_unit, d.model.membrane.time_unit);
  EXPECT_EQ(p.model.stimulus.amplitude, d.model.stimulus.amplitude);
  EXPECT_EQ(p.model.stimulus.duration, d.model.stimulus.duration);
  const CrossBridgeParams& b = p.model.bridges;
  for (auto [got, want] : {std::pair{b.k0_on, d.model.bridges.k0_on},
                           {b.k0_off, d.model.bridges.k0_off},
                           {b.kCa_on, d.model.bridges.kCa_on},
                           {b.kCa_off, d.model.bridges.kCa_off},
                           {b.f, d.model.bridges.f},
                           {b.f_back, d.model.bridges.f_back},
                           {b.h, d.model.bridges.h},
                           {b.h_back, d.model.bridges.h_back},
                           {b.g, d.model.bridges.g},
                           {b.g_back, d.model.bridges.g_back},
                           {b.r0, d.model.bridges.r0},
                           {b.ca50, d.model.bridges.ca50}})
    EXPECT_EQ(got, want);
  EXPECT_EQ(p.solver.rtol, d.solver.rtol);
  EXPECT_EQ(p.solver.atol, d.solver.atol);
  EXPECT_EQ(p.solver.linear_solver, d.solver.linear_solver);
  EXPECT_EQ(p.solver.max_steps, d.solver.max_steps);
  EXPECT_EQ(p.solver.max_step, d.solver.max_step);
  EXPECT_EQ(p.tetanus.rate, d.tetanus.rate);
  EXPECT_EQ(p.tetanus.max_periods, d.tetanus.max_periods);
  EXPECT_EQ(p.tetanus.tolerance, d.tetanus.tolerance);
  EXPECT_EQ(p.tetanus.samples, d.tetanus.samples);
  EXPECT_EQ(p.twitch.window, d.twitch.window);
  EXPECT_EQ(p.twitch.sample_step, d.twitch.sample_step);
  EXPECT_EQ(p.ttp_first, d.ttp_first);
  EXPECT_EQ(p.ttp_last, d.ttp_last);
  EXPECT_EQ(p.output_step, d.output_step);
  EXPECT_EQ(p.threads, d.threads);
  EXPECT_EQ(p.checkpoint_every, d.checkpoint_every);
  EXPECT_EQ(p.protocol.kind, d.protocol.kind);
  // The discharge variability Fuglevand 1993 gives (docs/tools/mu-activity.md), not a periodic pool.
  EXPECT_EQ(d.pool.cv, 0.2);
}
