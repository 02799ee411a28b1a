// SPDX-License-Identifier: GPL-3.0-or-later
// The near-null space per body (rigid_modes.hpp, parallel.near_null "rigid_per_material"): each
// body's six rigid-body modes against the tangent of Eq. 1 at the stress-free reference, where
// a rigid motion of a body strains nothing: on two disconnected bodies every mode is a null
// vector of the assembled tangent; on a bone slab under a muscle a bone mode strains only the
// muscle cells beside the interface, and only when the interface nodes move with the bone.
#include <gtest/gtest.h>

#include "mech_support.hpp"
#include "mumodel/mechanics/boundary.hpp"
#include "mumodel/mechanics/material_map.hpp"
#include "mumodel/mechanics/rigid_modes.hpp"
#include "mumodel/mechanics/sliding.hpp"

using namespace mech_test;

namespace {

Material bone() {
  Material b;
  b.law = Law::bone;  // E 15 GPa, nu 0.3: the defaults
  return b;
}

// Cells with centroid z below z_split are bone (law 0), the rest muscle (law 1).
MaterialMap by_height(const Mesh& mesh, double z_split) {
  MaterialMap map;
  map.laws = {bone(), default_material()};
  map.sets = {{"bone"}, {"muscle"}};
  map.cell.assign(static_cast<size_t>(mesh.n_cells()), 1);
  for (std::int64_t c = 0; c < mesh.n_cells(); ++c)
    if (mesh.centroid(c)[2] < z_split) map.cell[static_cast<size_t>(c)] = 0;
  return map;
}

// The tangent at u = 0 (no activation: the reference is stress-free in both laws).
SparseMatrix reference_tangent(const Mesh& mesh, const MaterialMap& map) {
  Model model(mesh, map, ElementOptions{});
  model.set_activation(std::vector<double>(static_cast<size_t>(mesh.n_cells() * model.n_qp()), 0.0));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(model.n_dof()), f;
  SparseMatrix K = model.pattern();
  EXPECT_TRUE(model.assemble(u, f, &K));
  return K;
}

std::vector<std::int64_t> all_nodes(const Mesh& m) {
  std::vector<std::int64_t> n(static_cast<size_t>(m.n_nodes()));
  for (std::int64_t i = 0; i < m.n_nodes(); ++i) n[static_cast<size_t>(i)] = i;
  return n;
}

// Two boxes side by side in x with a gap, no node shared.
Mesh two_boxes(CellType t) {
  const Mesh a = box(t, Vec3(0.01, 0.005, 0.005), {2, 2, 2});
  Mesh m = a;
  const Eigen::Index nn = a.nodes.rows(), nc = a.cells.rows();
  m.nodes.conservativeResize(2 * nn, 3);
  m.nodes.bottomRows(nn) = a.nodes;
  m.nodes.bottomRows(nn).col(0).array() += 0.02;
  m.cells.conservativeResize(2 * nc, a.cells.cols());
  m.cells.bottomRows(nc) = a.cells.array() + static_cast<int>(nn);
  m.fibre_direction.conservativeResize(2 * nc, 3);
  m.fibre_direction.bottomRows(nc) = a.fibre_direction;
  m.gamma.conservativeResize(2 * nc);
  m.gamma.tail(nc) = a.gamma;
  m.node_sets.clear(), m.side_sets.clear(), m.cell_sets.clear();
  return m;
}

}  // namespace

