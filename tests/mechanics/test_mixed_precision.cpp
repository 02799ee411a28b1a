// SPDX-License-Identifier: GPL-3.0-or-later
// The single-precision factorisation (newton.factor_precision): only a preconditioner, GMRES in
// double still meets the true-residual tolerance; the config's choice and its refusals; the
// one-column GEMM handed to GEMV is the same product; and whole runs (the musculotendon cuboid
// past its material instability, Cook's membrane in tet4 F-bar patches) reach the equilibrium of
// exact double-precision solves.
#include <gtest/gtest.h>

#include "mech_support.hpp"
#include "mumodel/mechanics/activation.hpp"
#include "mumodel/mechanics/linear_solver.hpp"
#include "mumodel/mechanics/reused_factorisation.hpp"

extern "C" {
void dgemm_(const char*, const char*, const int*, const int*, const int*, const double*, const double*,
            const int*, const double*, const int*, const double*, double*, const int*);
void sgemm_(const char*, const char*, const int*, const int*, const int*, const float*, const float*,
            const int*, const float*, const int*, const float*, float*, const int*);
}

using namespace mech_test;

namespace {

NewtonOptions newton_from(const json& j) {
  Config c(j, "test config");
  return read_newton(c);
}

}  // namespace

TEST(MixedPrecision, SingleFactorIsOnlyAPreconditioner) {
  const SparseMatrix A = laplacian(400, 2.01);  // condition number about 1e3
  const Eigen::VectorXd b = random_vector(400, 3);
  const Eigen::VectorXd ref = Eigen::MatrixXd(A).partialPivLu().solve(b);
  auto s = make_linear_solver(LinearBackend::mumps, NewtonOptions{}.pivot_threshold,
                              FactorPrecision::single_precision);
  EXPECT_FALSE(s->exact());
  EXPECT_TRUE(make_linear_solver(LinearBackend::mumps, NewtonOptions{}.pivot_threshold,
                                 FactorPrecision::double_precision)
                  ->exact());
  s->analyze(A);
  ASSERT_TRUE(s->factorize(A));
  // Float has 24 bits: the solve is good to about 1e-7 times the condition number, not to double.
  const double err = (s->solve(b) - ref).norm() / ref.norm();
  EXPECT_LT(err, 1e-3);
  EXPECT_GT(err, 1e-12);

  // Through ReusedFactorisation every system, also the one just factorised, meets the tolerance.
  KrylovOptions o;
  ReusedFactorisation r(make_linear_solver(LinearBackend::automatic, NewtonOptions{}.pivot_threshold,
                                           FactorPrecision::single_precision),
                        o);
  Eigen::VectorXd x;
  bool refactorised = false;
  ASSERT_TRUE(r.solve(A, b, 1e-12, x, refactorised));
  EXPECT_TRUE(refactorised);
  EXPECT_GT(r.last_krylov_iterations, 0);
  EXPECT_LE((A * x - b).norm() / b.norm(), 1e-12);
  const SparseMatrix A1 = laplacian(400, 2.03);
  ASSERT_TRUE(r.solve(A1, b, 1e-10, x, refactorised));
  EXPECT_FALSE(refactorised);
  EXPECT_LE((A1 * x - b).norm() / b.norm(), 1e-10);
  // Indefinite (eigenvalues from -0.5 to 3.5): single-precision LDL^T with pivoting still serves.
  const SparseMatrix B = laplacian(400, 1.5);
  KrylovOptions direct;
  direct.reuse = false;
  ReusedFactorisation rb(make_linear_solver(LinearBackend::mumps, NewtonOptions{}.pivot_threshold,
                                            FactorPrecision::single_precision),
                         direct);
  ASSERT_TRUE(rb.solve(B, b, 1e-11, x, refactorised));
  EXPECT_LE((B * x - b).norm() / b.norm(), 1e-11);
}

