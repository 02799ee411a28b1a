// SPDX-License-Identifier: GPL-3.0-or-later
// The linear solver backends on matrices with known answers (a dense LU of the same matrix), the
// indefinite case that needs LDL^T, and the reused factorisation: GMRES meets the true-residual
// tolerance it is given, and refactorises when it cannot or was slow.
#include <gtest/gtest.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <map>
#include <random>

#include "mech_support.hpp"
#include "mumodel/mechanics/linear_solver.hpp"
#include "mumodel/mechanics/reused_factorisation.hpp"
#include "mumodel/mechanics/solver.hpp"

using namespace mumodel::mechanics;
using mech_test::laplacian;
using mech_test::random_vector;

namespace {

double relative_residual(const SparseMatrix& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  return (A * x - b).norm() / b.norm();
}

ReusedFactorisation reusing(int max_iterations, int refactor_iterations) {
  KrylovOptions o;
  o.reuse = true;
  o.max_iterations = max_iterations;
  o.refactor_iterations = refactor_iterations;
  return ReusedFactorisation(make_linear_solver(LinearBackend::automatic, NewtonOptions{}.pivot_threshold),
                             o);
}

}  // namespace

TEST(LinearSolvers, EveryBackendSolvesAnSpdSystem) {
  const SparseMatrix A = laplacian(300, 2.5);
  const Eigen::VectorXd b = random_vector(300);
  const Eigen::VectorXd ref = Eigen::MatrixXd(A).partialPivLu().solve(b);
  for (const auto& [name, backend] : kLinearBackends) {
    auto s = make_linear_solver(backend, NewtonOptions{}.pivot_threshold);
    s->analyze(A);
    ASSERT_TRUE(s->factorize(A)) << name;
    EXPECT_LT((s->solve(b) - ref).norm() / ref.norm(), 1e-12) << name;
  }
}

TEST(LinearSolvers, IndefiniteSystemNeedsLdlt) {
  const SparseMatrix A = laplacian(300, 1.5);  // eigenvalues from -0.5 to 3.5
  const Eigen::VectorXd b = random_vector(300);
  const Eigen::VectorXd ref = Eigen::MatrixXd(A).partialPivLu().solve(b);
  auto chol = make_linear_solver(LinearBackend::cholmod, NewtonOptions{}.pivot_threshold);
  chol->analyze(A);
  EXPECT_FALSE(chol->factorize(A));
  auto mumps = make_linear_solver(LinearBackend::mumps, NewtonOptions{}.pivot_threshold);
  mumps->analyze(A);
  ASSERT_TRUE(mumps->factorize(A));
  EXPECT_LT((mumps->solve(b) - ref).norm() / ref.norm(), 1e-10);
  // auto: Cholesky fails, LDL^T solves, and it stays with LDL^T (its mode) for the next matrix.
  auto a = make_linear_solver(LinearBackend::automatic, NewtonOptions{}.pivot_threshold);
  a->analyze(A);
  ASSERT_TRUE(a->factorize(A));
  EXPECT_EQ(a->name(), "auto: mumps");
  EXPECT_EQ(a->mode(), 1);
  EXPECT_LT((a->solve(b) - ref).norm() / ref.norm(), 1e-10);
  const SparseMatrix S = laplacian(300, 2.5);
  ASSERT_TRUE(a->factorize(S));
  EXPECT_EQ(a->name(), "auto: mumps");
  EXPECT_LT(relative_residual(S, a->solve(b), b), 1e-12);
  // A restored mode 0 goes back to Cholesky.
  a->set_mode(0);
  ASSERT_TRUE(a->factorize(S));
  EXPECT_EQ(a->name(), "auto: cholmod");
}