// Disconnected bodies: K m = 0 for every per-body mode (each body alone is free), to round-off
// of the bone's stiffness; the modes are orthonormal after orthonormalised.
TEST(RigidModes, PerBodyModesAreNullVectorsOfTwoDisconnectedBodies) {
  for (CellType t : {CellType::hex8, CellType::tet4}) {
    const Mesh mesh = two_boxes(t);
    MaterialMap map;
    map.laws = {bone(), default_material()};
    map.sets = {{"bone"}, {"muscle"}};
    map.cell.assign(static_cast<size_t>(mesh.n_cells()), 1);
    for (std::int64_t c = 0; c < mesh.n_cells() / 2; ++c) map.cell[static_cast<size_t>(c)] = 0;
    const SparseMatrix K = reference_tangent(mesh, map);
    const std::vector<int> body = node_bodies(mesh, map);
    const Eigen::MatrixXd m = rigid_modes(mesh, all_nodes(mesh), body, body_centres(mesh, body, 2));
    ASSERT_EQ(m.cols(), 12);
    const Eigen::MatrixXd q = orthonormalised(m, m.transpose() * m);
    ASSERT_EQ(q.cols(), 12);
    // To round-off times the Gram matrix's condition (translations against rotations of 5 mm).
    const Eigen::VectorXd l = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m.transpose() * m).eigenvalues();
    EXPECT_LT((q.transpose() * q - Eigen::MatrixXd::Identity(12, 12)).norm(), 100 * 2.2e-16 * l[11] / l[0]);
    // The scale: K times a unit vector of one node's x dof, the bone's stiffness on a cell.
    const double scale = (K * Eigen::VectorXd::Unit(K.cols(), 0)).norm();
    for (Eigen::Index j = 0; j < 12; ++j) {
      const double r = (K * q.col(j)).norm() / (scale * q.col(j).cwiseAbs().maxCoeff());
      EXPECT_LT(r, 1e-9) << "mode " << j;
      // Each mode lives on one body: zero on the other's nodes.
      const int b = static_cast<int>(j / 6);
      double elsewhere = 0;
      for (std::int64_t n = 0; n < mesh.n_nodes(); ++n)
        if (body[static_cast<size_t>(n)] != b)
          elsewhere = std::max(elsewhere, q.block(3 * n, j, 3, 1).norm());
      EXPECT_EQ(elsewhere, 0.0) << "mode " << j;
    }
  }
}

// A bone slab under a muscle (shared interface): a bone mode with the interface nodes in the
// bone strains only the muscle cells on the interface, so |K m| is of the muscle's stiffness
// (its shear modulus, 1.4e-5 of the bone's, or its penalty, 1.7e-2); with the interface nodes
// left to the muscle it strains the bone's cells there and |K m| is of the bone's. The whole
// mesh's rigid modes are null vectors either way.
TEST(RigidModes, InterfaceNodesMoveWithTheStifferBody) {
  const Mesh mesh = box(CellType::hex8, Vec3(0.02, 0.01, 0.01), {4, 2, 4});
  const MaterialMap map = by_height(mesh, 0.005);
  const SparseMatrix K = reference_tangent(mesh, map);
  const std::vector<int> body = node_bodies(mesh, map);
  int interface = 0;
  for (std::int64_t n = 0; n < mesh.n_nodes(); ++n) {
    const double z = mesh.nodes(n, 2);
    EXPECT_EQ(body[static_cast<size_t>(n)], z < 0.0051 ? 0 : 1) << "node " << n;
    interface += std::abs(z - 0.005) < 1e-9;
  }
  EXPECT_EQ(interface, 5 * 3);
  std::vector<int> soft = body;  // the interface nodes given to the muscle instead
  for (std::int64_t n = 0; n < mesh.n_nodes(); ++n)
    if (std::abs(mesh.nodes(n, 2) - 0.005) < 1e-9) soft[static_cast<size_t>(n)] = 1;
  const auto nodes = all_nodes(mesh);
  const Eigen::MatrixXd stiff_modes = rigid_modes(mesh, nodes, body, body_centres(mesh, body, 2));
  const Eigen::MatrixXd soft_modes = rigid_modes(mesh, nodes, soft, body_centres(mesh, soft, 2));
  const double mu_bone = shear_modulus(map.laws[0], 1.0),
               mu_ratio = shear_modulus(map.laws[1], 1.0) / mu_bone;
  EXPECT_NEAR(mu_ratio, 2 * (3.56e4 + 3.86e3) / (1.5e10 / 2.6), 1e-12);
  // The muscle's stiffness against a volume change is its penalty c (1e8 Pa), not its shear
  // modulus: a bone mode that moves the interface along its normal (z) compresses the muscle
  // cells on it; one that slides it in its plane (x, y, the rotation about z) shears them.
  const double bulk_ratio = map.laws[1].penalty / mu_bone;
  for (int j = 0; j < 6; ++j) {  // the bone's modes
    const double with_bone = (K * stiff_modes.col(j)).norm(), with_muscle = (K * soft_modes.col(j)).norm();
    std::printf("bone mode %d: |K m| %.3e with the interface in the bone, %.3e in the muscle (ratio %.2e)\n",
                j, with_bone, with_muscle, with_bone / with_muscle);
    const bool shears = j == 0 || j == 1 || j == 5;
    EXPECT_LT(with_bone, 2 * (shears ? mu_ratio : bulk_ratio) * with_muscle) << "mode " << j;
    EXPECT_GT(with_bone, 0.0);
  }
  // The sum of the bodies' modes is the whole mesh's rigid motion: a null vector.
  const std::vector<int> one(body.size(), 0);
  const Eigen::MatrixXd whole = rigid_modes(mesh, nodes, one, body_centres(mesh, one, 1));
  const double scale = (K * Eigen::VectorXd::Unit(K.cols(), 0)).norm();
  for (int j = 0; j < 6; ++j)
    EXPECT_LT((K * whole.col(j)).norm(), 1e-9 * scale * whole.col(j).cwiseAbs().maxCoeff()) << "mode " << j;
}

