// SPDX-License-Identifier: GPL-3.0-or-later
// Verification against independently derived values: stress-free state, homogeneous uniaxial
// stretch (lateral stretch from a scalar root find here), isometric S_max * area, two halves,
// objectivity under a rigid rotation, quadratic Newton convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mech_support.hpp"
#include "mumodel/mechanics/activation.hpp"

using namespace mech_test;

namespace {

// Eqs. 2-4 written out for F = diag(l, m, m) with fibres along x, independently of the code
// under test: S_yy (lateral) and S_xx (axial) of the second Piola-Kirchhoff stress.
struct Uniaxial {
  Material mat;
  double alpha;
  double S(double l, double m, bool axial) const {
    const TissueParams& t = mat.muscle;
    const double d = 2 * (t.c1 + 2 * t.c2), J = l * m * m, I1 = l * l + 2 * m * m;
    const double c = axial ? l * l : m * m;
    double s = 2 * ((t.c1 + I1 * t.c2) - t.c2 * c + (mat.penalty * J * (J - 1) - d / 2) / c);
    if (axial) {
      const double x = l * l - 1;
      if (x > 0) s += 2 * t.c3 * t.c4 * std::pow(x, t.c4 - 1) + 2 * t.c5 * t.c6 * std::pow(x, t.c6 - 1);
      const double r = l / mat.lambda_opt - 1;
      const double fl = r < 0 ? std::exp(-std::pow(-r / mat.w_asc, mat.v_asc))
                              : std::exp(-std::pow(r / mat.w_dsc, mat.v_dsc));
      s += mat.s_max * alpha * fl / (l * l);
    }
    return s;
  }
  // Lateral stretch with S_yy = 0 by bisection, then the nominal axial stress l * S_xx.
  double nominal_axial(double l) const {
    double lo = 0.5, hi = 1.5;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (S(l, mid, false) > 0 ? hi : lo) = mid;
    }
    return l * S(l, 0.5 * (lo + hi), true);
  }
};

Kappa halves_kappa(const Mesh& mesh, double y_split, int axis = 1) {
  Kappa k = quadrature_kappa(mesh, 2);
  for (Eigen::Index e = 0; e < k.points.rows(); ++e) {
    k.unit.push_back(k.points(e, axis) < y_split ? 0 : 1);
    k.fraction.push_back(1.0);
    k.count.push_back(1);
    k.offsets.push_back(static_cast<std::int64_t>(k.unit.size()));
  }
  return k;
}

std::vector<double> grid(int n) {
  std::vector<double> t;
  for (int i = 1; i <= n; ++i) t.push_back(double(i) / n);
  return t;
}

}  // namespace

TEST(Verification, StressFreeReference) {
  Mesh mesh = box(CellType::hex8, Vec3(0.02, 0.01, 0.01), {2, 2, 2});
  Model model(mesh, default_material(), {});
  Eigen::VectorXd u = Eigen::VectorXd::Zero(model.n_dof()), f;
  SparseMatrix K = model.pattern();
  ASSERT_TRUE(model.assemble(u, f, &K));
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-12);
  // And through the solver: zero displacement, zero activation gives zero reaction.
  Boundary bc;
  for (int k = 0; k < 3; ++k) bc.dirichlet.push_back(fix(mesh, "xmin", k));
  bc.reactions.push_back(reaction(mesh, "xmin"));
  ActivationField passive(mesh, nullptr, nullptr, false, 4.0, "", "");
  RunOut r = solve(mesh, default_material(), bc, passive, {0.0, 1.0});
  EXPECT_LT(last_force(r.h, "xmin").norm(), 1e-12);
  EXPECT_LT(r.u.cwiseAbs().maxCoeff(), 1e-15);
}

