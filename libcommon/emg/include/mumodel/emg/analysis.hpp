// SPDX-License-Identifier: GPL-3.0-or-later
// What an experimentalist reads off a MUAP map: conduction velocity from the delay between
// double-differential channels along the fibres (multichannel maximum likelihood, Farina et al.
// 2001, over the channels where the MUAP keeps its shape), peak-to-peak amplitude, the RMS map's
// centre (docs/emg-model.md "Conduction velocity").
#pragma once
#include <vector>

#include "mumodel/emg/electrodes.hpp"
#include "mumodel/types.hpp"

namespace mumodel::emg {

// The delay per channel step [samples] of K >= 2 channels x_k(t) = s(t - k theta): the theta
// that maximises sum over frequencies of |sum_k X_k(f) e^{i 2 pi f k theta}|^2, i.e. the least
// squares fit of every channel by the others shifted (Farina et al. 2001); searched in
// [-max_delay, max_delay] (coarse grid, then golden section).
double ml_delay(const std::vector<std::vector<double>>& x, double max_delay);

// Two channels: the delay of y behind x [samples] (ml_delay of {x, y}; McGill and Dorfman 1984).
double delay_samples(const std::vector<double>& x, const std::vector<double>& y, double max_delay);

// Correlation coefficient of x and y shifted back by theta samples (band-limited shift).
double aligned_correlation(const std::vector<double>& x, const std::vector<double>& y, double theta);

struct VelocityEstimate {
  double velocity = 0.0;  // [m/s]; 0 when no pair of channels keeps the MUAP's shape
  int column = -1;        // the column of largest amplitude it was read from
  int first_row = -1;     // the double-differential rows used: first_row .. last_row (0-based)
  int last_row = -1;
  std::vector<double> delays;       // [s] between consecutive double-differential rows
  std::vector<double> correlation;  // of each such pair after alignment
};

// From a template (channels x samples) on grid `group` of m, rows along the fibres: the column of
// largest peak-to-peak amplitude, its channels turned into double-differential ones along the rows
// (which suppress what does not travel: generation at the innervation zone, extinction at the
// tendons), the longest run of consecutive pairs correlated at least min_correlation after
// alignment with delays of one sign, and the row spacing over their multichannel delay.
VelocityEstimate conduction_velocity(const MatXd& templ, const Montage& m, int group, double fs,
                                     double min_correlation);

// Where channel c sits: the mean of its sites' centres weighted by |derivation coefficient|.
Vec3 channel_position(const Montage& m, int c);

// The centre of an RMS map: channel positions weighted by rms over the channels of group g.
Vec3 rms_centre(const std::vector<double>& rms, const Montage& m, int group);

}  // namespace mumodel::emg
