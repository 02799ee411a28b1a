// SPDX-License-Identifier: GPL-3.0-or-later
// Twitches and tetanus through the whole tool: time-to-peak within 2 % of the calibrated targets
// (123 ms unit 1, 41 ms unit 50), alpha in [0, 1], and a fused high-rate train mapped to 1 within 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"

using mumodel::json;

namespace {
double peak_time(const mumodel::Activity& a, int unit0, double discharge) {
  Eigen::Index best = 0;
  for (Eigen::Index t = 0; t < a.alpha.rows(); ++t)
    if (a.alpha(t, unit0) > a.alpha(best, unit0)) best = t;
  return a.time[best] - discharge;
}
json single_discharges(int n, double at, double duration) {
  json d = json::array();
  for (int i = 0; i < n; ++i) d.push_back(i == 0 || i == n - 1 ? json::array({at}) : json::array());
  return {{"kind", "discharges"}, {"discharges", d}, {"duration", duration}};
}
}  // namespace

TEST(ActivityTwitch, DefaultCalibrationHitsTimeToPeakTargets) {
  mumodel_test::TempDir dir("act-twitch");
  json j = {{"protocol", single_discharges(50, 0.01, 0.5)}, {"output", {{"time_step", 1e-4}}}};
  const std::string out = dir / "a.h5";
  auto r = activity_test::run_config(activity_test::write_json(dir, "c.json", j), out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto a = mumodel::read_activity(out);
  const double slow = peak_time(a, 0, 0.01), fast = peak_time(a, 49, 0.01);
  EXPECT_NEAR(slow, 0.123, 0.02 * 0.123);
  EXPECT_NEAR(fast, 0.041, 0.02 * 0.041);
  EXPECT_GE(a.alpha.minCoeff(), 0.0);
  EXPECT_LE(a.alpha.maxCoeff(), 1.0);
  // A twitch is a fraction of the tetanus (twitch-to-tetanus ratio well below 1).
  EXPECT_LT(a.alpha.col(0).maxCoeff(), 0.5);
  EXPECT_GT(a.alpha.col(0).maxCoeff(), 0.02);
  std::printf("twitch time-to-peak: unit 1 %.2f ms (target 123), unit 50 %.2f ms (target 41); peak alpha %.3f, %.3f\n",
              1e3 * slow, 1e3 * fast, a.alpha.col(0).maxCoeff(), a.alpha.col(49).maxCoeff());
}

TEST(ActivityTwitch, CalibrateWritesScalingsForOtherTargets) {
  mumodel_test::TempDir dir("act-cal");
  // Three units, two recruited at the force calibration: with the calibrated twitch amplitudes
  // they make 22 to 33 % of the pool's peak-rate force, so the target is put inside (25 %).
  json j = {{"pool", {{"units", 3}}},
            {"recruitment", {{"calibration_force_fraction", 0.25}}},
            {"twitch", {{"time_to_peak_first", 0.1}, {"time_to_peak_last", 0.06}}}};
  const std::string cal = dir / "cal.json";
  auto r = mumodel_test::run(activity_test::tool() + " calibrate -q --config " +
                             activity_test::write_json(dir, "c.json", j) + " -o " + cal);
  ASSERT_EQ(r.code, 0) << r.err;
  json c = json::parse(mumodel_test::slurp(cal));
  ASSERT_EQ(c["twitch"]["rate_scaling"].size(), 3u);
  // The force-calibrated gain belongs to the old scalings: the calibrated config derives it anew.
  EXPECT_FALSE(c["recruitment"].contains("gain"));
  EXPECT_EQ(c["recruitment"]["gain_from"], "force");
  // Run the calibrated config with one discharge per unit: peaks at 100, 80 and 60 ms.
  json d = json::array({json::array({0.0}), json::array({0.0}), json::array({0.0})});
  c["protocol"] = {{"kind", "discharges"}, {"discharges", d}, {"duration", 0.4}};
  c["output"]["time_step"] = 1e-4;
  const std::string out = dir / "a.h5";
  r = activity_test::run_config(activity_test::write_json(dir, "run.json", c), out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto a = mumodel::read_activity(out);
  const double want[3] = {0.1, 0.08, 0.06};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(peak_time(a, i, 0.0), want[i], 0.02 * want[i]) << "unit " << i + 1;
}

TEST(ActivityTwitch, TetanicTrainFusesToOne) {
  mumodel_test::TempDir dir("act-tet");
  // Unit 1 (slowest) and unit 50 (fastest) at the normalisation rate (100 Hz) for 3 s.
  json d = json::array();
  for (int i = 0; i < 50; ++i) {
    json t = json::array();
    if (i == 0 || i == 49)
      for (int k = 0; k < 300; ++k) t.push_back(0.01 * k);
    d.push_back(t);
  }
  json j = {{"protocol", {{"kind", "discharges"}, {"discharges", d}, {"duration", 3.0}}},
            {"output", {{"time_step", 2e-4}}}};
  const std::string out = dir / "a.h5";
  auto r = activity_test::run_config(activity_test::write_json(dir, "c.json", j), out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto a = mumodel::read_activity(out);
  for (int u : {0, 49}) {
    double hi = 0.0, lo = 1.0;
    for (Eigen::Index t = 0; t < a.alpha.rows(); ++t)
      if (a.time[t] >= 2.9) {
        hi = std::max(hi, a.alpha(t, u));
        lo = std::min(lo, a.alpha(t, u));
      }
    EXPECT_NEAR(hi, 1.0, 0.01) << "unit " << u + 1;
    EXPECT_LT(hi - lo, 0.05) << "unit " << u + 1 << " is not fused";
    EXPECT_LE(a.alpha.col(u).maxCoeff(), 1.0);
  }
}