static void uniaxial(CellType type, double alpha, double* rel_err, History* hist = nullptr,
                     NewtonOptions no = {}, long* factorisations = nullptr) {
  const double L = 0.02, W = 0.01, stretch = 1.1;
  Mesh mesh = box(type, Vec3(L, W, W), {2, 2, 2});
  Material mat = default_material();
  const Boundary bc = uniaxial_bc(mesh, (stretch - 1) * L);
  Activity act = ramp_activity(4, alpha);
  ActivationField field(mesh, nullptr, &act, false, 4.0, "", "");
  RunOut r = solve(mesh, mat, bc, field, grid(4), {}, no);
  const double expected = Uniaxial{mat, alpha}.nominal_axial(stretch) * W * W;
  const double got = last_force(r.h, "xmax")[0];
  *rel_err = std::abs(got - expected) / std::abs(expected);
  std::printf("uniaxial %s alpha %.1f: reaction %.9g N, semi-analytic %.9g N\n", to_string(type).c_str(),
              alpha, got, expected);
  if (hist) *hist = r.h;
  if (factorisations) *factorisations = r.factorisations;
}

TEST(Verification, UniaxialStretchPassive) {
  double e = 1;
  uniaxial(CellType::hex8, 0.0, &e);
  EXPECT_LT(e, 0.005);
  uniaxial(CellType::tet4, 0.0, &e);
  EXPECT_LT(e, 0.005);
}

TEST(Verification, UniaxialStretchActive) {
  double e = 1;
  uniaxial(CellType::hex8, 1.0, &e);
  EXPECT_LT(e, 0.005);
  uniaxial(CellType::tet4, 0.6, &e);
  EXPECT_LT(e, 0.005);
}

// The reused factorisation (GMRES preconditioned by an earlier tangent) against a factorisation
// per Newton system, passive and past the material instability at alpha = 1: the same reaction,
// with fewer factorisations than Newton iterations.
TEST(Verification, ReusedFactorisationMatchesDirectSolves) {
  for (double alpha : {0.0, 1.0}) {
    NewtonOptions reuse, direct;
    reuse.krylov.reuse = true;
    direct.krylov.reuse = false;
    direct.factor_precision = FactorPrecision::double_precision;  // exact solves
    double e_reuse = 1, e_direct = 1;
    History h;
    long factorisations = 0;
    uniaxial(CellType::hex8, alpha, &e_reuse, &h, reuse, &factorisations);
    uniaxial(CellType::hex8, alpha, &e_direct, nullptr, direct);
    EXPECT_LT(e_reuse, 0.005);
    EXPECT_NEAR(e_reuse, e_direct, 1e-8) << alpha;
    long its = 0;
    for (int k : h.iterations) its += k;
    std::printf("alpha %.0f reused factorisation: %ld factorisations for %ld Newton iterations\n", alpha,
                factorisations, its);
    EXPECT_LT(factorisations, its / 2) << alpha;
  }
}

// Newton's own iterations: chord steps (newton.chord_factor) converge linearly by design, and
// inexact solves (newton.krylov_forcing) stop gaining once the residual test is met.
TEST(Verification, NewtonConvergesQuadratically) {
  double e = 1;
  History h;
  NewtonOptions newton_only;
  newton_only.chord_factor = 0;
  newton_only.krylov.forcing = 0;
  uniaxial(CellType::hex8, 1.0, &e, &h, newton_only);
  int quadratic_pairs = 0;
  for (size_t s = 0; s < h.n_steps(); ++s) {
    const auto b = h.residual_offsets[s], en = h.residual_offsets[s + 1];
    const double r0 = h.residual_log[b];
    std::printf("step %zu residuals:", s);
    for (auto k = b; k < en; ++k) std::printf(" %.3e", h.residual_log[k]);
    std::printf("\n");
    for (auto k = b + 1; k + 1 < en; ++k) {
      const double rho = h.residual_log[k] / r0, next = h.residual_log[k + 1] / r0;
      // Away from round-off, the exponent of the relative residual about doubles per iteration.
      if (rho < 1e-2 && next > 1e-13) {
        EXPECT_GT(std::log(next) / std::log(rho), 1.7) << "step " << s;
        ++quadratic_pairs;
      }
    }
  }
  EXPECT_GT(quadratic_pairs, 0);
}

