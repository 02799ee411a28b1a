// SPDX-License-Identifier: GPL-3.0-or-later
// The calibrated twitch span (Sect. 2.3.3): unit 50's peak twitch force 35 times unit 1's at Eq. 9's
// nominal sizes (8 and 53 fibres), checked against brute-force twitches and tetani; the times to
// peak (123 / 41 ms) by the sign of dA2/dt on either side; the rates linear between the two ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "helpers.hpp"
#include "mumodel/activity/model.hpp"
#include "mumodel/activity/settings.hpp"
#include "mumodel/activity/twitch_span.hpp"
#include "mumodel/artefact.hpp"
#include "mumodel/errors.hpp"

using namespace mumodel::activity;
using mumodel::json;

namespace {
// A2 from rest after one discharge at t = 0, sampled every `step` over [from, to].
std::vector<double> a2_samples(UnitIntegrator& integ, double s, double from, double to, double step) {
  std::vector<double> t;
  for (double x = from; x <= to + 1e-15; x += step) t.push_back(x);
  std::vector<State> y;
  integ.run(s, {0.0}, 0.0, State{}, t.back(), t, &y);
  std::vector<double> a2;
  for (const State& q : y) a2.push_back(q[kA2]);
  return a2;
}
// dA2/dt of the twitch at time t (the model's right-hand side at the integrated state).
double a2_rate(const UnitModel& m, UnitIntegrator& integ, double s, double t) {
  std::vector<State> y;
  integ.run(s, {0.0}, 0.0, State{}, t, {t}, &y);
  double dy[kNumStates];
  unit_rhs(m, s, false, y[0].data(), dy);
  return dy[kA2];
}
// The tetanic A2max by brute force: 3 s of pulses at 100 Hz from rest, maximum over the last period.
double brute_a2max(UnitIntegrator& integ, double s) {
  std::vector<double> pulses, t;
  for (int k = 0; k < 300; ++k) pulses.push_back(0.01 * k);
  for (int k = 0; k <= 400; ++k) t.push_back(2.99 + 0.01 * k / 400.0);
  std::vector<State> y;
  integ.run(s, pulses, 0.0, State{}, t.back(), t, &y);
  double mx = 0.0;
  for (const State& q : y) mx = std::max(mx, q[kA2]);
  return mx;
}
}  // namespace

// The span's kCa_on is the straight line between the two ends' coefficients, clamped outside.
TEST(ActivityTwitchSpan, KcaOnLiesOnTheLineBetweenTheEnds) {
  const SlowToFast sp{0.5, 4.0, 8.0};
  EXPECT_DOUBLE_EQ(sp.kca_on_scaling(0.5), 0.5);         // slowest: the reference times 0.5
  EXPECT_DOUBLE_EQ(sp.kca_on_scaling(4.0), 32.0);        // fastest: 8 times more than 4
  EXPECT_DOUBLE_EQ(sp.kca_on_scaling(2.25), 16.25);      // halfway: the mean of 0.5 and 32
  EXPECT_DOUBLE_EQ(sp.kca_on_scaling(0.25), 0.25);       // below the slowest: no extra factor
  EXPECT_DOUBLE_EQ(sp.kca_on_scaling(5.0), 5.0 + 28.0);  // above the fastest: the fast end's extra
  EXPECT_EQ(SlowToFast{}.kca_on_scaling(0.7), 0.7);
  // Through the model: the attachment permission rate at saturating calcium follows it.
  UnitModel m;
  m.bridges.span = sp;
  const double x[3] = {0.0, 0.0, 0.0};  // all in R_off: dD/dt = k_on
  double dx[3];
  const double v = 1e9;  // c / (c + Ca50) -> 1
  bridge_rhs(m, 2.25, v, x, dx);
  EXPECT_NEAR(dx[0], 16.25 * m.bridges.kCa_on, 1e-6 * 16.25 * m.bridges.kCa_on);
}

