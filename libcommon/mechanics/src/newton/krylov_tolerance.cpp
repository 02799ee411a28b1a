// SPDX-License-Identifier: GPL-3.0-or-later
// Inexact-Newton tolerances (Eisenstat and Walker 1996, with the residual test's own target in
// place of their forcing sequence), and when a Krylov solve is given up.
#include "mumodel/mechanics/krylov_tolerance.hpp"

#include <algorithm>
#include <cmath>

namespace mumodel::mechanics {

double forcing_tolerance(const KrylovOptions& k, double converged, double rhs_norm) {
  if (!(k.forcing > 0) || !(rhs_norm > 0)) return k.rtol;
  return std::max(k.rtol, std::min(1.0, k.forcing * converged / rhs_norm));
}

bool projected_to_miss(const std::vector<double>& residuals, double recent, int max_iterations, double rtol) {
  const int n = static_cast<int>(residuals.size()) - 1;
  if (n <= 0 || n >= max_iterations) return false;
  const int w = std::clamp(static_cast<int>(std::ceil(recent * n)), 1, n);
  // The lowest residual so far, now and w iterations ago: a restarted GMRES recomputes the true
  // residual, which can lie well above the estimate it had reached (10 times with GAMG at 12x3x3),
  // and that jump is no rate of the solve.
  const auto lowest = [&](int k) { return *std::min_element(residuals.begin(), residuals.begin() + k + 1); };
  const double r0 = residuals[0], now = lowest(n), then = lowest(n - w);
  if (!(r0 > 0) || !(now > 0) || !(then > 0)) return false;
  // log of the residual over r0 at max_iterations: now, then the window's rate for the rest.
  const double at_end =
      std::log(now / r0) + static_cast<double>(max_iterations - n) / w * std::log(now / then);
  return at_end > std::log(rtol);
}

bool give_up(const GiveUpRule& rule, const std::vector<double>& residuals, int max_iterations, double rtol) {
  return rule.from > 0 && static_cast<int>(residuals.size()) - 1 >= rule.from &&
         projected_to_miss(residuals, rule.recent, max_iterations, rtol);
}

}  // namespace mumodel::mechanics
