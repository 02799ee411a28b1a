// SPDX-License-Identifier: GPL-3.0-or-later
// Per-unit twitch properties: A2^max of Eq. 15 as the tetanic plateau, the twitch time-to-peak,
// and the slow-to-fast rate scaling found by a scalar root find on the time-to-peak target.
#pragma once
#include <functional>
#include <optional>
#include <vector>

#include "mumodel/activity/integrator.hpp"

namespace mumodel::activity {

struct TetanusParams {
  double rate = 100.0;      // [Hz] the stimulation rate that defines the plateau
  int max_periods = 2000;   // membrane warm-up limit
  double tolerance = 1e-5;  // change of (u, v) between periods that counts as periodic (above solver noise)
  int samples = 200;        // samples of A2 over the periodic orbit
};

// The membrane's periodic state at a pulse onset under stimulation at `rate` (the membrane does
// not depend on the unit's scaling). RuntimeError when it does not settle to a 1:1 response.
State membrane_orbit(UnitIntegrator& integ, const TetanusParams& p);

// A2^max for one scaling: the maximum over one period of the periodic cross-bridge orbit at the
// tetanic rate. The cross-bridge system is affine in (D, A1, A2) for a given calcium history, so
// the periodic state solves (I - Phi) x = b with Phi, b from four copies integrated over one
// period together; `integ` must have kAffineCopies copies.
inline constexpr int kAffineCopies = 4;
double tetanic_a2max(UnitIntegrator& integ, const TetanusParams& p, const State& orbit, double scaling);

// A2 over one period of the periodic orbit under a train at `rate` whose membrane orbit (at that
// rate) is `orbit`: its maximum and its time average, from `samples` samples per period.
struct OrbitA2 {
  double mean = 0.0, max = 0.0;
};
OrbitA2 periodic_a2(UnitIntegrator& integ, double rate, const State& orbit, double scaling, int samples);

struct TwitchParams {
  double window = 1.0;         // [s] a twitch is followed this long
  double sample_step = 2e-4;   // [s] sampling of A2 before the parabolic refinement of the peak
};
struct Twitch {
  double time_to_peak = 0.0;  // [s] from the discharge to the peak of A2
  double peak = 0.0;          // peak A2
};
// A single discharge at t = 0 from rest.
Twitch twitch(UnitIntegrator& integ, const TwitchParams& p, double scaling);

// The scaling whose twitch peaks at `target` seconds: bracketing in log(scaling), then
// Illinois regula falsi. RuntimeError when no scaling in [1e-3, 1e3] reaches the target.
double scaling_for_time_to_peak(UnitIntegrator& integ, const TwitchParams& p, double target,
                                double rel_tol = 1e-5, int* evaluations = nullptr);
// A root of a monotone g of x = ln(value): bracketed from x0 by steps of ln 2 towards g = 0
// (`falling`: g decreases in x) within |x| <= ln 1e3, then the Illinois variant of regula falsi
// to |g| <= tol (100 steps at most). Nothing when no bracket lies in that range.
std::optional<double> log_root(const std::function<double(double)>& g, double x0, bool falling, double tol);

// The same root find on any time-to-peak of the scaling (falling as the scaling grows), the
// bracketing started from `start`.
double scaling_for_time_to_peak(const std::function<double(double)>& time_to_peak, double target,
                                double rel_tol, int* evaluations, double start = 1.0);

}  // namespace mumodel::activity
