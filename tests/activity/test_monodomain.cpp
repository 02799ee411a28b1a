// SPDX-License-Identifier: GPL-3.0-or-later
// The monodomain fibre (Sect. 2.3.2's CEM reference): front speed against the travelling-front
// speed of the bistable cubic, c = sqrt(k D / (2 T)) (1 - 2a) (Aliev-Panfilov's fast variable
// with v = 0 ahead of the front; D = sigma / (A_m C_m)), its convergence in dx and dt, symmetry,
// the instantaneous case against the single-cell CVODE solution, and rest without stimulus.
#include <gtest/gtest.h>

#include <cmath>

#include "mumodel/activity/fibres.hpp"
#include "mumodel/activity/integrator.hpp"
#include "mumodel/activity/monodomain.hpp"
#include "run_tool.hpp"

using namespace mumodel::activity;

namespace {
constexpr double kLength = 0.02;  // [m] long enough for the front to settle between margins

double nagumo_speed(const UnitModel& m, const MonodomainParams& p) {
  return std::sqrt(m.membrane.k * p.diffusivity() / (2.0 * m.membrane.time_unit)) *
         (1.0 - 2.0 * m.membrane.a);
}

struct Wave {
  double speed = 0, left = 0, right = 0;
};

// A pulse at the middle 2 mm of a straight fibre; speed from arrivals 4 mm clear of junction and end.
Wave central_wave(const UnitModel& m, const MonodomainParams& p, double duration = 0.008) {
  const int n = static_cast<int>(std::lround(kLength / p.dx)) + 1;
  const double h = kLength / (n - 1), mid = 0.5 * kLength;
  std::vector<char> stim(n, 0);
  for (int i = 0; i < n; ++i) stim[i] = std::fabs(i * h - mid) <= 1e-3 + 1e-12;
  std::vector<double> arc(n);
  for (int i = 0; i < n; ++i) arc[i] = i * h;
  const FibreOutput o = run_fibre(m, p, 1.0, n, h, stim, {0.0005}, {0.0, duration});
  return {front_speed(arc, o.arrival, mid, 0.004), o.arrival.front(), o.arrival.back()};
}
}  // namespace

TEST(Monodomain, FrontSpeedConvergesInDxToTheBistableFrontSpeed) {
  UnitModel m;
  MonodomainParams p;
  p.dt = 2.5e-6;
  const double c = nagumo_speed(m, p);
  std::vector<double> err;
  for (double dx : {2e-4, 1e-4, 5e-5}) {
    p.dx = dx;
    err.push_back(std::fabs(central_wave(m, p).speed - c));
  }
  EXPECT_LT(err.back(), 0.01 * c) << "c = " << c;
  // Second-order central differences: the error falls about fourfold per halving of dx.
  for (size_t k = 1; k < err.size(); ++k) {
    const double order = std::log2(err[k - 1] / err[k]);
    EXPECT_GT(order, 1.6) << "dx step " << k << ": errors " << err[k - 1] << " -> " << err[k];
    EXPECT_LT(order, 3.0) << "dx step " << k << ": errors " << err[k - 1] << " -> " << err[k];
  }
}

TEST(Monodomain, FrontSpeedConvergesInDtAtTheSplittingsOrder) {
  if (mumodel_test::kSanitized) GTEST_SKIP() << "long under the sanitizers; the dx test covers the solver";
  UnitModel m;
  for (const Splitting scheme : {Splitting::strang, Splitting::godunov}) {
    MonodomainParams p;
    p.dx = 1e-4;
    p.splitting = scheme;
    p.dt = 0.3125e-6;
    const double ref = central_wave(m, p).speed;  // a refined run as the reference
    std::vector<double> err;
    for (double dt : {8e-6, 4e-6, 2e-6}) {
      p.dt = dt;
      err.push_back(std::fabs(central_wave(m, p).speed - ref));
    }
    // Strang is second order. Godunov's sequence R D R D ... is Strang's shifted by half a cell
    // step at the ends: its state is O(dt) off as a time shift, which the speed (a slope of
    // arrival times) does not see, so both converge at second order here.
    for (size_t k = 1; k < err.size(); ++k) {
      const double order = std::log2(err[k - 1] / err[k]);
      EXPECT_NEAR(order, 2.0, 0.3) << mumodel::name_of(scheme, kSplittings) << " dt step " << k << ": errors "
                                   << err[k - 1] << " -> " << err[k];
    }
  }
}

TEST(Monodomain, SpeedScalesWithTheSquareRootOfSigmaOverAmCm) {
  // x -> 2x with sigma -> 4 sigma leaves the scaled discrete problem unchanged: the speed doubles.
  UnitModel m;
  MonodomainParams p;
  p.dx = 2e-4;
  const double c1 = central_wave(m, p).speed;
  p.conductivity *= 4.0;
  p.dx *= 2.0;
  const int n = static_cast<int>(std::lround(2 * kLength / p.dx)) + 1;
  const double h = 2 * kLength / (n - 1);
  std::vector<char> stim(n, 0);
  std::vector<double> arc(n);
  for (int i = 0; i < n; ++i) {
    arc[i] = i * h;
    stim[i] = std::fabs(i * h - kLength) <= 2e-3 + 1e-12;
  }
  const FibreOutput o = run_fibre(m, p, 1.0, n, h, stim, {0.0005}, {0.0, 0.008});
  EXPECT_NEAR(front_speed(arc, o.arrival, kLength, 0.008) / c1, 2.0, 1e-6);
}

