// SPDX-License-Identifier: GPL-3.0-or-later
// Inexact Newton (krylov_forcing): the tolerance each Newton system is solved to, the staleness
// limit of a reused factor, and that the looser solves find the exact solves' equilibrium.
#include <gtest/gtest.h>

#include <cmath>

#include "mech_support.hpp"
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

TEST(KrylovTolerance, RefactorLimitScalesWithTheDecadesAsked) {
  KrylovOptions k;  // rtol 1e-10, refactor_iterations 20
  EXPECT_DOUBLE_EQ(refactor_limit(k, 1e-10), 20.0);
  EXPECT_NEAR(refactor_limit(k, 1e-5), 10.0, 1e-12);  // half the decades, half the iterations
  EXPECT_NEAR(refactor_limit(k, 1e-2), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(refactor_limit(k, 1e-12), 20.0);  // tighter than rtol: never more
  k.rtol = 0;
  EXPECT_DOUBLE_EQ(refactor_limit(k, 1e-5), 20.0);
}

// The musculotendon cuboid ramped to alpha = 1 (indefinite tangents past alpha of about 0.8):
// with the single-precision factor reused, the forcing solves find the equilibrium that solves
// to krylov_rtol find, to Newton's own tolerance, with fewer Krylov iterations.
TEST(KrylovTolerance, LooseSolvesFindTheSameEquilibrium) {
  NewtonOptions loose, tight;
  tight.krylov.forcing = 0;
  const RunOut a = ramped_cuboid(loose);
  const RunOut b = ramped_cuboid(tight);
  std::printf("Krylov iterations: forcing %g %ld, forcing 0 %ld\n", loose.krylov.forcing, a.krylov_iterations,
              b.krylov_iterations);
  expect_same_equilibrium(a, b, "xmax", 1e-8, 1e-8);
  EXPECT_LT(a.krylov_iterations, b.krylov_iterations);
}