TEST(MixedPrecision, ConfigResolvesAndRefuses) {
  EXPECT_EQ(newton_from(json::object()).factor_precision, FactorPrecision::single_precision);
  EXPECT_EQ(newton_from({{"reuse_factorisation", false}}).factor_precision,
            FactorPrecision::double_precision);
  EXPECT_EQ(newton_from({{"linear_solver", "cholmod"}}).factor_precision, FactorPrecision::double_precision);
  EXPECT_EQ(newton_from({{"linear_solver", "mumps"}, {"factor_precision", "single"}}).factor_precision,
            FactorPrecision::single_precision);
  EXPECT_EQ(newton_from({{"factor_precision", "double"}}).factor_precision,
            FactorPrecision::double_precision);
  // The resolved value is what the effective config (the result's provenance) records.
  Config c(json{{"factor_precision", "auto"}}, "test config");
  read_newton(c);
  EXPECT_EQ(c.effective().at("factor_precision"), "single");
  for (const json& bad : {json{{"factor_precision", "half"}},
                          json{{"factor_precision", "single"}, {"linear_solver", "cholmod"}},
                          json{{"factor_precision", "single"}, {"linear_solver", "umfpack"}}}) {
    try {
      newton_from(bad);
      ADD_FAILURE() << bad.dump() << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("factor_precision"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(make_linear_solver(LinearBackend::cholmod, 1e-3, FactorPrecision::single_precision),
               InputError);
  // "auto" is resolved before a solver is made: single only where the factor is reused anyway
  // and the backend has a single-precision factorisation.
  EXPECT_THROW(make_linear_solver(LinearBackend::mumps, 1e-3, FactorPrecision::automatic),
               std::invalid_argument);
  NewtonOptions o;
  EXPECT_EQ(resolved_factor_precision(o), FactorPrecision::single_precision);
  o.linear_solver = LinearBackend::umfpack;
  EXPECT_EQ(resolved_factor_precision(o), FactorPrecision::double_precision);
  o.linear_solver = LinearBackend::mumps;
  o.krylov.reuse = false;
  EXPECT_EQ(resolved_factor_precision(o), FactorPrecision::double_precision);
  o.factor_precision = FactorPrecision::single_precision;  // given, not resolved
  EXPECT_EQ(resolved_factor_precision(o), FactorPrecision::single_precision);
}

// The forwarding of a one-column GEMM to GEMV against the product written out, for every
// transposition and both precisions; two columns take the library's own GEMM.
TEST(MixedPrecision, OneColumnGemmIsTheProduct) {
  const int m = 7, k = 5, lda = 9, ldb = 6, ldc = 8;
  const Eigen::VectorXd A = random_vector(lda * std::max(m, k), 11), B = random_vector(ldb * k, 12);
  for (const char* ta : {"N", "T"})
    for (const char* tb : {"N", "T"})
      for (const int n : {1, 2}) {
        const bool at = *ta == 'T', bt = *tb == 'T';
        const double alpha = 1.5, beta = -0.5;
        Eigen::VectorXd C0 = random_vector(ldc * n, 13), C = C0;
        dgemm_(ta, tb, &m, &n, &k, &alpha, A.data(), &lda, B.data(), &ldb, &beta, C.data(), &ldc);
        std::vector<float> Af(A.data(), A.data() + A.size()), Bf(B.data(), B.data() + B.size()),
            Cf(C0.data(), C0.data() + C0.size());
        const float alphaf = 1.5f, betaf = -0.5f;
        sgemm_(ta, tb, &m, &n, &k, &alphaf, Af.data(), &lda, Bf.data(), &ldb, &betaf, Cf.data(), &ldc);
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < m; ++i) {
            double sum = 0;
            for (int l = 0; l < k; ++l)
              sum += (at ? A[l + i * lda] : A[i + l * lda]) * (bt ? B[j + l * ldb] : B[l + j * ldb]);
            const double want = alpha * sum + beta * C0[i + j * ldc];
            EXPECT_NEAR(C[i + j * ldc], want, 1e-13) << ta << tb << n;
            EXPECT_NEAR(Cf[i + j * ldc], want, 1e-5) << ta << tb << n;
          }
      }
}

// The musculotendon cuboid ramped to alpha = 1 (past the instability: indefinite tangents, LDL^T
// with pivoting): the single-precision path finds the equilibrium of exact solves. Newton stops
// at residual_rtol 1e-9 here, so the two states agree to 1e-8 (not to round-off: each path stops
// wherever its residual first passes the test).
TEST(MixedPrecision, CuboidMatchesDirectSolves) {
  NewtonOptions single, direct;
  single.residual_rtol = direct.residual_rtol = 1e-9;
  single.factor_precision = FactorPrecision::single_precision;
  direct.krylov.reuse = false;
  direct.factor_precision = FactorPrecision::double_precision;
  const RunOut a = ramped_cuboid(single);
  const RunOut b = ramped_cuboid(direct);
  EXPECT_NEAR(last_force(b.h, "xmax")[0], 30.0, 0.03 * 30.0);  // S_max times the section
  expect_same_equilibrium(a, b, "xmax", 1e-8, 1e-8);
  EXPECT_LT(a.factorisations, b.factorisations);
}

// Cook's membrane with tet4 F-bar patches (nearly incompressible, K/mu about 2500).
TEST(MixedPrecision, CooksMembraneTet4MatchesDirectSolves) {
  const auto [mesh, bc] = cook_membrane(CellType::tet4, 8);
  const Material mat = isotropic(4e4, 0.0, 1e8);
  const ActivationField passive(mesh, nullptr, nullptr, false, 4.0, "", "");
  NewtonOptions single, direct;
  single.factor_precision = FactorPrecision::single_precision;
  direct.krylov.reuse = false;
  direct.factor_precision = FactorPrecision::double_precision;
  const RunOut a = solve(mesh, mat, bc, passive, {0.5, 1.0}, {}, single);
  const RunOut b = solve(mesh, mat, bc, passive, {0.5, 1.0}, {}, direct);
  // The shear load is carried by the clamped edge: 1200 Pa on the 16 x 2 mm right edge.
  const double load = 1200.0 * 16e-3 * 2e-3;
  EXPECT_NEAR(last_force(b.h, "xmin")[1], -load, 1e-6 * load);
  expect_same_equilibrium(a, b, "xmin", 1e-8, 1e-8);
}
