// SPDX-License-Identifier: GPL-3.0-or-later
// GMRES (Eigen's, Householder Arnoldi) on K P^-1 y = b, x = P^-1 y, with P a held sparse
// factorisation of an earlier tangent; see the header for why. Right preconditioning makes the
// GMRES residual the true residual of K x = b, so its tolerance is the one Newton asked for.
// The operator K P^-1 is applied matrix-free through Eigen's documented EigenBase protocol.
#include "mumodel/mechanics/reused_factorisation.hpp"

#include <unsupported/Eigen/IterativeSolvers>
#include <chrono>

#include "mumodel/cli.hpp"

namespace mumodel::mechanics {
namespace {

class RightPreconditioned;

}  // namespace
}  // namespace mumodel::mechanics

namespace Eigen::internal {
template <>
struct traits<mumodel::mechanics::RightPreconditioned> : public traits<Eigen::SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace mumodel::mechanics {
namespace {

class RightPreconditioned : public Eigen::EigenBase<RightPreconditioned> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };
  RightPreconditioned(const SparseMatrix& K, LinearSolver& P) : K_(K), P_(P) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  template <typename Rhs>
  Eigen::Product<RightPreconditioned, Rhs, Eigen::AliasFreeProduct> operator*(
      const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<RightPreconditioned, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }
  // y = K P^-1 x
  void apply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const { y.noalias() = K_ * P_.solve(x); }

 private:
  const SparseMatrix& K_;
  LinearSolver& P_;
};

}  // namespace
}  // namespace mumodel::mechanics

namespace Eigen::internal {
template <typename Rhs>
struct generic_product_impl<mumodel::mechanics::RightPreconditioned, Rhs, SparseShape, DenseShape,
                            GemvProduct>
    : generic_product_impl_base<mumodel::mechanics::RightPreconditioned, Rhs,
                                generic_product_impl<mumodel::mechanics::RightPreconditioned, Rhs>> {
  template <typename Dest>
  static void scaleAndAddTo(Dest& dst, const mumodel::mechanics::RightPreconditioned& op, const Rhs& rhs,
                            const double& alpha) {
    Eigen::VectorXd y;
    op.apply(rhs, y);
    dst.noalias() += alpha * y;
  }
};
}  // namespace Eigen::internal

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

bool ReusedFactorisation::gmres(const SparseMatrix& K, const Eigen::VectorXd& b, double rtol, Eigen::VectorXd& x) {
  const auto t0 = std::chrono::steady_clock::now();
  const RightPreconditioned op(K, *direct_);
  Eigen::GMRES<RightPreconditioned, Eigen::IdentityPreconditioner> gmres;
  gmres.set_restart(opt_.max_iterations);
  gmres.setMaxIterations(opt_.max_iterations);
  gmres.setTolerance(rtol);
  gmres.compute(op);
  const Eigen::VectorXd y = gmres.solveWithGuess(b, Eigen::VectorXd::Zero(b.size()));
  x = direct_->solve(y);
  krylov_iterations += gmres.iterations();
  last_krylov_iterations = static_cast<int>(gmres.iterations());
  solve_seconds += seconds_since(t0);
  if (gmres.info() == Eigen::Success && x.allFinite()) {
    stale_ = gmres.iterations() > opt_.refactor_iterations;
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
