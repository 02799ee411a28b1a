// SPDX-License-Identifier: GPL-3.0-or-later
// The penalty's rank-one terms of the F-bar tangent (Eqs. 1-2), for the Q1-P0 pressure split of
// the MPI path's field-split solver (see penalty_split.hpp).
#include "mumodel/mechanics/penalty_split.hpp"

#include <algorithm>

#include "mumodel/errors.hpp"

namespace mumodel::mechanics {

SparseMatrix volume_gradients(const Model& model, const PatchVolumes& volumes) {
  std::vector<Eigen::Triplet<double>> t;
  for (int p = 0; p < model.n_patches(); ++p) {
    const auto& nodes = model.patch_nodes(p);
    for (size_t U = 0; U < 3 * nodes.size(); ++U)
      t.emplace_back(p, static_cast<int>(3 * nodes[U / 3] + U % 3), volumes.dv[p][static_cast<Eigen::Index>(U)]);
  }
  SparseMatrix B(model.n_patches(), model.n_dof());
  B.setFromTriplets(t.begin(), t.end());
  return B;
}

Eigen::VectorXd pressure_compliance(const Model& model) {
  const double c = model.material().penalty;
  require_input(c > 0, "the pressure split needs a material penalty above 0");
  Eigen::VectorXd D(model.n_patches());
  for (int p = 0; p < model.n_patches(); ++p) D[p] = model.patch_volume(p) / (2.0 * c);
  return D;
}

void remove_penalty_rank_one(const Model& model, const PatchVolumes& volumes, SparseMatrix& K) {
  const double c = model.material().penalty;
  const int* outer = K.outerIndexPtr();
  const int* rows = K.innerIndexPtr();
  double* val = K.valuePtr();
  for (int p = 0; p < model.n_patches(); ++p) {
    const auto& nodes = model.patch_nodes(p);
    const Eigen::VectorXd& dv = volumes.dv[p];
    const double k = 2.0 * c / model.patch_volume(p);
    for (size_t V = 0; V < 3 * nodes.size(); ++V) {
      const int j = static_cast<int>(3 * nodes[V / 3] + V % 3);
      // A column lists each neighbour node's 3 rows together, in ascending order.
      for (size_t a = 0; a < nodes.size(); ++a) {
        const int r = static_cast<int>(3 * nodes[a]);
        const int* at = std::lower_bound(rows + outer[j], rows + outer[j + 1], r);
        if (at == rows + outer[j + 1] || *at != r) throw RuntimeError("penalty split: patch dof outside the pattern");
        const auto pos = at - rows;
        for (int i = 0; i < 3; ++i) val[pos + i] -= k * dv[static_cast<Eigen::Index>(3 * a + i)] * dv[static_cast<Eigen::Index>(V)];
      }
    }
  }
}

}  // namespace mumodel::mechanics
