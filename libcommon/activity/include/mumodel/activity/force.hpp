// SPDX-License-Identifier: GPL-3.0-or-later
// Static pool force F(E) = sum_i size_i abar_i(f_i(E)) (Eq. 14 rates, Eq. 15 alpha averaged over
// steady trains) and the gain putting half the units at 20 % force (Sect. 2.3.3, Scutter & Tuerker 1998).
#pragma once
#include <functional>
#include <vector>

#include "mumodel/activity/integrator.hpp"
#include "mumodel/activity/model.hpp"
#include "mumodel/activity/twitch.hpp"

namespace mumodel::activity {

struct ForceTableParams {
  int rate_nodes = 8;     // Chebyshev nodes over the rates
  int scaling_nodes = 6;  // Chebyshev nodes over the units' rate scalings
};

// abar(f, s) = (mean A2 over the periodic orbit of a train at f) / A2max(s), tabulated on a tensor
// Chebyshev grid over [rate_lo, rate_hi] x [scaling_lo, scaling_hi] and interpolated
// (barycentric); a degenerate interval gets one node. The membrane orbit is found once per rate;
// rate nodes are shared out to `threads` workers (the values do not depend on it). RuntimeError
// when a train does not give a periodic orbit or CVODE fails.
class MeanActivityTable {
 public:
  MeanActivityTable(const UnitModel& model, const SolverParams& solver, const TetanusParams& tetanus,
                    const ForceTableParams& nodes, double rate_lo, double rate_hi, double scaling_lo,
                    double scaling_hi, int threads = 1);
  double operator()(double rate, double scaling) const;

 private:
  std::vector<double> rates_, scalings_;  // nodes
  std::vector<double> values_;            // rate-major: values_[i * scalings_.size() + j]
};

// abar of a unit (0-based) firing steadily at `rate` > 0.
using MeanActivity = std::function<double(int unit, double rate)>;

// What the force relation needs of a pool: sizes (a unit's share of fibres, so of the tetanic
// force: every fibre has the same S_max), thresholds, peak rates, f^m and abar.
struct ForcePool {
  std::vector<double> sizes, thresholds, peak_rates;
  double min_rate = 0.0;
  MeanActivity mean_activity;
};

// F(E) for gain g_e: sum over units with E > R_i of size_i abar_i(min(g_e (E - R_i) + f^m, f^p_i)).
double pool_force(const ForcePool& p, double gain, double drive);
// Every unit at its peak rate: the largest force Eq. 14 can ask of the pool.
double peak_force(const ForcePool& p);
// Every unit at alpha = 1: sum of the sizes.
double tetanic_force(const ForcePool& p);
// The smallest drive in [0, 1] with F(E) >= force (bisection to the last bit; F rises with E),
// or a value above 1 when even E = 1 falls short.
double drive_at_force(const ForcePool& p, double gain, double force);
// The gain with F(drive) = force (bisection to the last bit: F rises with the gain from every
// recruited unit at f^m to every one at its peak rate). InputError when the force lies outside
// that range; the message gives the range relative to `reference` (the maximal force).
double gain_for_force(const ForcePool& p, double drive, double force, double reference);

}  // namespace mumodel::activity
