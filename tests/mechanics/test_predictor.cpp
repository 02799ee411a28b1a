// SPDX-License-Identifier: GPL-3.0-or-later
// The Newton predictor's polynomial extrapolation (predictor.hpp): exact for trajectories of its
// degree on uneven time steps, and the order choice that picks a trajectory's own degree.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "mumodel/mechanics/predictor.hpp"

using namespace mumodel::mechanics;
using Eigen::VectorXd;

namespace {

// u(t) = (c(t), 2 c(t) - 1, 0): a two-dof trajectory and a fixed third dof.
VectorXd state(const std::function<double(double)>& c, double t) {
  VectorXd u(3);
  u << c(t), 2 * c(t) - 1, 0;
  return u;
}

// The increments of u over the times ts (oldest first), newest first as the solver keeps them.
PastIncrements history(const std::function<double(double)>& c, const std::vector<double>& ts) {
  PastIncrements p;
  for (size_t k = 1; k < ts.size(); ++k) p.push(state(c, ts[k]) - state(c, ts[k - 1]), ts[k] - ts[k - 1], 8);
  return p;
}

const std::vector<double> kTimes{0.0, 0.1, 0.35, 0.4, 0.7};  // uneven, as after cut-backs

}  // namespace

// Degree p reproduces every polynomial of degree <= p exactly (to round-off) and misses one of
// degree p + 1 by the Lagrange remainder, which is hand-computed here for t^(p+1).
TEST(Predictor, ExactForPolynomialsOfItsDegreeOnUnevenSteps) {
  const double h = 0.2, t_new = kTimes.back() + h;
  for (int p = 1; p <= 4; ++p) {
    for (int d = 0; d <= p + 1; ++d) {
      const auto c = [d](double t) { return std::pow(t, d) + 0.5; };
      const PastIncrements past = history(c, kTimes);
      const VectorXd got = extrapolate(state(c, kTimes.back()), past, h, p);
      const VectorXd want = state(c, t_new);
      if (d <= p) {
        EXPECT_NEAR((got - want).norm(), 0.0, 1e-12) << "degree " << p << ", t^" << d;
      } else {
        // t^(p+1) minus its interpolant through the p + 1 newest times is prod (t - t_j).
        double remainder = 1;
        for (int j = 0; j <= p; ++j) remainder *= t_new - kTimes[kTimes.size() - 1 - static_cast<size_t>(j)];
        EXPECT_NEAR(want[0] - got[0], remainder, 1e-12) << "degree " << p;
        EXPECT_NEAR(want[1] - got[1], 2 * remainder, 1e-12) << "degree " << p;
      }
    }
  }
}

// Degree 1 is the last increment scaled to the new step, bit for bit.
TEST(Predictor, DegreeOneIsTheScaledLastIncrement) {
  const auto c = [](double t) { return std::sin(3 * t); };
  const PastIncrements past = history(c, kTimes);
  const VectorXd u = state(c, kTimes.back());
  const double h = 0.13;
  const VectorXd want = u + (h / past.spans[0]) * past.increments[0];
  EXPECT_TRUE(extrapolate(u, past, h, 1) == want);
  EXPECT_THROW(extrapolate(u, past, h, 0), std::invalid_argument);
  EXPECT_THROW(extrapolate(u, past, h, 5), std::invalid_argument);
}

// The order choice: a trajectory of degree d is foreseen exactly from degree d on, so d is chosen
// (the lower order on a tie); after a kink (a ramp that stopped) degree 1 is chosen, and only
// the free dofs are compared.
TEST(Predictor, BestOrderIsTheTrajectorysDegree) {
  const double h = 0.2, t_new = kTimes.back() + h;
  for (int d = 1; d <= 3; ++d) {
    const auto c = [d](double t) { return std::pow(1 + t, d); };
    const PastIncrements past = history(c, kTimes);
    EXPECT_EQ(best_order(state(c, kTimes.back()), state(c, t_new), past, h, 4, {0, 0, 1}), d);
    EXPECT_EQ(best_order(state(c, kTimes.back()), state(c, t_new), past, h, 1, {0, 0, 1}), 1);
  }
  // A ramp that stopped at t = 0.5: only degree 1 foresees the hold from 0.7 to 0.9.
  const auto ramp = [](double t) { return std::min(t, 0.5); };
  const PastIncrements past = history(ramp, {0.0, 0.2, 0.4, 0.5, 0.6, 0.7});
  const VectorXd before = state(ramp, 0.7), after = state(ramp, 0.9);
  EXPECT_EQ(best_order(before, after, past, h, 3, {0, 0, 1}), 1);
  // A fixed dof whose value no extrapolation foresees does not count.
  VectorXd after_fixed = after;
  after_fixed[2] = 1e3;
  EXPECT_EQ(best_order(before, after_fixed, past, h, 3, {0, 0, 1}), 1);
}

TEST(Predictor, PushKeepsTheNewestFirst) {
  PastIncrements p;
  for (int k = 1; k <= 5; ++k) p.push(VectorXd::Constant(2, k), 0.1 * k, 3);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p.increments[0][0], 5);
  EXPECT_EQ(p.increments[2][0], 3);
  EXPECT_DOUBLE_EQ(p.spans[0], 0.5);
}
