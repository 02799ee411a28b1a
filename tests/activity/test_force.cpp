// SPDX-License-Identifier: GPL-3.0-or-later
// Static pool force and the "half the units at 20 % force" gain: a hand-solved linear pool, the geometric
// limit (one rate for all), periodic-orbit means and the masseter default against long trains.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "helpers.hpp"
#include "mumodel/activity/force.hpp"
#include "mumodel/activity/settings.hpp"
#include "mumodel/errors.hpp"

using namespace mumodel::activity;
using mumodel::json;

namespace {
// A2 over `periods` whole periods of a train at `rate` that started from rest at least `warm`
// seconds before them: the mean of `per_period` equally spaced samples per period, and the maximum.
OrbitA2 long_train(UnitIntegrator& integ, double scaling, double rate, double warm, int periods,
                   int per_period) {
  const long first = static_cast<long>(std::ceil(warm * rate));
  const double t_end = static_cast<double>(first + periods) / rate;
  const std::vector<double> pulses = periodic_discharges(rate, 0.0, t_end);
  std::vector<double> times;
  for (int k = 0; k < periods * per_period; ++k)
    times.push_back((static_cast<double>(first) + static_cast<double>(k) / per_period) / rate);
  std::vector<State> y;
  integ.run(scaling, pulses, 0.0, State{}, times.back(), times, &y);
  OrbitA2 out;
  for (const State& st : y) {
    out.mean += st[kA2] / static_cast<double>(y.size());
    out.max = std::max(out.max, st[kA2]);
  }
  return out;
}

Settings settings_of(const json& j) {
  mumodel::Config cfg(j, "test");
  Settings s = read_settings(cfg);
  cfg.finish();
  return s;
}

// Sum of Eq. 9's sizes of units 1..k for n units from 8 with ratio r: 8 (q^k - 1) / (q - 1), q = r^(1/(n-1)).
double size_sum(int k, int n, double r) {
  const double q = std::pow(r, 1.0 / (n - 1));
  return 8.0 * (std::pow(q, k) - 1.0) / (q - 1.0);
}
}  // namespace

// abar(f) = f / 100 makes F(E) = sum size_i f_i / 100, so the gain solves a linear equation. Units
// 1-2 of 4 (sizes 1, 2; thresholds 0.1, 0.2) are recruited at E = sqrt(0.2 * 0.3); 20 % of the
// peak force 10 * 30 / 100 = 3 is 0.6 = (30 + 2 (g (E - 0.2) + 7)) / 100 with unit 1 capped at
// 30 Hz, so g = 8 / (E - 0.2) (unit 1 at g (E - 0.1) + 7 > 30 Hz: capped indeed).
TEST(ActivityForce, GainSolvesAHandComputedLinearPool) {
  const ForcePool p{
      {1, 2, 3, 4}, {0.1, 0.2, 0.3, 0.4}, {30, 30, 30, 30}, 7.0, [](int, double f) { return f / 100.0; }};
  EXPECT_DOUBLE_EQ(peak_force(p), 3.0);
  EXPECT_DOUBLE_EQ(tetanic_force(p), 10.0);
  int achieved = 0;
  const double E = drive_recruiting(p.thresholds, 2, &achieved);
  EXPECT_EQ(achieved, 2);
  EXPECT_NEAR(E, std::sqrt(0.06), 1e-15);
  const double g = gain_for_force(p, E, 0.6, 3.0);
  EXPECT_NEAR(g, 8.0 / (E - 0.2), 1e-9);
  EXPECT_GT(g * (E - 0.1) + 7.0, 30.0);
  EXPECT_NEAR(pool_force(p, g, E), 0.6, 1e-12);
  EXPECT_NEAR(drive_at_force(p, g, 0.6), E, 1e-12);
  // Every recruited unit at f^m gives (7 + 14) / 100 = 0.07 of the peak force, every one at its
  // peak rate (30 + 60) / 100 = 0.3: targets outside are refused with that range.
  for (double target : {0.05, 0.5}) {
    try {
      gain_for_force(p, E, target * 3.0, 3.0);
      ADD_FAILURE() << "target " << target << " was accepted";
    } catch (const mumodel::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("gives 0.07 to 0.3"), std::string::npos) << e.what();
    }
  }
  // Above every threshold but short of the force, the drive search says so with a value above 1.
  EXPECT_GT(drive_at_force(p, g, 3.5), 1.0);
}

