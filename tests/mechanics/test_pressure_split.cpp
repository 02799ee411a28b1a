// SPDX-License-Identifier: GPL-3.0-or-later
// The penalty split of the F-bar tangent (Eqs. 1-2, penalty_split.hpp): K = K_uu + B^T D^-1 B,
// and K_uu equals the tangent without the penalty plus 2 c (J_bar - 1) d2v, so it holds no
// penalty-sized terms (plus the rank-one terms of the part c - c_s it keeps); dv and d2v are the derivatives
// of the patch volume (finite differences).
#include <gtest/gtest.h>

#include "mech_support.hpp"
#include "mumodel/mechanics/material_map.hpp"
#include "mumodel/mechanics/penalty_split.hpp"

using namespace mech_test;

namespace {

// A smooth deformation with J_bar != 1 in every patch (a few per cent of strain).
Eigen::VectorXd deformation(const Mesh& m) {
  Eigen::VectorXd u(3 * m.n_nodes());
  for (std::int64_t a = 0; a < m.n_nodes(); ++a) {
    const Vec3 X = m.nodes.row(a).transpose();
    const double L = 0.01;
    u.segment<3>(3 * a) =
        Vec3(0.03 * X.x() + 0.02 * L * std::sin(X.y() / L), -0.01 * X.y() + 0.01 * X.x() * X.z() / L,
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
  PatchPressures pp;
};

// Every patch splits off c_s = split_penalty(its law, keep) (keep 0: the whole penalty), the
// patches of laws without a penalty nothing.
Split split(const Mesh& mesh, const MaterialMap& mat, const Eigen::VectorXd& u, double keep = 0,
            ElementOptions eo = {}) {
  eo.threads = 2;
  Model model(mesh, mat, eo);
  std::vector<double> alpha(static_cast<size_t>(model.n_points()), 0.4);
  model.set_activation(alpha);
  Split s;
  s.vol.second = true;
  Eigen::VectorXd f, f0;
  EXPECT_TRUE(model.assemble(u, f, &s.K, &s.vol));
  s.pp = patch_pressures(model, keep);
  s.K_uu = s.K;
  remove_penalty_rank_one(model, s.vol, s.K_uu, s.pp);
  s.B = volume_gradients(model, s.vol, s.pp);
  s.D = pressure_compliance(model, s.pp);
  MaterialMap none = mat;
  for (Material& m : none.laws) m.penalty = 0;
  Model plain(mesh, none, eo);
  plain.set_activation(alpha);
  EXPECT_TRUE(plain.assemble(u, f0, &s.K0));
  // The rank-one and d2v terms do not touch the residual's bytes path: same f with and without.
  Eigen::VectorXd f_again;
  SparseMatrix K_again;
  EXPECT_TRUE(model.assemble(u, f_again, &K_again));
  EXPECT_EQ((f - f_again).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(max_abs(K_again - s.K), 0.0);
  // K_uu = K(c = 0) + sum_P [2 c (J_bar - 1) d2v_P + 2 (c - c_s) / V_P dv_P dv_P^T] over the
  // patches of a law with a penalty c (its own), built here from the patch blocks.
  std::vector<Eigen::Triplet<double>> t;
  for (int p = 0; p < model.n_patches(); ++p) {
    const Material& law = mat.laws[static_cast<size_t>(mat.of_cell(model.patch_cells(p).front()))];
    const double c = law.law == Law::muscle ? law.penalty : 0.0;
    const double c_s = c > 0 ? split_penalty(law, keep) : 0.0;
    const auto& nodes = model.patch_nodes(p);
    const double coef = 2.0 * c * (s.vol.v[p] / model.patch_volume(p) - 1.0);
    const double kept = 2.0 * (c - c_s) / model.patch_volume(p);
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
Split split(const Mesh& mesh, const Material& mat, const Eigen::VectorXd& u, double keep = 0) {
  return split(mesh, single_material(mat), u, keep);
}

// K = K_uu + B^T D^-1 B to round-off, and K_uu the tangent without penalty plus the pressures'
// geometric terms and the kept part; returns the errors (of max |K|, of max |K_uu|).
std::pair<double, double> identity_errors(const Split& s) {
  const double scale_K = max_abs(s.K), scale_uu = max_abs(s.K_uu);
  Eigen::VectorXd Dinv = s.D.cwiseInverse();
  const SparseMatrix BtDB = SparseMatrix(s.B.transpose() * Dinv.asDiagonal() * s.B);
  return {max_abs(SparseMatrix(s.K_uu + BtDB - s.K)) / scale_K,
          max_abs(SparseMatrix(s.K_uu - s.K0)) / scale_uu};
}

void expect_identities(const Mesh& mesh, double keep = 0) {
  const Material mat = default_material();
  const Eigen::VectorXd u = deformation(mesh);
  const Split s = split(mesh, mat, u, keep);
  const auto [e1, e2] = identity_errors(s);
  const double ratio = max_abs(s.K) / max_abs(s.K_uu);
  std::printf(
      "K = K_uu + B^T D^-1 B: %.2e of max |K|; K_uu = K(c=0) + 2c(Jb-1)d2v: %.2e of max |K_uu|; "
      "max |K| / max |K_uu| = %.0f\n",
      e1, e2, ratio);
  EXPECT_LT(e1, 1e-13);
  EXPECT_LT(e2, 1e-10);
  EXPECT_GT(ratio, 10.0);  // the penalty dominated K (muscle: c = 1267 mu)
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
    e_dv =
        std::max(e_dv, std::abs((a.v[p] - b.v[p]) / (2 * h) - at.dv[p][V]) / at.dv[p].cwiseAbs().maxCoeff());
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

// Several materials (the masticatory model's muscle beside bone): a bone layer (z < 5 mm, the
// default E = 15 GPa, no penalty) under two muscle entries of different penalty and shear
// modulus (x below and above 10 mm). Only the muscles' patches have a pressure, each splitting
// its own law's penalty with split_keep times its own shear modulus; the bone's patches keep their
// whole tangent in K_uu; and K = K_uu + B^T D^-1 B to round-off still.
// The cells' own patches, 2x2x2 hex8 blocks and tet4 patches of about 8 cells.
TEST(PenaltySplit, EveryPatchSplitsItsOwnMaterialsPenalty) {
  for (const CellType type : {CellType::hex8, CellType::tet4})
    for (const HexPatch hp : {HexPatch::cell, HexPatch::block_2x2x2}) {
      if (type == CellType::tet4 && hp == HexPatch::cell) continue;
      const Mesh mesh = box(type, Vec3(0.02, 0.01, 0.015), {4, 2, 3});
      MaterialMap map;
      Config none = Config::empty();
      Material a = default_material(), b = isotropic(5e4, 1e4, 3e8), bone = read_bone(none);
      map.laws = {bone, a, b};
      map.sets = {{"bone"}, {"a"}, {"b"}};
      const Eigen::Index npc = mesh.cells.cols();
      for (std::int64_t c = 0; c < mesh.n_cells(); ++c) {
        Vec3 X = Vec3::Zero();
        for (Eigen::Index k = 0; k < npc; ++k)
          X += mesh.nodes.row(mesh.cells(c, k)).transpose() / double(npc);
        map.cell.push_back(X.z() < 0.005 ? 0 : X.x() < 0.01 ? 1 : 2);
      }
      const double keep = 10;
      ElementOptions eo;
      eo.hex_patch = hp;
      const Split s = split(mesh, map, deformation(mesh), keep, eo);
      const Model model(mesh, map, eo);
      int bone_patches = 0;
      size_t largest = 0;
      for (int p = 0; p < model.n_patches(); ++p) {
        const int law = map.of_cell(model.patch_cells(p).front());
        for (std::int64_t c : model.patch_cells(p)) ASSERT_EQ(map.of_cell(c), law) << "patch " << p;
        bone_patches += law == 0;
        largest = std::max(largest, model.patch_cells(p).size());
        // c_s = c^2 / (c + 10 mu) of the patch's own law, mu = 2 (c1 + c2) (by hand), 0 for bone.
        const Material& m = map.laws[static_cast<size_t>(law)];
        const double k = keep * 2 * (m.muscle.c1 + m.muscle.c2);
        EXPECT_DOUBLE_EQ(s.pp.c_s[static_cast<size_t>(p)],
                         law == 0 ? 0.0 : m.penalty * m.penalty / (m.penalty + k));
      }
      EXPECT_GT(bone_patches, 0);
      EXPECT_EQ(largest > 1, type == CellType::tet4 || hp == HexPatch::block_2x2x2);
      EXPECT_EQ(static_cast<int>(s.pp.patch.size()), model.n_patches() - bone_patches);
      EXPECT_EQ(s.B.rows(), model.n_patches() - bone_patches);
      const auto [e1, e2] = identity_errors(s);
      std::printf(
          "%s, bone + two muscles, %d of %d patches (up to %zu cells) with a pressure: "
          "K = K_uu + B^T D^-1 B %.2e, K_uu %.2e\n",
          to_string(type).c_str(), static_cast<int>(s.pp.patch.size()), model.n_patches(), largest, e1, e2);
      EXPECT_LT(e1, 1e-13);
      EXPECT_LT(e2, 1e-10);
      // Where no patch of a law with a penalty touches a dof, K_uu is K: the bone keeps its tangent.
      std::vector<char> muscle_dof(static_cast<size_t>(model.n_dof()), 0);
      for (int p : s.pp.patch)
        for (std::int64_t n : model.patch_nodes(p))
          for (int k = 0; k < 3; ++k) muscle_dof[static_cast<size_t>(3 * n + k)] = 1;
      double off = 0, bone_max = 0;
      for (int j = 0; j < s.K.outerSize(); ++j)
        for (SparseMatrix::InnerIterator it(s.K, j); it; ++it)
          if (!muscle_dof[static_cast<size_t>(it.row())] || !muscle_dof[static_cast<size_t>(j)]) {
            off = std::max(off, std::abs(it.value() - s.K_uu.coeff(it.row(), j)));
            bone_max = std::max(bone_max, std::abs(it.value()));
          }
      EXPECT_GT(bone_max, 0.0);
      EXPECT_EQ(off, 0.0);
    }
}

// A patch with cells of two materials cannot be split (one J_bar, two penalties): refused.
// volume_patches never makes one (it keeps the materials apart), so only given patches can.
TEST(PenaltySplit, PatchOfTwoMaterialsIsRefused) {
  const Mesh mesh = box(CellType::hex8, Vec3(0.02, 0.01, 0.01), {2, 1, 1});
  MaterialMap map;
  Config none = Config::empty();
  map.laws = {read_bone(none), default_material()};
  map.sets = {{"bone"}, {"muscle"}};
  map.cell = {0, 1};
  EXPECT_EQ(Model(mesh, map, ElementOptions{}).n_patches(), 2);  // apart by default
  const std::vector<std::vector<std::int64_t>> mixed{{0, 1}};
  const Model model(mesh, map, ElementOptions{}, &mixed);
  EXPECT_THROW(patch_pressures(model, 10.0), RuntimeError);
  EXPECT_TRUE(has_penalty(map, mesh.n_cells()));
  map.cell = {0, 0};
  EXPECT_FALSE(has_penalty(map, mesh.n_cells()));
}
