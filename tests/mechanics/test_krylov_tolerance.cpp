// SPDX-License-Identifier: GPL-3.0-or-later
// Inexact Newton (krylov_forcing): the tolerance each Newton system is solved to, that the looser
// solves find the exact solves' equilibrium, and GMRES giving up on a solve it cannot finish.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "mech_support.hpp"
#include "mumodel/mechanics/flexible_gmres.hpp"
#include "mumodel/mechanics/krylov_tolerance.hpp"

using namespace mumodel;
using namespace mumodel::mechanics;
using namespace mech_test;

TEST(KrylovTolerance, ForcingIsTheResidualTestsTargetOverTheRightHandSide) {
  KrylovOptions k;  // rtol 1e-10
  k.forcing = 0.1;
  // Newton converges at 1e-9 N, the system's right-hand side is 1e-4 N: 0.1 * 1e-9 / 1e-4.
  EXPECT_DOUBLE_EQ(forcing_tolerance(k, 1e-9, 1e-4), 1e-6);
  // Never tighter than rtol (a large right-hand side), never above 1 (one just above the target).
  EXPECT_DOUBLE_EQ(forcing_tolerance(k, 1e-9, 1e3), 1e-10);
  EXPECT_DOUBLE_EQ(forcing_tolerance(k, 1e-9, 1e-11), 1.0);
  // forcing 0, or nothing to solve: rtol.
  k.forcing = 0;
  EXPECT_DOUBLE_EQ(forcing_tolerance(k, 1e-9, 1e-4), 1e-10);
  k.forcing = 0.1;
  EXPECT_DOUBLE_EQ(forcing_tolerance(k, 1e-9, 0.0), 1e-10);
}

namespace {

// A residual history from 1: `its` iterations at each reduction factor per iteration, in turn.
std::vector<double> history(std::initializer_list<std::pair<int, double>> pieces) {
  std::vector<double> r{1.0};
  for (const auto& [its, factor] : pieces)
    for (int k = 0; k < its; ++k) r.push_back(r.back() * factor);
  return r;
}

}  // namespace

// The projection that gives a solve up, by hand. The mean rate since the start (recent 1): a
// residual down to 1e-2 in 10 iterations goes on to (1e-2)^10 = 1e-20 at 100, below 1e-10; down
// to 0.5 it reaches 0.5^10 = 9.8e-4 only; 1e-1 in 10 projects to 1e-10 at 100 exactly, not a miss
// for rtol 1e-10 and a miss for 1e-11. Nothing is projected before the first iteration or at
// max_iterations.
TEST(KrylovTolerance, GiveUpProjectsTheMeanRateToMaxIterations) {
  const double r2 = std::pow(1e-2, 0.1), half = std::pow(0.5, 0.1), r1 = std::pow(1e-1, 0.1);
  EXPECT_FALSE(projected_to_miss(history({{10, r2}}), 1.0, 100, 1e-10));
  EXPECT_TRUE(projected_to_miss(history({{10, half}}), 1.0, 100, 1e-10));
  EXPECT_FALSE(projected_to_miss(history({{10, r1}}), 1.0, 100, 1.0001e-10));
  EXPECT_TRUE(projected_to_miss(history({{10, r1}}), 1.0, 100, 0.9999e-11));
  EXPECT_TRUE(projected_to_miss(history({{50, 1.0}}), 1.0, 1000, 1e-8));  // no progress at all
  EXPECT_FALSE(projected_to_miss(history({}), 1.0, 100, 1e-10));
  EXPECT_FALSE(projected_to_miss(history({{100, half}}), 1.0, 100, 1e-10));
}

