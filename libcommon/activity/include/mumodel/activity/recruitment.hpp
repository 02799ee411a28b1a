// SPDX-License-Identifier: GPL-3.0-or-later
// Step 1 of Sect. 2.2.2: recruitment thresholds by the size principle, firing rates by Eq. 14
// (f_i = g_e (E - R_i) + f^m above threshold, capped at f^p_i) and the discharge times t_{i,p}.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace mumodel::activity {

// The excitatory drive E(t) as piecewise-linear points (held constant outside them).
class Drive {
 public:
  Drive() = default;
  Drive(std::vector<double> time, std::vector<double> value);  // InputError unless time increases
  double operator()(double t) const;
  // Earliest t in [from, until) with E(t) > level (E rising through level), or a value >= until.
  double first_above(double level, double from, double until) const;
  const std::vector<double>& time() const { return t_; }
  const std::vector<double>& value() const { return e_; }
 private:
  std::vector<double> t_, e_;
};

struct PoolParams {
  double min_rate = 7.0;          // f^m [Hz]
  double gain = 1.0;              // g_e [Hz per unit drive]
  double cv = 0.2;                // inter-discharge variability (0: periodic)
  double z_clip = 3.9;            // |Z| limit of the standard normal draw
};

// Thresholds proportional to `shape` (e.g. innervation ratios), scaled so that `recruited` units
// have a threshold below `drive`: the drive sits at the geometric mean of the two neighbouring
// thresholds. Units of equal size cannot be separated, so when the two neighbours tie the
// nearest count that can be separated is used (fewer first); `achieved` receives the count.
std::vector<double> calibrate_thresholds(const std::vector<double>& shape, double drive, int recruited,
                                         int* achieved = nullptr);
// The drive that recruits `recruited` units: the geometric mean of the two thresholds around it
// (the top one capped at 1, the top of the drive range), with ties resolved as above.
double drive_recruiting(const std::vector<double>& thresholds, int recruited, int* achieved = nullptr);
// Fuglevand's exponential shape exp(i ln(RR) / n), i = 1..n.
std::vector<double> exponential_shape(int n, double range);
// Eq. 9's exponential innervation ratios IR_1 exp(i ln(r) / n) (sizes without an innervation file).
std::vector<double> exponential_sizes(int n, double first, double ratio);
// Peak rates interpolated linearly in threshold from the first (lowest) to the last threshold.
std::vector<double> peak_rates(const std::vector<double>& thresholds, double first, double last);
// Fuglevand's rule: the unit with the highest threshold reaches its peak rate at E = 1.
double gain_for_full_drive(const std::vector<double>& thresholds, const std::vector<double>& peaks,
                           double min_rate);
// Eq. 14: 0 below threshold, else min(g_e (E - R) + f^m, f^p).
double firing_rate(const PoolParams& p, double drive, double threshold, double peak);
int count_recruited(const std::vector<double>& thresholds, double drive);

// A standard normal stream from mt19937_64 with an explicit Box-Muller transform, so discharge
// times are the same bytes on every standard library.
std::uint64_t unit_seed(std::uint64_t seed, int unit);

// Discharges of one unit driven by E(t) on [0, duration): the first at the instant E rises
// through the threshold, then intervals (1 + cv Z) / f evaluated at each discharge; a unit whose
// drive has fallen below threshold at its next discharge stops until E rises through it again.
std::vector<double> drive_discharges(const PoolParams& p, const Drive& e, double threshold, double peak,
                                     double duration, std::uint64_t seed);
// Periodic discharges offset + k / rate on [0, duration) (the cuboid study's fixed rates).
std::vector<double> periodic_discharges(double rate, double offset, double duration);

}  // namespace mumodel::activity
