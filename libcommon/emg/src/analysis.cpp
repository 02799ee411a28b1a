// SPDX-License-Identifier: GPL-3.0-or-later
// Conduction velocity from inter-channel delays (see analysis.hpp).
#include "mumodel/emg/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "mumodel/errors.hpp"

namespace mumodel::emg {

namespace {

std::vector<std::complex<double>> dft(const std::vector<double>& v, size_t n) {
  std::vector<std::complex<double>> out(n / 2 + 1);
  for (size_t k = 0; k <= n / 2; ++k) {
    std::complex<double> s = 0.0;
    for (size_t j = 0; j < v.size(); ++j) s += v[j] * std::polar(1.0, -2 * M_PI * double(k * j % n) / n);
    out[k] = s;
  }
  return out;
}

}  // namespace

namespace {

// Spectra of zero-padded channels, frequencies 1 .. N/2 (the mean carries no delay).
struct Spectra {
  size_t n = 0;
  std::vector<std::vector<std::complex<double>>> X;
  explicit Spectra(const std::vector<std::vector<double>>& x) {
    size_t len = 0;
    for (const auto& v : x) len = std::max(len, v.size());
    n = 4 * len;  // zero padding: no wrap-around within the search
    for (const auto& v : x) X.push_back(dft(v, n));
  }
  std::complex<double> phase(size_t k, double th) const { return std::polar(1.0, 2 * M_PI * k * th / n); }
};

}  // namespace

double ml_delay(const std::vector<std::vector<double>>& x, double max_delay) {
  require_input(x.size() >= 2, "ml_delay: needs at least two channels");
  const Spectra s(x);
  auto score = [&](double th) {
    // e^{i w_k c th} by recurrences in k and c (no trigonometry inside the loops).
    const std::complex<double> base = s.phase(1, th);
    std::complex<double> zk = 1.0;
    double e = 0.0;
    for (size_t k = 1; k <= s.n / 2; ++k) {
      zk *= base;
      std::complex<double> sum = 0.0, zc = 1.0;
      for (size_t c = 0; c < x.size(); ++c, zc *= zk) sum += s.X[c][k] * zc;
      e += std::norm(sum);
    }
    return e;
  };
  constexpr double step = 0.25;  // [samples]: well below the width of the score's peak (a MUAP's phase)
  double best = -max_delay, best_s = score(best);
  for (double th = -max_delay + step; th <= max_delay; th += step) {
    const double v = score(th);
    if (v > best_s) {
      best_s = v;
      best = th;
    }
  }
  double a = std::max(-max_delay, best - step), b = std::min(max_delay, best + step);
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 60; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (score(c) > score(d))
      b = d;
    else
      a = c;
  }
  return 0.5 * (a + b);
}

double delay_samples(const std::vector<double>& x, const std::vector<double>& y, double max_delay) {
  return ml_delay({x, y}, max_delay);
}

double aligned_correlation(const std::vector<double>& x, const std::vector<double>& y, double theta) {
  const Spectra s({x, y});
  // Parseval over the full spectrum of the real, zero-padded signals (k and n - k conjugate).
  double xy = 0.0, xx = 0.0, yy = 0.0;
  for (size_t k = 0; k <= s.n / 2; ++k) {
    const double w = (k == 0 || 2 * k == s.n) ? 1.0 : 2.0;
    xy += w * std::real(std::conj(s.X[0][k]) * s.X[1][k] * s.phase(k, theta));
    xx += w * std::norm(s.X[0][k]);
    yy += w * std::norm(s.X[1][k]);
  }
  return xx > 0 && yy > 0 ? xy / std::sqrt(xx * yy) : 0.0;
}

VelocityEstimate conduction_velocity(const MatXd& T, const Montage& m, int group, double fs,
                                     double min_correlation) {
  VelocityEstimate v;
  const Group& g = m.groups.at(group);
  const int order = order_of(g.derivation);
  if (g.channel_rows < 4 - order) return v;  // fewer than two double-differential rows
  double best = -1.0;
  for (int c = 0; c < g.columns; ++c) {
    double amp = 0.0;
    for (int r = 0; r < g.channel_rows; ++r) {
      const auto row = T.row(g.first_channel + r * g.columns + c);
      amp = std::max(amp, row.maxCoeff() - row.minCoeff());
    }
    if (amp > best) {
      best = amp;
      v.column = c;
    }
  }
  // The column's channels differentiated along the rows up to the double-differential.
  std::vector<Eigen::RowVectorXd> rows;
  for (int r = 0; r < g.channel_rows; ++r) rows.push_back(T.row(g.first_channel + r * g.columns + v.column));
  for (int o = order; o < 2; ++o) {
    for (size_t r = 0; r + 1 < rows.size(); ++r) rows[r] = rows[r + 1] - rows[r];
    rows.pop_back();
  }
  std::vector<std::vector<double>> dd;
  for (const auto& r : rows) dd.emplace_back(r.data(), r.data() + r.size());
  const double max_delay = 0.5 * static_cast<double>(dd[0].size());
  for (size_t r = 0; r + 1 < dd.size(); ++r) {
    const double d = delay_samples(dd[r], dd[r + 1], max_delay);
    v.delays.push_back(d / fs);
    v.correlation.push_back(aligned_correlation(dd[r], dd[r + 1], d));
  }
  // The longest run of pairs that keep the shape and travel the same way (first of equal runs).
  int run_start = 0, best_start = -1, best_len = 0;
  for (int p = 0; p < static_cast<int>(v.delays.size()); ++p) {
    const bool ok = v.correlation[p] >= min_correlation && v.delays[p] != 0.0;
    const bool joins = p > run_start && (v.delays[p] > 0) == (v.delays[p - 1] > 0);
    if (!ok) {
      run_start = p + 1;
      continue;
    }
    if (!joins) run_start = p;
    if (p - run_start + 1 > best_len) {
      best_len = p - run_start + 1;
      best_start = run_start;
    }
  }
  if (best_len == 0) return v;
  v.first_row = best_start;
  v.last_row = best_start + best_len;
  const std::vector<std::vector<double>> used(dd.begin() + v.first_row, dd.begin() + v.last_row + 1);
  const double theta = ml_delay(used, max_delay) / fs;
  v.velocity = std::abs(theta) > 0 ? g.spacing / std::abs(theta) : 0.0;
  return v;
}

Vec3 channel_position(const Montage& m, int c) {
  Vec3 x = Vec3::Zero();
  double w = 0.0;
  for (Eigen::Index s = 0; s < m.derivation.cols(); ++s) {
    const double a = std::abs(m.derivation(c, s));
    x += a * m.sites[s].centre;
    w += a;
  }
  return x / w;
}

Vec3 rms_centre(const std::vector<double>& rms, const Montage& m, int group) {
  const Group& g = m.groups.at(group);
  Vec3 x = Vec3::Zero();
  double w = 0.0;
  for (int c = g.first_channel; c < g.first_channel + g.n_channels; ++c) {
    x += rms[c] * channel_position(m, c);
    w += rms[c];
  }
  return w > 0 ? Vec3(x / w) : Vec3(Vec3::Constant(std::nan("")));
}

}  // namespace mumodel::emg
