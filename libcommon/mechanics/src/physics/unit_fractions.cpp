// SPDX-License-Identifier: GPL-3.0-or-later
// Cell volume means of each unit's kappa_i (Eq. 13) from kappa's CSR rows at the quadrature
// points (unit_fractions.hpp), weighted as the result's alpha_m cell means are.
#include "mumodel/mechanics/unit_fractions.hpp"

#include <stdexcept>

namespace mumodel::mechanics {

UnitFractions cell_unit_fractions(const Kappa& kappa, const std::vector<double>& point_volumes,
                                  const std::vector<std::int64_t>& at) {
  const std::int64_t nq = kappa.points_per_cell;
  if (static_cast<std::int64_t>(point_volumes.size()) != kappa.size())
    throw std::logic_error("cell_unit_fractions: point volumes and kappa points differ in number");
  UnitFractions f;
  f.n_units = kappa.n_units;
  const auto nu = static_cast<size_t>(kappa.n_units);
  f.values.assign(at.size() * nu, 0.0);
  for (size_t c = 0; c < at.size(); ++c) {
    double* row = f.values.data() + c * nu;
    double v = 0;
    for (std::int64_t e = at[c] * nq; e < (at[c] + 1) * nq; ++e) {
      const double w = point_volumes[static_cast<size_t>(e)];
      v += w;
      for (auto j = kappa.offsets[static_cast<size_t>(e)]; j < kappa.offsets[static_cast<size_t>(e) + 1]; ++j)
        row[kappa.unit[static_cast<size_t>(j)]] += w * kappa.fraction[static_cast<size_t>(j)];
    }
    for (size_t i = 0; i < nu; ++i) row[i] /= v;
  }
  return f;
}

}  // namespace mumodel::mechanics
