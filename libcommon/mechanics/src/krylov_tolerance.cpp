// SPDX-License-Identifier: GPL-3.0-or-later
// Inexact-Newton tolerances (Eisenstat and Walker 1996, with the residual test's own target in
// place of their forcing sequence) and the staleness limit of a reused factorisation.
#include "mumodel/mechanics/krylov_tolerance.hpp"

#include <algorithm>
#include <cmath>

namespace mumodel::mechanics {

double forcing_tolerance(const KrylovOptions& k, double converged, double rhs_norm) {
  if (!(k.forcing > 0) || !(rhs_norm > 0)) return k.rtol;
  return std::max(k.rtol, std::min(1.0, k.forcing * converged / rhs_norm));
}

// With a fixed preconditioner GMRES's residual falls about geometrically, so the iterations
// allowed scale with the decades asked of the solve.
double refactor_limit(const KrylovOptions& k, double rtol) {
  if (!(k.rtol > 0) || !(rtol < 1) || rtol <= k.rtol) return k.refactor_iterations;
  return k.refactor_iterations * std::log(rtol) / std::log(k.rtol);
}

}  // namespace mumodel::mechanics
