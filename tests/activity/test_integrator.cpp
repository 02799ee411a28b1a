// SPDX-License-Identifier: GPL-3.0-or-later
// CVODE against a fine fixed-step classical RK4 reference (written here) on one unit for 200 ms,
// and the invariants of a CVODE trajectory: cross-bridge states and R_off in [0, 1].
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mumodel/activity/integrator.hpp"
#include "mumodel/activity/twitch.hpp"

using namespace mumodel::activity;

namespace {
// RK4 with a step that divides every pulse edge, so the discharge current switches exactly on steps.
std::vector<State> rk4(const UnitModel& m, double s, const std::vector<double>& pulses, double dt, double t_end,
                       double sample_every) {
  const long n = std::lround(t_end / dt), every = std::lround(sample_every / dt);
  const long pulse_steps = std::lround(m.stimulus.duration / dt);
  std::vector<long> starts;
  for (double p : pulses) starts.push_back(std::lround(p / dt));
  State y{};
  std::vector<State> out{y};
  for (long k = 0; k < n; ++k) {
    bool on = false;
    for (long st : starts) on = on || (k >= st && k < st + pulse_steps);
    State k1, k2, k3, k4, tmp;
    unit_rhs(m, s, on, y.data(), k1.data());
    for (int i = 0; i < kNumStates; ++i) tmp[i] = y[i] + 0.5 * dt * k1[i];
    unit_rhs(m, s, on, tmp.data(), k2.data());
    for (int i = 0; i < kNumStates; ++i) tmp[i] = y[i] + 0.5 * dt * k2[i];
    unit_rhs(m, s, on, tmp.data(), k3.data());
    for (int i = 0; i < kNumStates; ++i) tmp[i] = y[i] + dt * k3[i];
    unit_rhs(m, s, on, tmp.data(), k4.data());
    for (int i = 0; i < kNumStates; ++i) y[i] += dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if ((k + 1) % every == 0) out.push_back(y);
  }
  return out;
}
}  // namespace

TEST(ActivityIntegrator, CvodeMatchesFineRk4Over200ms) {
  UnitModel m;
  SolverParams sp;
  UnitIntegrator integ(m, sp);
  const double s = 1.2;
  const std::vector<double> pulses{0.0, 0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.14, 0.16, 0.18};
  std::vector<double> times;
  for (int k = 0; k <= 200; ++k) times.push_back(1e-3 * k);
  std::vector<State> cv;
  integ.run(s, pulses, 0.0, State{}, 0.2, times, &cv);
  const auto ref = rk4(m, s, pulses, 0.5e-6, 0.2, 1e-3);
  ASSERT_EQ(cv.size(), ref.size());
  UnitIntegrator affine(m, sp, kAffineCopies);
  const double a2max = tetanic_a2max(affine, TetanusParams{}, membrane_orbit(integ, TetanusParams{}), s);
  double worst_alpha = 0.0, worst_bridge = 0.0;
  for (size_t k = 0; k < ref.size(); ++k) {
    worst_alpha = std::max(worst_alpha, std::fabs(cv[k][kA2] - ref[k][kA2]) / a2max);
    for (int i = kD; i <= kA2; ++i) worst_bridge = std::max(worst_bridge, std::fabs(cv[k][i] - ref[k][i]));
  }
  EXPECT_LT(worst_alpha, 1e-4);
  EXPECT_LT(worst_bridge, 1e-4);
  EXPECT_GT(ref.back()[kA2], 0.01);  // the train really activated the unit
  RecordProperty("worst_alpha_error", std::to_string(worst_alpha));
  std::printf("CVODE vs RK4 (dt 0.5 us), 200 ms at 50 Hz: max |alpha error| %.3g, max bridge-state error %.3g; "
              "%ld steps, %ld RHS evaluations\n",
              worst_alpha, worst_bridge, integ.stats().steps, integ.stats().rhs_evals);
}

