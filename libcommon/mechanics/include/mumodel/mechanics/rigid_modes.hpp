// SPDX-License-Identifier: GPL-3.0-or-later
// The near-null space of the tangent of Eq. 1 that smoothed-aggregation AMG builds its coarse
// spaces from: the six rigid-body modes (three translations, three infinitesimal rotations) of
// the whole mesh, or of each body (material) alone, where a stiff body beside a soft one moves
// rigidly at a cost the soft one sets (docs/parallel.md, "What the preconditioner can and cannot
// do here").
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "mumodel/mechanics/material_map.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::mechanics {

// The small-strain shear modulus of material m in a cell of tissue parameter gamma [Pa]:
// 2 (c1 + c2) of the muscle law at gamma (Eq. 6), E / (2 (1 + nu)) of bone.
double shear_modulus(const Material& m, double gamma);

// The body (material index) of every node: the material of its stiffest cell (shear_modulus;
// the lower material index on a tie). A node on an interface moves with the stiffer body, so
// that the stiff body's modes cost only the soft body's stiffness in the cells beside it.
std::vector<int> node_bodies(const Mesh& mesh, const MaterialMap& mat);

// Columns 6 b .. 6 b + 5: the translations x, y, z and the rotations about x, y, z through
// `centres[b]` of the nodes of body b, for the rows of `nodes` (3 per node, in that order), zero
// on the nodes of other bodies. Not normalised.
Eigen::MatrixXd rigid_modes(const Mesh& mesh, const std::vector<std::int64_t>& nodes,
                            const std::vector<int>& body, const std::vector<Vec3>& centres);

// The mean reference position of the nodes of every body (the rotations' centres).
std::vector<Vec3> body_centres(const Mesh& mesh, const std::vector<int>& body, int n_bodies);

// Combinations of the columns of `modes` orthonormal over all rows and spanning the same space,
// from `gram` (= modes^T modes over every row: on N ranks the sum of every rank's part, the same
// bits on all), each block of 6 columns (one body's, disjoint from the others') by itself:
// modes V L^-1/2 with its Gram block's eigenvectors V and eigenvalues L, leaving out the
// directions the rows do not span (eigenvalues below kModeRankTolerance of the largest: a body
// without nodes, or with too few to rotate).
Eigen::MatrixXd orthonormalised(const Eigen::MatrixXd& modes, const Eigen::MatrixXd& gram);
// A relative eigenvalue below this is round-off of a direction that is not there.
inline constexpr double kModeRankTolerance = 1e-12;

}  // namespace mumodel::mechanics