TEST(LinearSolvers, SingularMatrixIsReportedNotSolved) {
  SparseMatrix A = laplacian(50, 2.0);
  A.coeffRef(0, 0) = 1.0,
                A.coeffRef(49, 49) = 1.0;  // the pure-Neumann Laplacian: constants in its null space
  for (const auto& [name, backend] :
       {std::pair{"cholmod", LinearBackend::cholmod}, std::pair{"mumps", LinearBackend::mumps}}) {
    auto s = make_linear_solver(backend, NewtonOptions{}.pivot_threshold);
    s->analyze(A);
    EXPECT_FALSE(s->factorize(A)) << name;
  }
}

TEST(ReusedFactorisation, GmresMeetsTheTrueResidualTolerance) {
  ReusedFactorisation r = reusing(40, 40);
  const Eigen::VectorXd b = random_vector(400);
  const SparseMatrix K0 = laplacian(400, 2.5);
  Eigen::VectorXd x;
  bool refactorised = false;
  ASSERT_TRUE(r.solve(K0, b, 1e-10, x, refactorised));
  EXPECT_TRUE(refactorised);  // nothing held yet
  EXPECT_LT(relative_residual(K0, x, b), 1e-13);
  // A nearby matrix: GMRES with the held factorisation, to the asked tolerance of the true residual.
  const SparseMatrix K1 = laplacian(400, 2.6);
  for (double tol : {1e-4, 1e-8, 1e-11}) {
    ASSERT_TRUE(r.solve(K1, b, tol, x, refactorised));
    EXPECT_FALSE(refactorised);
    EXPECT_GT(r.last_krylov_iterations, 0);
    EXPECT_LE(relative_residual(K1, x, b), tol * 1.0001) << tol;
  }
  EXPECT_EQ(r.factorisations, 1);
}

TEST(ReusedFactorisation, RefactorisesWhenGmresFailsOrWasSlow) {
  ReusedFactorisation r = reusing(3, 1);
  const Eigen::VectorXd b = random_vector(400);
  Eigen::VectorXd x;
  bool refactorised = false;
  ASSERT_TRUE(r.solve(laplacian(400, 2.5), b, 1e-10, x, refactorised));
  // Far from the held one: 3 iterations are not enough, so it refactorises and solves directly.
  const SparseMatrix far = laplacian(400, 2.02);
  ASSERT_TRUE(r.solve(far, b, 1e-10, x, refactorised));
  EXPECT_TRUE(refactorised);
  EXPECT_EQ(r.krylov_failures, 1);
  EXPECT_LT(relative_residual(far, x, b), 1e-12);
  // Converged in 2 or 3 iterations (more than refactor_iterations): the next system refactorises.
  ASSERT_TRUE(r.solve(laplacian(400, 2.0201), b, 1e-5, x, refactorised));
  EXPECT_FALSE(refactorised);
  ASSERT_GT(r.last_krylov_iterations, 1);
  EXPECT_TRUE(r.stale());
  ASSERT_TRUE(r.solve(laplacian(400, 2.0201), b, 1e-5, x, refactorised));
  EXPECT_TRUE(refactorised);
  EXPECT_FALSE(r.stale());
}