// The drive that recruits k units sits at the geometric mean of the thresholds around it; tied
// thresholds cannot be separated (nearest count, fewer first), and above the last the next
// "threshold" is 1, the top of the drive range.
TEST(ActivityForce, DriveRecruitingTiesAndTheTop) {
  const std::vector<double> r = {0.2, 0.2, 0.2, 0.4, 0.5, 0.5, 0.7};
  int achieved = 0;
  EXPECT_NEAR(drive_recruiting(r, 2, &achieved), std::sqrt(0.2 * 0.4), 1e-15);
  EXPECT_EQ(achieved, 3);
  EXPECT_NEAR(drive_recruiting(r, 5, &achieved), std::sqrt(0.4 * 0.5), 1e-15);
  EXPECT_EQ(achieved, 4);
  EXPECT_NEAR(drive_recruiting(r, 7, &achieved), std::sqrt(0.7), 1e-15);
  EXPECT_EQ(achieved, 7);
  EXPECT_THROW(drive_recruiting(r, 8), mumodel::InputError);
}

// With one rate for every unit (f^m = f^p) and one rate scaling, every recruited unit makes the
// same abar, so F(E) / F_peak is the recruited share of the fibres: hand-computed from Eq. 9.
TEST(ActivityForce, OneRateForAllUnitsGivesTheGeometricShare) {
  const int n = 50;
  const double r = 53.0 / 8.0;
  const Settings s =
      settings_of({{"recruitment",
                    {{"min_rate", 30.0},
                     {"peak_rate_first", 30.0},
                     {"peak_rate_last", 30.0},
                     {"gain", 100.0},
                     {"cv", 0.0}}},
                   {"twitch", {{"amplitudes", "uniform"}, {"scaling_first", 1.0}, {"scaling_last", 1.0}}}});
  ASSERT_TRUE(s.force.computed);
  EXPECT_NEAR(s.force.calibration_drive_share, size_sum(34, n, r) / size_sum(n, n, r), 1e-12);
  // 20 % of the fibres: the first j units with S_j / S_n >= 0.2, reached just above R_j.
  int j = 1;
  while (size_sum(j, n, r) / size_sum(n, n, r) < 0.2) ++j;
  EXPECT_EQ(s.force.recruited, j);
  EXPECT_NEAR(s.force.drive, s.thresholds[j - 1], 1e-12);
  EXPECT_GT(s.force.drive, s.thresholds[j - 1]);
  // One steady rate below the tetanic one: the reference force is a fixed share of the tetanic.
  EXPECT_GT(s.force.reference_share, 0.3);
  EXPECT_LT(s.force.reference_share, 0.9);
}

// The periodic-orbit mean and maximum against long trains from rest, at rates where the sample
// times period * i / samples round past the period (35.5 Hz with 200 samples did).
TEST(ActivityForce, PeriodicOrbitMatchesLongTrains) {
  UnitModel m;
  SolverParams sp;
  UnitIntegrator integ(m, sp), affine(m, sp, kAffineCopies);
  for (double rate : {7.0, 35.5, 64.0}) {
    TetanusParams tp;
    tp.rate = rate;
    const State orbit = membrane_orbit(integ, tp);
    for (double s : {0.486, 2.06}) {
      const OrbitA2 fast = periodic_a2(affine, rate, orbit, s, tp.samples);
      const OrbitA2 brute = long_train(integ, s, rate, 4.0, 2, 400);
      EXPECT_NEAR(fast.mean / brute.mean, 1.0, 2e-4) << rate << " Hz, scaling " << s;
      EXPECT_NEAR(fast.max / brute.max, 1.0, 2e-4) << rate << " Hz, scaling " << s;
    }
  }
}

// An output time after the end of a run would leave a row missing: refused.
TEST(ActivityForce, IntegratorRefusesOutputTimesAfterTheEnd) {
  UnitModel m;
  UnitIntegrator integ(m, SolverParams{});
  std::vector<State> y;
  EXPECT_THROW(integ.run(1.0, {0.0}, 0.0, State{}, 0.01, {0.0, 0.01, std::nextafter(0.01, 1.0)}, &y),
               mumodel::RuntimeError);
}

