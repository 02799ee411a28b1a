// SPDX-License-Identifier: GPL-3.0-or-later
// The slow-to-fast span of the pool's twitches (Sect. 2.3.3, Step 1): the slowest and the fastest
// unit's rate sets found from their times to peak and the ratio of their peak twitch forces.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "mumodel/activity/integrator.hpp"
#include "mumodel/activity/model.hpp"
#include "mumodel/activity/pool_defaults.hpp"
#include "mumodel/activity/twitch.hpp"

namespace mumodel::activity {

// calibrated: unit n's kCa_on raised beyond its scaling so that the force ratio holds; uniform:
// every rate of a unit times one scaling (the times to peak alone).
enum class TwitchAmplitudes { calibrated, uniform };
extern const std::vector<std::pair<std::string, TwitchAmplitudes>> kTwitchAmplitudes;

// A unit's peak twitch force is its peak twitch alpha (Eq. 15: A2 over that unit's tetanic A2max)
// times its fibre count: every fibre shares one S_max (Eq. 4), so at alpha = 1 a unit's force is
// proportional to its innervation ratio.
struct TwitchTargets {
  double ttp_first = 0.123, ttp_last = 0.041;  // [s] times to peak of unit 1 and unit n
  double force_ratio = 35.0;                   // peak twitch force of unit n over unit 1
  double size_ratio = kMasseterLastSize / kMasseterFirstSize;  // fibres of unit n over unit 1 it counts
  TwitchAmplitudes amplitudes = TwitchAmplitudes::calibrated;  // uniform: kca_on_fast = 1
};

struct TwitchEnd {
  double scaling = 0.0;
  Twitch twitch;            // time to peak [s] and peak A2
  double a2max = 0.0;       // tetanic A2max of its rate set (Eq. 15)
  double peak_alpha = 0.0;  // twitch.peak / a2max
};

struct TwitchSpan {
  SlowToFast span;
  TwitchEnd first, last;
  double force_ratio = 0.0;  // reached: last.peak_alpha / first.peak_alpha * size_ratio
  int evaluations = 0;       // twitches simulated
};

// The peak twitch alpha of one rate set (`model` with the span it carries) at scaling s.
TwitchEnd twitch_end(UnitIntegrator& integ, UnitIntegrator& affine, const TwitchParams& tw,
                     const TetanusParams& tet, const State& orbit, double s);

// Unit 1: every reference rate times s_1 with the twitch peaking at ttp_first. Unit n: the
// reference times s_n with kCa_on times q more, (s_n, q) such that its twitch peaks at ttp_last
// and its peak twitch alpha is force_ratio / size_ratio times unit 1's: for each q the
// time-to-peak root find gives s_n(q), and an Illinois root find on ln q (bracketed from q = 1
// by factors of 2 within [1e-3, 1e3]) meets the alpha ratio to `rel_tol`. InputError when the
// ratio asks unit n for a twitch above its tetanic plateau or no q in range meets it;
// RuntimeError when CVODE or the time-to-peak root find fails.
TwitchSpan calibrate_twitch_span(const UnitModel& model, const SolverParams& solver, const TetanusParams& tet,
                                 const TwitchParams& tw, const TwitchTargets& targets, double rel_tol = 1e-6);

}  // namespace mumodel::activity
