// SPDX-License-Identifier: GPL-3.0-or-later
// The penalty split of the F-bar tangent (Eqs. 1-2, penalty_split.hpp): K = K_uu + B^T D^-1 B,
// and K_uu equals the tangent without the penalty plus 2 c (J_bar - 1) d2v, so it holds no
// penalty-sized terms (plus the rank-one terms of the part c - c_s it keeps); dv and d2v are the derivatives of the patch volume (finite differences).
#include <gtest/gtest.h>

#include "mech_support.hpp"
#include "mumodel/mechanics/penalty_split.hpp"

using namespace mech_test;

namespace {

// A smooth deformation with J_bar != 1 in every patch (a few per cent of strain).
Eigen::VectorXd deformation(const Mesh& m) {
  Eigen::VectorXd u(3 * m.n_nodes());
  for (std::int64_t a = 0; a < m.n_nodes(); ++a) {
    const Vec3 X = m.nodes.row(a).transpose();
    const double L = 0.01;
    u.segment<3>(3 * a) = Vec3(0.03 * X.x() + 0.02 * L * std::sin(X.y() / L), -0.01 * X.y() + 0.01 * X.x() * X.z() / L,
                               0.02 * X.z() + 0.01 * L * std::cos(X.x() / L));
  }
  return u;
}

double max_abs(const SparseMatrix& A) {
  double m = 0;
  for (int k = 0; k < A.nonZeros(); ++k) m = std::max(m, std::abs(A.valuePtr()[k]));
  return m;
}

double max_diagonal(const SparseMatrix& A) { return A.diagonal().cwiseAbs().maxCoeff(); }

// Everything of one mesh: K, K_uu, the tangent without penalty and the patch volumes at u.
struct Split {
  SparseMatrix K, K_uu, K0, B;
  Eigen::VectorXd D;
  PatchVolumes vol;
};

// c_s: the part of the penalty split off (split_penalty); the whole of it by default.
Split split(const Mesh& mesh, const Material& mat, const Eigen::VectorXd& u, double c_s = -1) {
  if (c_s < 0) c_s = mat.penalty;
  ElementOptions eo;
  eo.threads = 2;
  Model model(mesh, mat, eo);
  std::vector<double> alpha(static_cast<size_t>(model.n_points()), 0.4);
  model.set_activation(alpha);
  Split s;
  s.vol.second = true;
  Eigen::VectorXd f, f0;
  EXPECT_TRUE(model.assemble(u, f, &s.K, &s.vol));
  s.K_uu = s.K;
  remove_penalty_rank_one(model, s.vol, s.K_uu, c_s);
  s.B = volume_gradients(model, s.vol);
  s.D = pressure_compliance(model, c_s);
  Material none = mat;
  none.penalty = 0;
  Model plain(mesh, none, eo);
  plain.set_activation(alpha);
  EXPECT_TRUE(plain.assemble(u, f0, &s.K0));
  // The rank-one and d2v terms do not touch the residual's bytes path: same f with and without.
  Eigen::VectorXd f_again;
  SparseMatrix K_again;
  EXPECT_TRUE(model.assemble(u, f_again, &K_again));
  EXPECT_EQ((f - f_again).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(max_abs(K_again - s.K), 0.0);
  // K_uu = K(c = 0) + sum_P [2 c (J_bar - 1) d2v_P + 2 (c - c_s) / V_P dv_P dv_P^T], built here
  // from the patch blocks.
  std::vector<Eigen::Triplet<double>> t;
  for (int p = 0; p < model.n_patches(); ++p) {
    const auto& nodes = model.patch_nodes(p);
    const double coef = 2.0 * mat.penalty * (s.vol.v[p] / model.patch_volume(p) - 1.0);
    const double kept = 2.0 * (mat.penalty - c_s) / model.patch_volume(p);
    const Eigen::VectorXd& dv = s.vol.dv[p];
    for (size_t U = 0; U < 3 * nodes.size(); ++U)
      for (size_t V = 0; V < 3 * nodes.size(); ++V) {
        const auto i = static_cast<Eigen::Index>(U), j = static_cast<Eigen::Index>(V);
        t.emplace_back(static_cast<int>(3 * nodes[U / 3] + U % 3), static_cast<int>(3 * nodes[V / 3] + V % 3),
                       coef * s.vol.d2v[p](i, j) + kept * dv[i] * dv[j]);
      }
  }
  SparseMatrix H(model.n_dof(), model.n_dof());
  H.setFromTriplets(t.begin(), t.end());
  s.K0 = SparseMatrix(s.K0 + H);
  return s;
}

void expect_identities(const Mesh& mesh, double keep = 0) {
  const Material mat = default_material();
  const Eigen::VectorXd u = deformation(mesh);
  const Split s = split(mesh, mat, u, split_penalty(mat, keep));
  const double scale_K = max_abs(s.K), scale_uu = max_abs(s.K_uu);
  Eigen::VectorXd Dinv = s.D.cwiseInverse();
  const SparseMatrix BtDB = SparseMatrix(s.B.transpose() * Dinv.asDiagonal() * s.B);
  const double e1 = max_abs(SparseMatrix(s.K_uu + BtDB - s.K)) / scale_K;
  const double e2 = max_abs(SparseMatrix(s.K_uu - s.K0)) / scale_uu;
  std::printf("K = K_uu + B^T D^-1 B: %.2e of max |K|; K_uu = K(c=0) + 2c(Jb-1)d2v: %.2e of max |K_uu|; "
              "max |K| / max |K_uu| = %.0f\n", e1, e2, scale_K / scale_uu);
  EXPECT_LT(e1, 1e-13);
  EXPECT_LT(e2, 1e-10);
  EXPECT_GT(scale_K / scale_uu, 10.0);  // the penalty dominated K (muscle: c = 1267 mu)
}

// dv and d2v: central differences of v_P and of dv_P (one patch, every dof).
void expect_volume_derivatives(const Mesh& mesh) {
  Model model(mesh, default_material(), ElementOptions{});
  const Eigen::VectorXd u = deformation(mesh);
  auto volumes = [&](const Eigen::VectorXd& w) {
    PatchVolumes v;
    v.second = true;
    Eigen::VectorXd f;
    SparseMatrix K;
    EXPECT_TRUE(model.assemble(w, f, &K, &v));
    return v;
  };
  const PatchVolumes at = volumes(u);
  const int p = model.n_patches() / 2;
  const auto& nodes = model.patch_nodes(p);
  const double h = 1e-7 * 0.01;
  double e_dv = 0, e_d2v = 0;
  for (size_t V = 0; V < 3 * nodes.size(); ++V) {
    Eigen::VectorXd up = u, um = u;
    up[3 * nodes[V / 3] + V % 3] += h;
    um[3 * nodes[V / 3] + V % 3] -= h;
    const PatchVolumes a = volumes(up), b = volumes(um);
    e_dv = std::max(e_dv, std::abs((a.v[p] - b.v[p]) / (2 * h) - at.dv[p][V]) / at.dv[p].cwiseAbs().maxCoeff());
    const Eigen::VectorXd col = (a.dv[p] - b.dv[p]) / (2 * h);
    e_d2v = std::max(e_d2v, (col - at.d2v[p].col(V)).cwiseAbs().maxCoeff() / at.d2v[p].cwiseAbs().maxCoeff());
  }
  EXPECT_LT(e_dv, 1e-6);
  EXPECT_LT(e_d2v, 1e-6);
}

}  // namespace

TEST(PenaltySplit, TangentIsKuuPlusPenaltyRankOneHex8) {
  const Mesh mesh = box(CellType::hex8, Vec3(0.02, 0.01, 0.01), {4, 2, 2});  // muscle only
  expect_identities(mesh);
  expect_volume_derivatives(mesh);
}

// Part of the penalty kept in K_uu (parallel.split_keep): the same identities with c_s < c.
TEST(PenaltySplit, KeptPartOfThePenaltyStaysInKuu) {
  expect_identities(box(CellType::hex8, Vec3(0.02, 0.01, 0.01), {4, 2, 2}), 10.0);
  // c_s = c^2 / (c + k), k = keep 2 (c1 + c2): half the penalty where k = c, all of it for keep 0.
  Material mat = default_material();
  const double mu = 2.0 * (mat.muscle.c1 + mat.muscle.c2);
  mat.penalty = 10.0 * mu;
  EXPECT_DOUBLE_EQ(split_penalty(mat, 10.0), 5.0 * mu);
  EXPECT_DOUBLE_EQ(split_penalty(mat, 0.0), 10.0 * mu);
  mat.penalty = 0;
  EXPECT_THROW(split_penalty(mat, 10.0), InputError);
}

TEST(PenaltySplit, TangentIsKuuPlusPenaltyRankOneTet4Patches) {
  const Mesh mesh = box(CellType::tet4, Vec3(0.02, 0.01, 0.01), {4, 2, 2});
  expect_identities(mesh);
  expect_volume_derivatives(mesh);
}

// At the reference state (J_bar = 1) a hundred times the penalty leaves K_uu's diagonal, and
// multiplies K's by nearly a hundred: no penalty-sized entry stays in K_uu.
TEST(PenaltySplit, DisplacementBlockScalesWithShearNotPenalty) {
  const Mesh mesh = box(CellType::hex8, Vec3(0.02, 0.01, 0.01), {4, 2, 2});
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(3 * mesh.n_nodes());
  const double mu = 78920.0;
  const Split a = split(mesh, isotropic(17800, 21660, 10 * mu), u);
  const Split b = split(mesh, isotropic(17800, 21660, 1000 * mu), u);
  const double uu = max_diagonal(b.K_uu) / max_diagonal(a.K_uu), full = max_diagonal(b.K) / max_diagonal(a.K);
  std::printf("c x100: max diag K_uu x%.6f, max diag K x%.1f\n", uu, full);
  EXPECT_NEAR(uu, 1.0, 1e-9);
  EXPECT_GT(full, 50.0);
}
