// SPDX-License-Identifier: GPL-3.0-or-later
// How accurately each Newton system (Eq. 1's linearisation) is solved; shared by the one-process
// and PETSc systems.
#pragma once
#include <vector>

#include "mumodel/mechanics/reused_factorisation.hpp"

namespace mumodel::mechanics {

// The relative residual a Newton system with right-hand side norm `rhs_norm` is solved to when
// the attempt converges at the residual `converged` [N]: forcing x converged / rhs_norm, between
// rtol and 1 (inexact Newton: the linear error stays a fraction of what the residual test
// accepts, so the converged state is as accurate as with exact solves).
double forcing_tolerance(const KrylovOptions& k, double converged, double rhs_norm);

// When a Krylov solve is given up before its iteration budget: from iteration `from` on (0:
// never), as soon as the rate of its latest iterations, the fraction `recent` of those so far,
// says that it cannot reach its tolerance within the budget (projected_to_miss).
struct GiveUpRule {
  int from = 0;
  double recent = 1.0;
};

// Whether a Krylov solve whose residual norms from its start (iteration 0) to iteration n are
// `residuals` (n + 1 values) would still be above rtol x residuals[0] after `max_iterations` if it
// went on from its residual now at its mean reduction per iteration over its last
// ceil(recent x n) iterations (recent 1: the mean rate since the start), "residual" meaning the
// lowest one so far (a restart's true residual can lie above GMRES's estimate). A solve projected to miss
// would fail anyway (GMRES's rate improves as its Krylov space captures the extreme eigenvalues).
// The recent rate, not the mean since the start: GMRES on a nearly indefinite operator can crawl
// for its first tens of iterations until its space holds the soft modes and then converge (the
// mean condemns it), and a solve that went well can stall for good (the mean lets it run on for
// hundreds of iterations). A fraction of the solve, not a fixed count: a restarted GMRES
// stalls for some iterations after each restart and then goes on at its former rate.
bool projected_to_miss(const std::vector<double>& residuals, double recent, int max_iterations, double rtol);

// The rule applied at the last iteration of `residuals`.
bool give_up(const GiveUpRule& rule, const std::vector<double>& residuals, int max_iterations, double rtol);

}  // namespace mumodel::mechanics
