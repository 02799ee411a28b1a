// SPDX-License-Identifier: GPL-3.0-or-later
// Calibration of the pool's slow and fast rate sets (Sect. 2.3.3, Step 1): times to peak 123 / 41 ms
// and peak twitch forces 35 times apart, the rates between them interpolated linearly (Sect. 2.2.2).
#include "mumodel/activity/twitch_span.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "mumodel/errors.hpp"

namespace mumodel::activity {

const std::vector<std::pair<std::string, TwitchAmplitudes>> kTwitchAmplitudes = {
    {"calibrated", TwitchAmplitudes::calibrated}, {"uniform", TwitchAmplitudes::uniform}};

namespace {
// The time-to-peak root find is held tighter than the amplitude's so that its error does not
// show in the alpha ratio (d ln alpha / d ln s is below 1).
constexpr double kTimeToPeakTolFactor = 0.1;
}  // namespace

TwitchEnd twitch_end(UnitIntegrator& integ, UnitIntegrator& affine, const TwitchParams& tw,
                     const TetanusParams& tet, const State& orbit, double s) {
  TwitchEnd e;
  e.scaling = s;
  e.twitch = twitch(integ, tw, s);
  e.a2max = tetanic_a2max(affine, tet, orbit, s);
  e.peak_alpha = e.twitch.peak / e.a2max;
  return e;
}

TwitchSpan calibrate_twitch_span(const UnitModel& model, const SolverParams& solver, const TetanusParams& tet,
                                 const TwitchParams& tw, const TwitchTargets& targets, double rel_tol) {
  UnitModel m = model;  // the integrators read m, whose span is moved below
  m.bridges.span = SlowToFast{};
  UnitIntegrator integ(m, solver), affine(m, solver, kAffineCopies);
  TwitchSpan out;
  int evals = 0;
  const double ttp_tol = kTimeToPeakTolFactor * rel_tol;
  auto ttp = [&](double s) { return twitch(integ, tw, s).time_to_peak; };

  const State orbit = membrane_orbit(integ, tet);
  const double s1 = scaling_for_time_to_peak(ttp, targets.ttp_first, ttp_tol, &evals);
  out.first = twitch_end(integ, affine, tw, tet, orbit, s1);
  out.evaluations += evals + 1;

  // The fast end for a kCa_on factor q: the span's fast end follows the scaling tried, so that
  // every trial has kCa_on = q s kCa_on (w = 1).
  double s_last = s1;
  auto fast_end = [&](double q) {
    m.bridges.span = SlowToFast{0.0, 1.0, q};
    s_last = scaling_for_time_to_peak(
        [&](double s) {
          m.bridges.span.fast = s;
          return ttp(s);
        },
        targets.ttp_last, ttp_tol, &evals, s_last);
    out.evaluations += evals;
    m.bridges.span.fast = s_last;
    ++out.evaluations;
    return twitch_end(integ, affine, tw, tet, orbit, s_last);
  };

  double q = 1.0;
  if (targets.amplitudes == TwitchAmplitudes::uniform) {
    out.last = fast_end(1.0);
  } else {
    const double want = out.first.peak_alpha * targets.force_ratio / targets.size_ratio;
    if (!(want < 1.0)) {
      std::ostringstream s;
      s << "asks unit n for a peak twitch alpha of " << want << " (unit 1's " << out.first.peak_alpha
        << " times " << targets.force_ratio << " / " << targets.size_ratio
        << "), at or above its tetanic plateau (1)";
      throw InputError(s.str());
    }
    // h(x) = ln alpha_n(e^x) - ln want rises with x: faster calcium activation, larger twitch.
    auto h = [&](double x) {
      out.last = fast_end(std::exp(x));
      return std::log(out.last.peak_alpha / want);
    };
    const std::optional<double> x = log_root(h, 0.0, false, rel_tol);
    if (!x) {
      std::ostringstream s;
      s << "no kCa_on factor in [1e-3, 1e3] gives unit n " << targets.force_ratio
        << " times unit 1's peak twitch force (reached "
        << out.last.peak_alpha / out.first.peak_alpha * targets.size_ratio << ")";
      throw InputError(s.str());
    }
    q = std::exp(*x);  // out.last holds the fast end of the last trial, x
  }
  out.span = SlowToFast{s1, out.last.scaling, q};
  out.force_ratio = out.last.peak_alpha / out.first.peak_alpha * targets.size_ratio;
  return out;
}

}  // namespace mumodel::activity
