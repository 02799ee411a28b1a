// SPDX-License-Identifier: GPL-3.0-or-later
// Flexible GMRES (Saad 1993, SIAM J. Sci. Comput. 14:461): right-preconditioned GMRES that keeps
// every preconditioned vector z_j = P^-1 v_j and forms x = Z y, so that x needs no further
// application of P^-1. That makes the Arnoldi residual the true residual of K x = b even when P^-1
// is not exactly linear, as a single-precision factor applied to double vectors is not.
#pragma once
#include <functional>

#include "mumodel/mechanics/krylov_tolerance.hpp"
#include "mumodel/mechanics/model.hpp"

namespace mumodel::mechanics {

struct GmresOutcome {
  int iterations = 0;
  bool converged = false;  // least-squares residual <= rtol ||b|| (the true one, up to round-off), x finite
  bool gave_up = false;    // stopped early: the residual's fall so far would not reach rtol in time
};

// x from 0, at most max_iterations Arnoldi steps (no restart: the caller refactorises instead).
// It gives up as soon as `give_up` says the residual's fall cannot reach rtol within
// max_iterations (krylov_tolerance.hpp; the default rule never does).
GmresOutcome flexible_gmres(const SparseMatrix& K,
                            const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& prec,
                            const Eigen::VectorXd& b, double rtol, int max_iterations, Eigen::VectorXd& x,
                            const GiveUpRule& give_up = {});

}  // namespace mumodel::mechanics