// The masseter default (50 units, 34 at E = 0.375): at the calibrated gain, the drive that
// recruits 25 units makes 20 % of the pool's peak-rate force, counted from long trains of every
// unit at its Eq. 14 rate; the reported force at E = 0.375 agrees as well.
TEST(ActivityForce, MasseterHalfTheUnitsAtTwentyPercentAgainstLongTrains) {
  const Settings s = settings_of(json::object());
  ASSERT_TRUE(s.force.computed);
  ASSERT_TRUE(s.gain_derived);
  const int n = s.n_units;
  ASSERT_EQ(n, 50);
  EXPECT_EQ(s.force.recruited, 25);
  EXPECT_EQ(count_recruited(s.thresholds, 0.375), 34);
  const double E = drive_recruiting(s.thresholds, 25);
  EXPECT_NEAR(s.force.drive, E, 1e-9);

  // abar_i(f) by brute force for the three sets of rates, units split over two threads.
  const double g = s.pool.gain, fm = s.pool.min_rate;
  auto rate_at = [&](int i, double e) {
    return e > s.thresholds[i] ? std::min(g * (e - s.thresholds[i]) + fm, s.peak_rates[i]) : 0.0;
  };
  std::vector<double> peak(n), at_e(n), at_cal(n);
  auto work = [&](int from) {
    UnitIntegrator integ(s.model, s.solver), affine(s.model, s.solver, kAffineCopies);
    const State orbit = membrane_orbit(integ, s.tetanus);
    for (int i = from; i < n; i += 2) {
      const double a2max = tetanic_a2max(affine, s.tetanus, orbit, s.scaling[i]);
      auto abar = [&](double f) {
        return f > 0 ? long_train(integ, s.scaling[i], f, 1.5, 1, 200).mean / a2max : 0.0;
      };
      peak[i] = abar(s.peak_rates[i]);
      at_e[i] = abar(rate_at(i, E));
      at_cal[i] = abar(rate_at(i, 0.375));
    }
  };
  std::thread other(work, 1);
  work(0);
  other.join();
  double f_peak = 0, f_e = 0, f_cal = 0, f_tet = 0;
  for (int i = 0; i < n; ++i) {
    f_peak += s.sizes[i] * peak[i];
    f_e += s.sizes[i] * at_e[i];
    f_cal += s.sizes[i] * at_cal[i];
    f_tet += s.sizes[i];
  }
  EXPECT_NEAR(f_e / f_peak, 0.2, 1e-3);
  EXPECT_NEAR(f_peak / f_tet, s.force.reference_share, 1e-3);
  EXPECT_NEAR(f_cal / f_peak, s.force.calibration_drive_share, 1e-3);
  std::printf(
      "masseter force calibration: g_e %.2f Hz; long trains: F(E=%.4f, 25 units) / F_peak = %.5f, "
      "F(0.375, 34 units) / F_peak = %.4f (reported %.4f), F_peak / F_tetanic = %.4f (reported %.4f)\n",
      g, E, f_e / f_peak, f_cal / f_peak, s.force.calibration_drive_share, f_peak / f_tet,
      s.force.reference_share);
}

// The table's nodes are shared out to worker threads; the calibrated gain is the same to the bit.
TEST(ActivityForce, GainDoesNotDependOnThreads) {
  const Settings one = settings_of({{"threads", 1}}), two = settings_of({{"threads", 2}});
  EXPECT_EQ(one.pool.gain, two.pool.gain);
  EXPECT_EQ(one.force.calibration_drive_share, two.force.calibration_drive_share);
}

// The old behaviour stays selectable: full-drive gives Fuglevand's g_e = (f^p_n - f^m) / (1 - R_n)
// and computes no force figures.
TEST(ActivityForce, FullDriveRuleStaysSelectable) {
  const Settings s = settings_of({{"recruitment", {{"gain_from", "full-drive"}}}});
  EXPECT_FALSE(s.force.computed);
  EXPECT_TRUE(s.gain_derived);
  EXPECT_NEAR(s.pool.gain, (64.0 - 7.0) / (1.0 - s.thresholds.back()), 1e-12);
  // A protocol without a drive uses no gain, so none is derived.
  const Settings c = settings_of(
      {{"protocol", {{"kind", "fixed-rates"}, {"rates", json::array({10, 10, 10})}, {"duration", 0.1}}},
       {"pool", {{"units", 3}}}});
  EXPECT_FALSE(c.force.computed);
  EXPECT_FALSE(c.gain_derived);
}

// The tool records the calibrated gain, says what it achieved, and refuses an unreachable target.
TEST(ActivityForce, ToolRecordsTheGainAndReportsTheForce) {
  auto r = mumodel_test::run(activity_test::tool() + " --print-defaults");
  ASSERT_EQ(r.code, 0) << r.err;
  const json d = json::parse(r.out);
  EXPECT_EQ(d["recruitment"]["gain_from"], "force");
  EXPECT_DOUBLE_EQ(d["recruitment"]["calibration_force_fraction"].get<double>(), 0.2);
  EXPECT_EQ(d["recruitment"]["calibration_force_recruited"], 25);
  EXPECT_DOUBLE_EQ(d["recruitment"]["gain"].get<double>(), settings_of(json::object()).pool.gain);
  EXPECT_NE(r.err.find("where 25 of 50 units are recruited"), std::string::npos) << r.err;

  mumodel_test::TempDir dir("act-force");
  // Every unit at alpha = 1 as the maximum: the 25 smallest units hold 27.6 % of the fibres
  // (Eq. 9's 8 -> 53), so at alpha <= 1 they cannot make 30 % of it, whatever their twitches.
  const std::string cfg = activity_test::write_json(
      dir, "c.json",
      {{"recruitment", {{"calibration_force_reference", "tetanic"}, {"calibration_force_fraction", 0.3}}}});
  r = activity_test::run_config(cfg, dir / "a.h5");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("recruitment.calibration_force_fraction"), std::string::npos) << r.err;
  EXPECT_FALSE(mumodel_test::exists(dir / "a.h5"));
}
