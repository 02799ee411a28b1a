// SPDX-License-Identifier: GPL-3.0-or-later
// The penalty's rank-one terms of the F-bar tangent (Eqs. 1-2), for the Q1-P0 pressure split of
// the MPI path's field-split solver (see penalty_split.hpp).
#include "mumodel/mechanics/penalty_split.hpp"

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

double split_penalty(const Material& mat, double keep) {
  require_input(mat.penalty > 0, "parallel.solver \"pressure_split\" needs a material penalty above 0");
  const double c = mat.penalty, k = keep * 2.0 * (mat.muscle.c1 + mat.muscle.c2);
  return c * c / (c + k);
}

Eigen::VectorXd pressure_compliance(const Model& model, double c_s) {
  require_input(c_s > 0, "the pressure split needs a penalty above 0");
  Eigen::VectorXd D(model.n_patches());
  for (int p = 0; p < model.n_patches(); ++p) D[p] = model.patch_volume(p) / (2.0 * c_s);
  return D;
}

void remove_penalty_rank_one(const Model& model, const PatchVolumes& volumes, SparseMatrix& K, double c_s) {
  if (K.nonZeros() != model.pattern().nonZeros()) throw RuntimeError("penalty split: K is not the model's pattern");
  double* val = K.valuePtr();
  for (int p = 0; p < model.n_patches(); ++p) {
    const size_t nn = model.patch_nodes(p).size();
    const int* pos = model.patch_positions(p).data();
    const Eigen::VectorXd& dv = volumes.dv[p];
    const double k = 2.0 * c_s / model.patch_volume(p);
    for (size_t V = 0; V < 3 * nn; ++V)
      for (size_t a = 0; a < nn; ++a, ++pos)
        for (int i = 0; i < 3; ++i) val[*pos + i] -= k * dv[static_cast<Eigen::Index>(3 * a + i)] * dv[static_cast<Eigen::Index>(V)];
  }
}

}  // namespace mumodel::mechanics
