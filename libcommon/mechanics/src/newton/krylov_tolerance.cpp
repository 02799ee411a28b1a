// SPDX-License-Identifier: GPL-3.0-or-later
// Inexact-Newton tolerances (Eisenstat and Walker 1996, with the residual test's own target in
// place of their forcing sequence).
#include "mumodel/mechanics/krylov_tolerance.hpp"

#include <algorithm>
#include <cmath>

namespace mumodel::mechanics {

double forcing_tolerance(const KrylovOptions& k, double converged, double rhs_norm) {
  if (!(k.forcing > 0) || !(rhs_norm > 0)) return k.rtol;
  return std::max(k.rtol, std::min(1.0, k.forcing * converged / rhs_norm));
}

bool projected_to_miss(double reduction, int iterations, int max_iterations, double rtol) {
  if (iterations <= 0 || iterations >= max_iterations) return false;
  return static_cast<double>(max_iterations) / iterations * std::log(reduction) > std::log(rtol);
}

}  // namespace mumodel::mechanics