TEST(Verification, IsometricBarGivesSmaxTimesArea) {
  const double W = 0.01;
  Mesh mesh = box(CellType::hex8, Vec3(0.04, W, W), {8, 2, 2});
  Material mat = default_material();
  Boundary bc;
  for (int k = 0; k < 3; ++k)
    bc.dirichlet.push_back(fix(mesh, "xmin", k)), bc.dirichlet.push_back(fix(mesh, "xmax", k));
  bc.reactions.push_back(reaction(mesh, "xmax"));
  Activity act = ramp_activity(4);
  ActivationField field(mesh, nullptr, &act, false, 4.0, "", "");
  RunOut r = solve(mesh, mat, bc, field, grid(4));
  const double F = last_force(r.h, "xmax")[0];
  EXPECT_NEAR(F, mat.s_max * W * W, 0.01 * mat.s_max * W * W);

  // Two halves (y < W/2 unit 1, y > W/2 unit 2), only unit 1 active: half the force.
  Kappa kap = halves_kappa(mesh, W / 2);
  Activity two;
  two.time = {0.0, 0.25, 0.5, 0.75, 1.0};
  two.alpha.resize(5, 2);
  for (int i = 0; i < 5; ++i) two.alpha(i, 0) = two.time[i], two.alpha(i, 1) = 0.0;
  ActivationField half(mesh, &kap, &two, false, 4.0, "", "");
  RunOut rh = solve(mesh, mat, bc, half, grid(4));
  const double Fh = last_force(rh.h, "xmax")[0];
  std::printf("isometric: full %.6g N (S_max A = %.6g N), one half active %.6g N\n", F, mat.s_max * W * W,
              Fh);
  EXPECT_NEAR(Fh / F, 0.5, 0.01 * 0.5);
}

TEST(Verification, ObjectiveUnderRigidRotation) {
  const double W = 0.01;
  // Oblique fibres: the active stress shears the bar, so the deformed state is not trivial.
  Mesh mesh = box(CellType::hex8, Vec3(0.04, W, W), {8, 2, 2}, Vec3(1, 0.4, 0.2).normalized());
  Mesh rot = mesh;
  const Mat3 Q = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (std::int64_t a = 0; a < rot.n_nodes(); ++a)
    rot.nodes.row(a) = (Q * mesh.nodes.row(a).transpose()).transpose();
  for (Eigen::Index c = 0; c < rot.fibre_direction.rows(); ++c)
    rot.fibre_direction.row(c) = (Q * mesh.fibre_direction.row(c).transpose()).transpose();
  Material mat = default_material();
  auto run = [&](const Mesh& m, Vec3* F, Vec3* M) {
    Boundary bc;
    for (int k = 0; k < 3; ++k)
      bc.dirichlet.push_back(fix(m, "xmin", k)), bc.dirichlet.push_back(fix(m, "xmax", k));
    bc.reactions.push_back(reaction(m, "xmax"));
    Kappa kap;
    // Units split by the reference y coordinate of the unrotated box.
    kap = halves_kappa(mesh, W / 2);
    kap.points = quadrature_points(m, true);
    Activity two;
    two.time = {0.0, 1.0};
    two.alpha.resize(2, 2);
    two.alpha << 0, 0, 1, 0.3;
    ActivationField act(m, &kap, &two, false, 4.0, "", "");
    RunOut r = solve(m, mat, bc, act, grid(4));
    *F = last_force(r.h, "xmax");
    const auto& mv = r.h.moment.at("xmax");
    *M = Vec3(mv[mv.size() - 3], mv[mv.size() - 2], mv[mv.size() - 1]);
  };
  Vec3 F0, M0, F1, M1;
  run(mesh, &F0, &M0);
  run(rot, &F1, &M1);
  std::printf("objectivity: |F| %.12g vs %.12g N, |M| %.9g vs %.9g N m\n", F0.norm(), F1.norm(), M0.norm(),
              M1.norm());
  EXPECT_NEAR(F1.norm(), F0.norm(), 1e-6 * F0.norm());
  EXPECT_LT((F1 - Q * F0).norm(), 1e-6 * F0.norm());
  EXPECT_NEAR(M1.norm(), M0.norm(), 1e-6 * M0.norm() + 1e-12);
}