TEST(ActivityIntegrator, BandedSolverAgreesWithDense) {
  UnitModel m;
  SolverParams dense, band;
  band.linear_solver = LinearSolver::band;
  UnitIntegrator a(m, dense), b(m, band);
  std::vector<double> times;
  for (int k = 0; k <= 100; ++k) times.push_back(1e-3 * k);
  std::vector<State> ya, yb;
  a.run(0.8, {0.0, 0.03, 0.05}, 0.0, State{}, 0.1, times, &ya);
  b.run(0.8, {0.0, 0.03, 0.05}, 0.0, State{}, 0.1, times, &yb);
  for (size_t k = 0; k < ya.size(); ++k) EXPECT_NEAR(ya[k][kA2], yb[k][kA2], 1e-7);
}

TEST(ActivityIntegrator, BridgeStatesStayInUnitInterval) {
  UnitModel m;
  SolverParams sp;
  UnitIntegrator integ(m, sp);
  std::vector<double> pulses, times;
  for (int k = 0; k < 60; ++k) pulses.push_back(0.015 * k);  // 67 Hz for 0.9 s
  for (int k = 0; k <= 20000; ++k) times.push_back(5e-5 * k);
  std::vector<State> y;
  for (double s : {0.486, 2.06}) {
    integ.run(s, pulses, 0.0, State{}, 1.0, times, &y);
    const double tol = 10 * sp.atol;
    for (const State& st : y) {
      const double R = 1.0 - st[kD] - st[kA1] - st[kA2];
      for (double x : {st[kD], st[kA1], st[kA2], R}) {
        EXPECT_GE(x, -tol);
        EXPECT_LE(x, 1.0 + tol);
      }
      // u may overshoot 1 slightly while the discharge current flows; it never goes negative.
      EXPECT_GE(st[kU], -tol);
    }
  }
}

// The membrane's slow variable is a calcium-like transient: it rises within a few ms of the
// discharge and falls to a tenth of its peak within tens of ms (documented in the tool's docs).
TEST(ActivityIntegrator, SlowVariableTransientIsCalciumLike) {
  UnitModel m;
  SolverParams sp;
  UnitIntegrator integ(m, sp);
  std::vector<double> times;
  for (int k = 0; k <= 2000; ++k) times.push_back(5e-5 * k);
  std::vector<State> y;
  integ.run(1.0, {0.0}, 0.0, State{}, 0.1, times, &y);
  size_t peak = 0;
  for (size_t k = 0; k < y.size(); ++k)
    if (y[k][kV] > y[peak][kV]) peak = k;
  EXPECT_LT(times[peak], 0.005);
  // The calcium-dependent fraction c / (c + Ca50) that switches the cross-bridges on.
  auto frac = [&](const State& st) {
    const double c = calcium(m.bridges, st[kV]);
    return c / (c + m.bridges.ca50);
  };
  size_t half = peak;
  while (half < y.size() && frac(y[half]) > 0.5 * frac(y[peak])) ++half;
  EXPECT_GT(times[half], 0.003);
  EXPECT_LT(times[half], 0.030);
}

// The affine periodic-orbit solve of A2max agrees with brute force: a 4 s train at the tetanic
// rate from rest, maximum of A2 over its last period.
TEST(ActivityIntegrator, AffineTetanicPlateauMatchesLongTrain) {
  UnitModel m;
  SolverParams sp;
  UnitIntegrator integ(m, sp), affine(m, sp, kAffineCopies);
  const TetanusParams tp;
  const State orbit = membrane_orbit(integ, tp);
  for (double s : {0.486, 2.06}) {
    const double fast = tetanic_a2max(affine, tp, orbit, s);
    std::vector<double> pulses, times;
    for (int k = 0; k < 400; ++k) pulses.push_back(k / tp.rate);
    for (int k = 0; k <= 200; ++k) times.push_back(3.99 + 0.01 * k / 200);
    std::vector<State> y;
    integ.run(s, pulses, 0.0, State{}, 4.0, times, &y);
    double brute = 0.0;
    for (const State& st : y) brute = std::max(brute, st[kA2]);
    EXPECT_NEAR(fast / brute, 1.0, 1e-4) << "scaling " << s;
  }
}