TEST(Monodomain, CentralWaveReachesBothEndsTogether) {
  UnitModel m;
  MonodomainParams p;
  p.dx = 2e-4;
  const Wave w = central_wave(m, p);
  ASSERT_GT(w.left, 0.0);
  EXPECT_NEAR(w.left, w.right, 1e-12);
  // From the edge of the 2 mm zone to the end at the measured speed after the 0.5 ms onset, plus
  // the time the zone takes to fire (under a millisecond).
  const double latency = w.left - 0.0005 - (0.5 * kLength - 1e-3) / w.speed;
  EXPECT_GT(latency, 0.0);
  EXPECT_LT(latency, 1e-3);
}

TEST(Monodomain, InstantaneousEqualsTheSingleCellModelAtEveryNode) {
  UnitModel m;
  MonodomainParams p;
  p.dt = 5e-6;
  const int n = 40;
  const std::vector<double> dis = {0.001, 0.021, 0.041};
  std::vector<double> times;
  for (int k = 0; k <= 80; ++k) times.push_back(k * 1e-3);
  const FibreOutput o = run_fibre(m, p, 0.7, n, 1e-4, std::vector<char>(n, 1), dis, times);
  SolverParams tight;
  tight.rtol = 1e-10;
  tight.atol = 1e-12;
  UnitIntegrator cell(m, tight);
  std::vector<State> ref;
  cell.run(0.7, dis, 0.0, State{}, times.back(), times, &ref);
  double du = 0, da = 0, spread = 0, a2peak = 0;
  for (size_t t = 0; t < times.size(); ++t)
    for (int i = 0; i < n; ++i) {
      du = std::max(du, std::fabs(o.u[t * n + i] - ref[t][kU]));
      da = std::max(da, std::fabs(o.a2[t * n + i] - ref[t][kA2]));
      spread = std::max(spread, std::fabs(o.u[t * n + i] - o.u[t * n]));
      a2peak = std::max(a2peak, ref[t][kA2]);
    }
  EXPECT_LT(spread, 1e-12);  // no diffusion of a uniform potential
  EXPECT_GT(a2peak, 1e-3);
  EXPECT_LT(du, 1e-5);
  EXPECT_LT(da, 1e-6 * a2peak);
}

TEST(Monodomain, FibreNeverStimulatedStaysAtRest) {
  UnitModel m;
  MonodomainParams p;
  const int n = 30;
  const FibreOutput o =
      run_fibre(m, p, 1.0, n, 1e-4, std::vector<char>(n, 0), {0.001, 0.01}, {0.0, 0.01, 0.02});
  for (double u : o.u) EXPECT_EQ(u, 0.0);
  for (double a : o.a2) EXPECT_EQ(a, 0.0);
  for (double t : o.arrival) EXPECT_EQ(t, -1.0);
}

TEST(Monodomain, StabilityBoundOfTheCellStep) {
  // rho = (k max|g| + k (1 + a)^2 / 4) / T by hand for k = 128, a = 0.15, T = 1 ms.
  UnitModel m;
  const double rho = (128.0 * 0.85 + 128.0 * 1.15 * 1.15 / 4.0) / 1e-3;
  EXPECT_NEAR(membrane_stiffness(m.membrane), rho, 1e-9 * rho);
  EXPECT_NEAR(max_stable_dt(m, MonodomainParams{}), kRk4StabilityLimit / rho, 1e-15);
}

TEST(NodeVoting, UniformFieldMapsExactly) {
  mumodel::MatX3 points(5, 3), nodes(40, 3);
  for (int e = 0; e < 5; ++e) points.row(e) << 0.1 * e, 0.0, 0.0;
  for (int i = 0; i < 40; ++i)
    nodes.row(i) << 0.01 * i, 0.001 * (i % 3), 0.0;  // x from 0 to 0.39: every point gets votes
  for (bool fill : {false, true}) {
    const NodeVoting v(points, nodes, fill);
    const std::vector<double> mapped = v.map(std::vector<double>(40, 0.375));
    EXPECT_EQ(v.empty_points(), 0);
    for (int e = 0; e < 5; ++e) EXPECT_EQ(mapped[e], 0.375) << "point " << e;
  }
  mumodel::MatX3 far(2, 3);
  far << 0, 0, 0, 1, 0, 0;
  mumodel::MatX3 two(3, 3);
  two << 0.1, 0, 0, 0.2, 0, 0, 0.3, 0, 0;  // all nearest to point 0
  const NodeVoting passive(far, two, false), filled(far, two, true);
  EXPECT_EQ(passive.empty_points(), 1);
  const auto a = passive.map({0.2, 0.4, 0.9}), b = filled.map({0.2, 0.4, 0.9});
  EXPECT_NEAR(a[0], 0.5, 1e-15);  // the mean of its voters
  EXPECT_EQ(a[1], 0.0);           // no voter: passive
  EXPECT_NEAR(b[1], 0.5, 1e-15);  // no voter: the nearest voted point's value
}
