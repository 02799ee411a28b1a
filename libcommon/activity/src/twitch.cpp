// SPDX-License-Identifier: GPL-3.0-or-later
// Twitch time-to-peak, tetanic normalisation A2^max (Eq. 15) and the rate-scaling root find.
#include "mumodel/activity/twitch.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "mumodel/errors.hpp"

namespace mumodel::activity {

State membrane_orbit(UnitIntegrator& integ, const TetanusParams& p) {
  const double period = 1.0 / p.rate;
  const std::vector<double> pulse{0.0};
  State y{};
  for (int n = 0; n < p.max_periods; ++n) {
    State next = integ.run(1.0, pulse, 0.0, y, period, {}, nullptr);
    const double change = std::fabs(next[kU] - y[kU]) + std::fabs(next[kV] - y[kV]);
    y = next;
    if (change < p.tolerance) return y;
  }
  std::ostringstream s;
  s << "normalisation: the membrane does not settle to one response per pulse at " << p.rate
    << " Hz within " << p.max_periods << " periods; lower normalisation.tetanic_rate";
  throw RuntimeError(s.str());
}

OrbitA2 periodic_a2(UnitIntegrator& integ, double rate, const State& orbit, double scaling, int samples) {
  if (integ.size() != 2 + 3 * kAffineCopies)
    throw RuntimeError("periodic_a2: needs an integrator with " + std::to_string(kAffineCopies) + " cross-bridge copies");
  const double period = 1.0 / rate;
  // Copy 0 starts from x = 0, copy j from the unit vector e_j: x(T) = b + Phi x(0) for every
  // sample time, all copies sharing one membrane trajectory (one integration).
  std::vector<double> y0(static_cast<size_t>(integ.size()), 0.0);
  y0[kU] = orbit[kU];
  y0[kV] = orbit[kV];
  for (int j = 1; j <= 3; ++j) y0[kD + 3 * j + (j - 1)] = 1.0;
  std::vector<double> times(static_cast<size_t>(samples) + 1);
  for (int i = 0; i < samples; ++i) times[i] = period * i / samples;
  times[samples] = period;  // period * samples / samples can round past the end of the run
  std::vector<double> s;
  integ.run(scaling, {0.0}, 0.0, y0, period, times, &s);
  const size_t n = static_cast<size_t>(integ.size());
  auto copy_state = [&](size_t sample, int copy) {
    const double* q = s.data() + sample * n + kD + 3 * copy;
    return Eigen::Vector3d(q[0], q[1], q[2]);
  };
  const size_t last = times.size() - 1;
  const Eigen::Vector3d b = copy_state(last, 0);
  Eigen::Matrix3d phi;
  for (int j = 0; j < 3; ++j) phi.col(j) = copy_state(last, j + 1) - b;
  const Eigen::Vector3d x = (Eigen::Matrix3d::Identity() - phi).partialPivLu().solve(b);
  // The periodic orbit's A2 at every sample, by the same affine combination; the mean is the
  // periodic trapezoid rule (sample `last` repeats sample 0).
  OrbitA2 out;
  double sum = 0.0;
  for (size_t k = 0; k <= last; ++k) {
    const Eigen::Vector3d b_k = copy_state(k, 0);
    double a2 = b_k(2);
    for (int j = 0; j < 3; ++j) a2 += (copy_state(k, j + 1)(2) - b_k(2)) * x(j);
    out.max = std::max(out.max, a2);
    if (k < last) sum += a2;
  }
  out.mean = sum / static_cast<double>(last);
  return out;
}

double tetanic_a2max(UnitIntegrator& integ, const TetanusParams& p, const State& orbit, double scaling) {
  return periodic_a2(integ, p.rate, orbit, scaling, p.samples).max;
}

Twitch twitch(UnitIntegrator& integ, const TwitchParams& p, double scaling) {
  const size_t n = static_cast<size_t>(std::ceil(p.window / p.sample_step)) + 1;
  std::vector<double> times(n);
  for (size_t i = 0; i < n; ++i) times[i] = p.sample_step * static_cast<double>(i);
  std::vector<State> s;
  integ.run(scaling, {0.0}, 0.0, State{}, times.back(), times, &s);
  size_t best = 0;
  for (size_t i = 1; i < s.size(); ++i)
    if (s[i][kA2] > s[best][kA2]) best = i;
  if (best == 0 || best + 1 >= s.size())
    throw RuntimeError("twitch: no peak of A2 inside twitch.window; lengthen it");
  // The parabola through the three samples around the maximum locates the peak.
  const double ym = s[best - 1][kA2], y0 = s[best][kA2], yp = s[best + 1][kA2];
  const double den = ym - 2.0 * y0 + yp;
  const double shift = den < 0.0 ? 0.5 * (ym - yp) / den : 0.0;
  Twitch tw;
  tw.time_to_peak = times[best] + shift * p.sample_step;
  tw.peak = y0 - 0.25 * (ym - yp) * shift;
  return tw;
}

double scaling_for_time_to_peak(UnitIntegrator& integ, const TwitchParams& p, double target, double rel_tol,
                                int* evaluations) {
  return scaling_for_time_to_peak([&](double s) { return twitch(integ, p, s).time_to_peak; }, target, rel_tol,
                                  evaluations);
}

std::optional<double> log_root(const std::function<double(double)>& g, double x0, bool falling, double tol) {
  double a = x0, ga = g(a), b = a, gb = ga;
  const double step = std::log(2.0), limit = std::log(1e3);
  while (ga * gb > 0.0) {
    a = b;
    ga = gb;
    b = (falling ? gb > 0.0 : gb < 0.0) ? b + step : b - step;
    if (std::fabs(b) > limit) return std::nullopt;
    gb = g(b);
  }
  // Illinois variant of regula falsi on the bracket [a, b].
  int side = 0;
  double x = b, gx = gb;
  for (int it = 0; it < 100 && std::fabs(gx) > tol; ++it) {
    x = (a * gb - b * ga) / (gb - ga);
    gx = g(x);
    if (gx * gb > 0.0) {
      b = x;
      gb = gx;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = x;
      ga = gx;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
  return x;
}

double scaling_for_time_to_peak(const std::function<double(double)>& time_to_peak, double target,
                                double rel_tol, int* evaluations, double start) {
  int evals = 0;
  // The time-to-peak falls as the rates speed up: g(x) = ln ttp(e^x) - ln target decreases in x.
  auto g = [&](double x) {
    ++evals;
    return std::log(time_to_peak(std::exp(x)) / target);
  };
  const std::optional<double> x = log_root(g, std::log(start), true, rel_tol);
  if (!x) {
    std::ostringstream s;
    s << "calibrate: no rate scaling in [1e-3, 1e3] gives a twitch time-to-peak of " << target << " s";
    throw RuntimeError(s.str());
  }
  if (evaluations) *evaluations = evals;
  return std::exp(*x);
}

}  // namespace mumodel::activity
