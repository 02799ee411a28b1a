// SPDX-License-Identifier: GPL-3.0-or-later
// Spatially constant activation (Sect. 2.3.3 status quo): a volume-weighted sum of alpha_i(t).
#include "mumodel/activity/constant.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mumodel/errors.hpp"

namespace mumodel::activity {

std::vector<double> kappa_volume_shares(const Kappa& k) {
  std::vector<double> w(static_cast<size_t>(k.n_units), 0.0);
  for (std::int64_t e = 0; e < k.size(); ++e) {
    const double votes = k.count.empty() ? 1.0 : static_cast<double>(k.count[e]);
    for (std::int64_t j = k.offsets[e]; j < k.offsets[e + 1]; ++j) w[k.unit[j]] += votes * k.fraction[j];
  }
  return w;
}

Activity constant_activity(const Activity& units, std::vector<double> w, const std::string& source) {
  require_input(units.kind == "motor-units", "constant: the activity is already of kind '" + units.kind + "'");
  require_input(static_cast<int>(w.size()) == units.n_units(),
                source + ": " + std::to_string(w.size()) + " motor units, but the activity has " +
                    std::to_string(units.n_units()));
  const double total = std::accumulate(w.begin(), w.end(), 0.0);
  require_input(total > 0 && std::all_of(w.begin(), w.end(), [](double x) { return x >= 0 && std::isfinite(x); }),
                source + ": volume shares must be finite, >= 0 and not all 0");
  for (double& x : w) x /= total;
  Activity c;
  c.kind = "constant";
  c.time = units.time;
  c.alpha = MatXd(units.alpha.rows(), 1);
  for (Eigen::Index t = 0; t < units.alpha.rows(); ++t) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < units.alpha.cols(); ++i) sum += w[i] * units.alpha(t, i);
    c.alpha(t, 0) = std::clamp(sum, 0.0, 1.0);  // a convex combination; the clamp only removes rounding
  }
  c.unit_weights = w;
  c.drive_time = units.drive_time;
  c.drive_value = units.drive_value;
  return c;
}

Activity tetanic_activity(const Activity& units, const std::string& source) {
  require_input(units.kind == "motor-units", source + ": the activity is already of kind '" + units.kind + "'");
  const auto& dt = units.drive_time;
  const auto& dv = units.drive_value;
  require_input(!dt.empty() && dt.size() == dv.size(), source + ": no drive E(t) recorded (drive_time, drive_value)");
  const double peak = *std::max_element(dv.begin(), dv.end());
  require_input(peak > 0, source + ": the drive E(t) is never above 0, so there is no peak to be tetanic at");
  Activity c;
  c.kind = "constant";
  c.time = units.time;
  c.alpha = MatXd(static_cast<Eigen::Index>(units.time.size()), 1);
  for (size_t t = 0; t < units.time.size(); ++t) {
    // E(t) is piecewise linear between its samples and held beyond them.
    const double x = units.time[t];
    const size_t hi = static_cast<size_t>(std::upper_bound(dt.begin(), dt.end(), x) - dt.begin());
    double e;
    if (hi == 0) e = dv.front();
    else if (hi == dt.size()) e = dv.back();
    else e = dv[hi - 1] + (dv[hi] - dv[hi - 1]) * (x - dt[hi - 1]) / (dt[hi] - dt[hi - 1]);
    c.alpha(static_cast<Eigen::Index>(t), 0) = std::clamp(e / peak, 0.0, 1.0);
  }
  c.drive_time = dt;
  c.drive_value = dv;
  return c;
}

}  // namespace mumodel::activity