// The masseter default: times to peak kept and the force ratio met, each against an independent
// integration (fine samples of the twitch, the sign of dA2/dt, a brute-force tetanus).
TEST(ActivityTwitchSpan, MasseterRatioThirtyFiveWithTimesToPeakKept) {
  UnitModel model;
  const SolverParams solver;
  const TetanusParams tet;
  const TwitchParams tw;
  const TwitchTargets targets;  // 123 / 41 ms, 35 at 53 / 8
  const TwitchSpan c = calibrate_twitch_span(model, solver, tet, tw, targets);
  TwitchTargets uniform_targets = targets;
  uniform_targets.amplitudes = TwitchAmplitudes::uniform;
  const TwitchSpan u = calibrate_twitch_span(model, solver, tet, tw, uniform_targets);
  // Unit 1's rate set does not depend on the amplitude calibration.
  EXPECT_EQ(c.span.slow, u.span.slow);
  EXPECT_EQ(u.span.kca_on_fast, 1.0);
  EXPECT_GT(c.span.kca_on_fast, 1.0);

  model.bridges.span = c.span;
  UnitIntegrator integ(model, solver);
  const double ttp[2] = {targets.ttp_first, targets.ttp_last};
  const double s[2] = {c.span.slow, c.span.fast};
  double alpha[2];
  for (int e = 0; e < 2; ++e) {
    // A2 rises 0.1 ms before the target and falls 0.1 ms after it.
    EXPECT_GT(a2_rate(model, integ, s[e], ttp[e] - 1e-4), 0.0) << "end " << e;
    EXPECT_LT(a2_rate(model, integ, s[e], ttp[e] + 1e-4), 0.0) << "end " << e;
    // The largest of samples 10 us apart lies within a sample of the target.
    const double from = ttp[e] - 2e-3, step = 1e-5;
    const auto a2 = a2_samples(integ, s[e], from, ttp[e] + 2e-3, step);
    const auto it = std::max_element(a2.begin(), a2.end());
    EXPECT_NEAR(from + step * static_cast<double>(it - a2.begin()), ttp[e], 1.5 * step) << "end " << e;
    alpha[e] = *it / brute_a2max(integ, s[e]);
  }
  const double ratio = alpha[1] / alpha[0] * 53.0 / 8.0;
  EXPECT_NEAR(ratio / 35.0, 1.0, 1e-3);
  EXPECT_NEAR(c.force_ratio, 35.0, 35.0 * 1e-5);
  // Without the calibration the same times to peak give a ratio of about 16.
  EXPECT_NEAR(u.force_ratio, 16.2, 0.1);
  std::printf(
      "twitch span: s_1 %.6f, s_50 %.6f, kCa_on factor %.4f; peak alpha %.4f / %.4f (brute force %.4f / "
      "%.4f); "
      "force ratio %.4f (brute force %.4f; uniform %.3f); %d twitches\n",
      c.span.slow, c.span.fast, c.span.kca_on_fast, c.first.peak_alpha, c.last.peak_alpha, alpha[0], alpha[1],
      c.force_ratio, ratio, u.force_ratio, c.evaluations);
}

// Through the tool: the span is derived after parsing, recorded in parameters.derived and as the
// twitch keys, and a run of single discharges shows the 35x in alpha times size.
TEST(ActivityTwitchSpan, ToolRecordsTheDerivedSpan) {
  mumodel_test::TempDir dir("act-span");
  json d = json::array();
  for (int i = 0; i < 50; ++i) d.push_back(i == 0 || i == 49 ? json::array({0.0}) : json::array());
  json j = {{"protocol", {{"kind", "discharges"}, {"discharges", d}, {"duration", 0.4}}},
            {"output", {{"time_step", 1e-4}}}};
  const std::string out = dir / "a.h5";
  auto r = activity_test::run_config(activity_test::write_json(dir, "c.json", j), out);
  ASSERT_EQ(r.code, 0) << r.err;
  const json p =
      mumodel::ArtefactReader(out, mumodel::kActivityFormat, mumodel::kActivityVersion).parameters();
  const json& dt = p.at("derived").at("twitch");
  EXPECT_NEAR(dt.at("force_ratio").get<double>(), 35.0, 1e-3);
  EXPECT_DOUBLE_EQ(dt.at("scaling_last").get<double>(), p.at("twitch").at("scaling_last").get<double>());
  EXPECT_DOUBLE_EQ(dt.at("kca_on_factor_last").get<double>(),
                   p.at("twitch").at("kca_on_factor_last").get<double>());
  const auto a = mumodel::read_activity(out);
  EXPECT_NEAR(a.alpha.col(49).maxCoeff() / a.alpha.col(0).maxCoeff() * 53.0 / 8.0 / 35.0, 1.0, 2e-3);
  // Given back, the recorded span is used as is: the same alpha to the bit.
  json again = p;
  again.erase("derived");
  const std::string out2 = dir / "b.h5";
  r = activity_test::run_config(activity_test::write_json(dir, "again.json", again), out2);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ((mumodel::read_activity(out2).alpha - a.alpha).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_FALSE(mumodel::ArtefactReader(out2, mumodel::kActivityFormat, mumodel::kActivityVersion)
                   .parameters()
                   .contains("derived"));
}

TEST(ActivityTwitchSpan, RefusesAnUnreachableRatioAndAPartialSpan) {
  mumodel_test::TempDir dir("act-span-bad");
  const std::string out = dir / "a.h5";
  auto r = activity_test::run_config(
      activity_test::write_json(dir, "ratio.json", {{"twitch", {{"force_ratio", 1000.0}}}}), out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("twitch.force_ratio"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("tetanic plateau"), std::string::npos) << r.err;
  r = activity_test::run_config(
      activity_test::write_json(dir, "partial.json", {{"twitch", {{"scaling_first", 0.5}}}}), out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("twitch.scaling_last"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}