// One material: one body, every node in it, and six modes.
TEST(RigidModes, OneMaterialIsOneBody) {
  const Mesh mesh = box(CellType::tet4, Vec3(0.02, 0.01, 0.01), {2, 1, 1});
  const MaterialMap map = single_material(default_material());
  const std::vector<int> body = node_bodies(mesh, map);
  for (int b : body) EXPECT_EQ(b, 0);
  const Eigen::MatrixXd m = rigid_modes(mesh, all_nodes(mesh), body, body_centres(mesh, body, 1));
  EXPECT_EQ(orthonormalised(m, m.transpose() * m).cols(), 6);
}

// With sliding nodes the MPI path solves in their frames (K' = T^T K T), so its near-null
// vectors are T^T m (near_null_space.cpp rotates them with rotate_vector). The premise, on a free
// tet4 box with a frame at every other node (normals in assorted directions): each rotated rigid
// mode is a null vector of the rotated tangent, and the unrotated mode is not.
TEST(RigidModes, ModesInTheSlidingFramesAreNullVectorsOfTheRotatedTangent) {
  const Mesh mesh = box(CellType::tet4, Vec3(0.02, 0.01, 0.01), {2, 1, 1});
  const MaterialMap map = single_material(default_material());
  SparseMatrix K = reference_tangent(mesh, map);
  std::vector<std::int64_t> sliding;
  std::vector<Vec3> normals;
  for (std::int64_t n = 0; n < mesh.n_nodes(); n += 2) {
    sliding.push_back(n);
    normals.push_back(Vec3(1.0 + n, 2.0 - 0.5 * n, 0.3 * n + 0.1).normalized());
  }
  const NodeFrames frames = make_frames(sliding, normals);
  const std::vector<int> frame_of = frame_index(frames, all_nodes(mesh));
  rotate_tangent(K, frame_of, frames);
  const std::vector<int> body = node_bodies(mesh, map);
  const Eigen::MatrixXd m = rigid_modes(mesh, all_nodes(mesh), body, body_centres(mesh, body, 1));
  const double scale = (K * Eigen::VectorXd::Unit(K.cols(), 3)).norm();
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    Eigen::VectorXd r = m.col(j);
    rotate_vector(r, frame_of, frames, true);
    const double norm = r.cwiseAbs().maxCoeff();
    EXPECT_LT((K * r).norm() / (scale * norm), 1e-9) << "mode " << j;
    EXPECT_GT((K * m.col(j)).norm() / (scale * norm), 1e-3) << "mode " << j << " unrotated";
  }
}