// The direct path's reused factor (the one-process tool's default) where GMRES cannot finish:
// the factor of a well-conditioned Laplacian (diagonal 4) reused for one near singularity
// (diagonal 2.0001): the preconditioned spectrum (2.0001 - 2 cos t) / (4 - 2 cos t) spans about
// 8e-5 to 0.67, some 1000 iterations to 1e-10, so 100 do not reach it (checked with give_up_from
// 0, which spends all 100). With give_up_from 5 the attempt stops after at most a tenth of them
// and the tangent is refactorised at once: the same exact solution. A nearby matrix converges in
// the same iterations whether or not the test watches.
TEST(ReusedFactorisation, HopelessReuseIsGivenUpBeforeMaxIterations) {
  const Eigen::VectorXd b = random_vector(400);
  const SparseMatrix held = laplacian(400, 4.0), hopeless = laplacian(400, 2.0001),
                     near = laplacian(400, 4.04);
  std::map<int, int> failed, near_its;
  for (int from : {0, 5}) {
    KrylovOptions o;
    o.max_iterations = 100;
    o.refactor_iterations = 100;
    o.give_up_from = from;
    ReusedFactorisation r(make_linear_solver(LinearBackend::automatic, NewtonOptions{}.pivot_threshold), o);
    Eigen::VectorXd x;
    bool refactorised = false;
    ASSERT_TRUE(r.solve(held, b, 1e-10, x, refactorised));
    ASSERT_TRUE(r.solve(near, b, 1e-10, x, refactorised));
    EXPECT_FALSE(refactorised) << from;
    EXPECT_LE(relative_residual(near, x, b), 1e-10 * 1.0001) << from;
    near_its[from] = r.last_krylov_iterations;
    ASSERT_TRUE(r.solve(hopeless, b, 1e-10, x, refactorised));
    EXPECT_TRUE(refactorised) << from;
    EXPECT_EQ(r.krylov_failures, 1) << from;
    EXPECT_LT(relative_residual(hopeless, x, b), 1e-12) << from;
    failed[from] = r.last_failed_iterations;
  }
  std::printf("failed attempt: %d GMRES iterations watched, %d not\n", failed[5], failed[0]);
  EXPECT_EQ(failed[0], 100);
  EXPECT_GE(failed[5], 5);
  EXPECT_LE(failed[5], 10);
  EXPECT_EQ(near_its[5], near_its[0]);
  EXPECT_GT(near_its[0], 1);
}

TEST(ReusedFactorisation, WithoutReuseEverySystemIsFactorised) {
  KrylovOptions direct;
  direct.reuse = false;
  ReusedFactorisation r(make_linear_solver(LinearBackend::cholmod, NewtonOptions{}.pivot_threshold), direct);
  const Eigen::VectorXd b = random_vector(100);
  Eigen::VectorXd x;
  bool refactorised = false;
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(r.solve(laplacian(100, 2.5 + 0.1 * k), b, 1e-2, x, refactorised));
    EXPECT_TRUE(refactorised);
    EXPECT_LT(relative_residual(laplacian(100, 2.5 + 0.1 * k), x, b), 1e-13);
  }
  EXPECT_EQ(r.factorisations, 3);
  EXPECT_EQ(r.krylov_iterations, 0);
}

namespace {
// The order CHOLMOD's 32-bit supernodal analysis chooses with the same methods (Eigen's wrapper).
class SupernodalOrder : public Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> {
 public:
  explicit SupernodalOrder(const SparseMatrix& A) {
    cholmod().nmethods = 2;
    cholmod().method[0].ordering = CHOLMOD_AMD;
    cholmod().method[1].ordering = CHOLMOD_METIS;
    analyzePattern(A);
  }
  std::vector<int> perm() const {
    const int* p = static_cast<const int*>(m_cholmodFactor->Perm);
    return std::vector<int>(p, p + m_cholmodFactor->n);
  }
};
}  // namespace

// The 64-bit simplicial ordering (which also orders factors past 2^31 entries) is the one the
// 32-bit supernodal analysis finds, on the tangent of the musculotendon cuboid (METIS wins) and a
// tridiagonal matrix (no fill either way).
TEST(LinearSolvers, FillReducingOrderIsCholmodsSupernodalChoice) {
  const auto [mesh, bc] = mech_test::musculotendon_cuboid({8, 4, 4});
  Model model(mesh, mech_test::default_material(), ElementOptions{});
  Eigen::VectorXd u = Eigen::VectorXd::Zero(model.n_dof()), f;
  SparseMatrix K;
  ASSERT_TRUE(model.assemble(u, f, &K));
  for (const SparseMatrix& A : {K, laplacian(200, 2.0)}) {
    const std::vector<int> perm = fill_reducing_order(A);
    EXPECT_EQ(perm, SupernodalOrder(A).perm()) << A.rows() << " unknowns";
    std::vector<int> sorted = perm;
    std::sort(sorted.begin(), sorted.end());
    for (int k = 0; k < A.rows(); ++k) ASSERT_EQ(sorted[static_cast<size_t>(k)], k);
  }
}