// The recent rate (the latest half of the iterations), by hand, where it and the mean part:
// - a crawl, then progress: 10 iterations without progress, 10 halving, to 0.5^10 = 9.8e-4. The
//   mean rate to 60 projects (9.8e-4)^3 = 9.3e-10, above 1e-10: given up; the latest 10 project
//   9.8e-4 x 0.5^40 = 8.9e-16: not;
// - a good start, then a stall: 10 iterations at 0.25, to 9.5e-7, then 20 without progress. The
//   mean to 1000 projects (9.5e-7)^(1000/30), far below 1e-10: it goes on; the latest 15 have no
//   progress, so it stays at 9.5e-7: given up;
// - a restarted GMRES's stall: 200 iterations at 0.97, 20 without progress, rtol 1e-5 (reached at
//   0.97^378 if the rate comes back). The last 20 alone project a miss (0.97^200 = 2.3e-3);
//   the latest half, 110, falls by 0.97^90 and projects 0.97^(200 + 780 x 90 / 110) = 8e-12.
// - the same with a restart's true residual above GMRES's estimate (below);
// and give_up() tests from iteration `from` on only, never with from 0.
TEST(KrylovTolerance, GiveUpProjectsTheRecentRateToMaxIterations) {
  const auto crawl = history({{10, 1.0}, {10, 0.5}});
  EXPECT_TRUE(projected_to_miss(crawl, 1.0, 60, 1e-10));
  EXPECT_FALSE(projected_to_miss(crawl, 0.5, 60, 1e-10));
  const auto stall = history({{10, 0.25}, {20, 1.0}});
  EXPECT_FALSE(projected_to_miss(stall, 1.0, 1000, 1e-10));
  EXPECT_TRUE(projected_to_miss(stall, 0.5, 1000, 1e-10));
  const auto restart = history({{200, 0.97}, {20, 1.0}});
  EXPECT_TRUE(projected_to_miss(restart, 20.0 / 220, 1000, 1e-5));
  EXPECT_FALSE(projected_to_miss(restart, 0.5, 1000, 1e-5));
  // The restart's true residual 10 times above the estimate, then 10 iterations at 0.97: from the
  // lowest residual, 0.97^200, at the rate since iteration 105 it projects 0.97^(200 + 789 x 95 /
  // 106) = 1e-12; from the residual after the jump it would project 10 x 0.97^210 x (10 x
  // 0.97^105)^(789 / 106) = 2.1e-5, a miss.
  EXPECT_FALSE(projected_to_miss(history({{200, 0.97}, {1, 10.0}, {10, 0.97}}), 0.5, 1000, 1e-5));
  EXPECT_TRUE(give_up({30, 0.5}, stall, 1000, 1e-10));
  EXPECT_FALSE(give_up({31, 0.5}, stall, 1000, 1e-10));
  EXPECT_FALSE(give_up({0, 0.5}, stall, 1000, 1e-10));
}

// The musculotendon cuboid ramped to alpha = 1 (indefinite tangents past alpha of about 0.8):
// with the single-precision factor reused, the forcing solves find the equilibrium that solves
// to krylov_rtol find, to ten times Newton's own tolerance (residual_rtol 1e-9), with fewer Krylov
// iterations.
TEST(KrylovTolerance, LooseSolvesFindTheSameEquilibrium) {
  NewtonOptions loose, tight;
  loose.residual_rtol = tight.residual_rtol = 1e-9;
  tight.krylov.forcing = 0;
  const RunOut a = ramped_cuboid(loose);
  const RunOut b = ramped_cuboid(tight);
  std::printf("Krylov iterations: forcing %g %ld, forcing 0 %ld\n", loose.krylov.forcing, a.krylov_iterations,
              b.krylov_iterations);
  expect_same_equilibrium(a, b, "xmax", 1e-8, 1e-8);
  EXPECT_LT(a.krylov_iterations, b.krylov_iterations);
}

// GMRES gives up only on a solve it would not finish: the Laplacian of condition about 1e3 with
// no preconditioner cannot reach 1e-10 in 25 iterations (checked without giving up), and the
// mean reduction of its first 5 iterations, continued, says so at iteration 5. A good
// preconditioner (the inverse of a nearby matrix) converges with the same iterations either way.
TEST(KrylovTolerance, GmresGivesUpOnlyOnSolvesItCannotFinish) {
  const SparseMatrix K = laplacian(400, 2.01);
  const Eigen::VectorXd b = random_vector(400, 5);
  const auto none = [](const Eigen::VectorXd& v) { return v; };
  Eigen::VectorXd x;
  const GmresOutcome all = flexible_gmres(K, none, b, 1e-10, 25, x);
  EXPECT_FALSE(all.converged);
  EXPECT_EQ(all.iterations, 25);
  const GmresOutcome early = flexible_gmres(K, none, b, 1e-10, 25, x, {5, 1.0});
  EXPECT_FALSE(early.converged);
  EXPECT_TRUE(early.gave_up);
  EXPECT_EQ(early.iterations, 5);

  const Eigen::MatrixXd near_inverse = Eigen::MatrixXd(laplacian(400, 2.05)).inverse();
  const auto good = [&](const Eigen::VectorXd& v) { return Eigen::VectorXd(near_inverse * v); };
  const GmresOutcome plain = flexible_gmres(K, good, b, 1e-10, 25, x);
  const GmresOutcome watched = flexible_gmres(K, good, b, 1e-10, 25, x, {5, 1.0});
  ASSERT_TRUE(plain.converged);
  EXPECT_TRUE(watched.converged);
  EXPECT_FALSE(watched.gave_up);
  EXPECT_EQ(watched.iterations, plain.iterations);
  EXPECT_LE((K * x - b).norm() / b.norm(), 1e-10 * 1.0001);
}

