// SPDX-License-Identifier: GPL-3.0-or-later
// Flexible GMRES on K x = b right-preconditioned by P, a held sparse factorisation of an
// earlier tangent (or a single-precision one of K itself); see the header for why. The GMRES
// residual is the true residual of K x = b, so its tolerance is the one Newton asked for.
#include "mumodel/mechanics/reused_factorisation.hpp"

#include <chrono>

#include "mumodel/mechanics/flexible_gmres.hpp"
#include "mumodel/progress.hpp"

namespace mumodel::mechanics {

ReusedFactorisation::ReusedFactorisation(std::unique_ptr<LinearSolver> direct, KrylovOptions opt)
    : direct_(std::move(direct)), opt_(opt) {}

bool ReusedFactorisation::factorise(const SparseMatrix& K) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!analysed_) direct_->analyze(K), analysed_ = true;
  have_factor_ = direct_->factorize(K);
  stale_ = false;
  factor_seconds += seconds_since(t0);
  ++factorisations;
  return have_factor_;
}

bool ReusedFactorisation::gmres(const SparseMatrix& K, const Eigen::VectorXd& b, double rtol,
                                Eigen::VectorXd& x) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto prec = [this](const Eigen::VectorXd& v) { return direct_->solve(v); };
  // The mean rate since the start (recent 1): the budget, krylov_max_iterations, is a few tens of
  // iterations, too few for GMRES to restart or to stall after a good start.
  const GmresOutcome g = flexible_gmres(K, prec, b, rtol, opt_.max_iterations, x, {opt_.give_up_from, 1.0});
  krylov_iterations += g.iterations;
  last_krylov_iterations = g.iterations;
  solve_seconds += seconds_since(t0);
  if (g.converged) {
    stale_ = g.iterations > opt_.refactor_iterations;
    return true;
  }
  ++krylov_failures;
  return false;
}

bool ReusedFactorisation::solve(const SparseMatrix& K, const Eigen::VectorXd& b, double rtol,
                                Eigen::VectorXd& x, bool& refactorised) {
  refactorised = false;
  ++solves;
  last_krylov_iterations = last_failed_iterations = 0;
  last_backend.clear();
  if (opt_.reuse && have_factor_ && !stale_) {
    if (gmres(K, b, rtol, x)) return true;
    last_failed_iterations = last_krylov_iterations;
    last_krylov_iterations = 0;
  }
  refactorised = true;
  const bool ok = factorise(K);
  last_backend = direct_->name();
  if (!ok) return false;
  // An inexact factor of K itself still needs GMRES, but only a few iterations (refinement).
  if (!direct_->exact()) return gmres(K, b, rtol, x);
  const auto t0 = std::chrono::steady_clock::now();
  x = direct_->solve(b);
  solve_seconds += seconds_since(t0);
  return x.allFinite();
}

}  // namespace mumodel::mechanics