namespace {

// block diag(D, P): D diagonal with n_d values evenly in [1, 2) (GMRES's rate on it alone is about
// (sqrt 2 - 1) / (sqrt 2 + 1) = 0.17 per iteration); P the cyclic shift of order n_p (P e_i =
// e_i+1), whose GMRES residual from e_1 does not fall at all before iteration n_p: for a
// polynomial p of degree below n_p with p(0) = 1, |p(P) e_1| >= 1. b is 1 on D and `weight` x e_1
// on P.
struct ShiftBlock {
  SparseMatrix K;
  Eigen::VectorXd b;
};
ShiftBlock shift_block(int n_d, int n_p, double weight) {
  ShiftBlock s;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n_d; ++i) t.emplace_back(i, i, 1.0 + static_cast<double>(i) / n_d);
  for (int i = 0; i < n_p; ++i) t.emplace_back(n_d + (i + 1) % n_p, n_d + i, 1.0);
  s.K.resize(n_d + n_p, n_d + n_p);
  s.K.setFromTriplets(t.begin(), t.end());
  s.b = Eigen::VectorXd::Zero(n_d + n_p);
  s.b.head(n_d).setOnes();
  s.b[n_d] = weight;
  return s;
}

}  // namespace

// A stall for good: the shift block of order 400 > max_iterations 300 at 2e-3 of the right-hand
// side, so no solve reaches 1e-10 (the residual stays above 2e-3). The latest half's rate gives it
// up at once, at its first test (iteration 20: D is solved by then and the residual barely
// moves); the mean rate since the start only once r_n^(300 / n) rises above 1e-10, by
// iteration 300 ln(2e-3) / ln(1e-10) = 81 at the latest, and not before iteration 40.
TEST(KrylovTolerance, StalledGmresIsGivenUpAtOnceWithTheRecentRate) {
  const ShiftBlock s = shift_block(400, 400, 2e-3 * std::sqrt(400.0));
  const auto none = [](const Eigen::VectorXd& v) { return v; };
  Eigen::VectorXd x;
  const GmresOutcome recent = flexible_gmres(s.K, none, s.b, 1e-10, 300, x, {20, 0.5});
  const GmresOutcome mean = flexible_gmres(s.K, none, s.b, 1e-10, 300, x, {20, 1.0});
  std::printf("given up after %d iterations (recent rate), %d (mean rate)\n", recent.iterations,
              mean.iterations);
  EXPECT_TRUE(recent.gave_up);
  EXPECT_EQ(recent.iterations, 20);
  EXPECT_TRUE(mean.gave_up);
  EXPECT_GT(mean.iterations, 40);
  EXPECT_LE(mean.iterations, 81);
}

// A crawl, then convergence (as GMRES on a nearly indefinite tangent with exact subdomain solves,
// docs/parallel.md): the shift block of order 16 at the weight of D holds the residual at about
// 0.73 until iteration 16, and then the solve converges to 1e-8 within some 15 iterations. At its
// first test (iteration 20, residual about 0.05) the mean rate, continued to 100, would miss 1e-8
// and gives the solve up; the latest half's rate (since iteration 10) does not, and the solve
// converges with the iterations of one nobody watches. A slow but steady solve (the Laplacian of
// condition about 400, some 240 iterations at 0.9 to 1e-10) is given up by neither.
TEST(KrylovTolerance, CrawlingOrSlowGmresIsNotGivenUpWithTheRecentRate) {
  const ShiftBlock s = shift_block(400, 16, std::sqrt(400.0));
  const auto none = [](const Eigen::VectorXd& v) { return v; };
  Eigen::VectorXd x;
  const GmresOutcome plain = flexible_gmres(s.K, none, s.b, 1e-8, 100, x);
  ASSERT_TRUE(plain.converged);
  EXPECT_GT(plain.iterations, 20);
  EXPECT_LT(plain.iterations, 40);
  const GmresOutcome mean = flexible_gmres(s.K, none, s.b, 1e-8, 100, x, {20, 1.0});
  EXPECT_TRUE(mean.gave_up);
  EXPECT_EQ(mean.iterations, 20);
  const GmresOutcome recent = flexible_gmres(s.K, none, s.b, 1e-8, 100, x, {20, 0.5});
  std::printf("crawl: converged in %d iterations (recent rate), given up at %d (mean rate)\n",
              recent.iterations, mean.iterations);
  EXPECT_TRUE(recent.converged);
  EXPECT_EQ(recent.iterations, plain.iterations);
  EXPECT_LE((s.K * x - s.b).norm() / s.b.norm(), 1e-8 * 1.0001);

  const SparseMatrix L = laplacian(400, 2.01);
  const Eigen::VectorXd b = random_vector(400, 5);
  const GmresOutcome slow = flexible_gmres(L, none, b, 1e-10, 400, x);
  ASSERT_TRUE(slow.converged);
  EXPECT_GT(slow.iterations, 100);
  for (double r : {0.5, 1.0}) {
    const GmresOutcome watched = flexible_gmres(L, none, b, 1e-10, 400, x, {20, r});
    EXPECT_FALSE(watched.gave_up) << r;
    EXPECT_EQ(watched.iterations, slow.iterations) << r;
  }
}
