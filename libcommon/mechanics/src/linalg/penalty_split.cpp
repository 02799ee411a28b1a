// SPDX-License-Identifier: GPL-3.0-or-later
// The penalty's rank-one terms of the F-bar tangent (Eqs. 1-2), for the Q1-P0 pressure split of
// the MPI path's field-split solver (see penalty_split.hpp), patch by patch with its material's penalty.
#include "mumodel/mechanics/penalty_split.hpp"

#include "mumodel/errors.hpp"
#include "mumodel/mechanics/material_map.hpp"

namespace mumodel::mechanics {

namespace {
bool pressured(const Material& m) { return m.law == Law::muscle && m.penalty > 0; }
}  // namespace

double split_penalty(const Material& mat, double keep) {
  require_input(mat.penalty > 0, "parallel.solver \"pressure_split\" needs a material penalty above 0");
  const double c = mat.penalty, k = keep * 2.0 * (mat.muscle.c1 + mat.muscle.c2);
  return c * c / (c + k);
}

PatchPressures patch_pressures(const Model& model, double keep) {
  const MaterialMap& mat = model.materials();
  PatchPressures pp;
  for (const Material& m : mat.laws) pp.law.push_back(pressured(m) ? split_penalty(m, keep) : 0.0);
  pp.c_s.assign(static_cast<size_t>(model.n_patches()), 0.0);
  for (int p = 0; p < model.n_patches(); ++p) {
    const auto& cells = model.patch_cells(p);
    const int law = mat.of_cell(cells.front());
    for (std::int64_t c : cells)
      if (mat.of_cell(c) != law)
        throw RuntimeError("penalty split: volume patch " + std::to_string(p) +
                           " holds cells of two materials (one J_bar, two penalties)");
    pp.c_s[static_cast<size_t>(p)] = pp.law[static_cast<size_t>(law)];
    if (pp.c_s[static_cast<size_t>(p)] > 0) pp.patch.push_back(p);
  }
  return pp;
}

bool has_penalty(const MaterialMap& mat, std::int64_t n_cells) {
  for (std::int64_t c = 0; c < n_cells; ++c)
    if (pressured(mat.laws[static_cast<size_t>(mat.of_cell(c))])) return true;
  return false;
}

SparseMatrix volume_gradients(const Model& model, const PatchVolumes& volumes,
                              const PatchPressures& pressures) {
  std::vector<Eigen::Triplet<double>> t;
  for (size_t i = 0; i < pressures.patch.size(); ++i) {
    const int p = pressures.patch[i];
    const auto& nodes = model.patch_nodes(p);
    for (size_t U = 0; U < 3 * nodes.size(); ++U)
      t.emplace_back(static_cast<int>(i), static_cast<int>(3 * nodes[U / 3] + U % 3),
                     volumes.dv[p][static_cast<Eigen::Index>(U)]);
  }
  SparseMatrix B(static_cast<Eigen::Index>(pressures.patch.size()), model.n_dof());
  B.setFromTriplets(t.begin(), t.end());
  return B;
}

Eigen::VectorXd pressure_compliance(const Model& model, const PatchPressures& pressures) {
  Eigen::VectorXd D(static_cast<Eigen::Index>(pressures.patch.size()));
  for (size_t i = 0; i < pressures.patch.size(); ++i) {
    const int p = pressures.patch[i];
    D[static_cast<Eigen::Index>(i)] = model.patch_volume(p) / (2.0 * pressures.c_s[static_cast<size_t>(p)]);
  }
  return D;
}

void remove_penalty_rank_one(const Model& model, const PatchVolumes& volumes, SparseMatrix& K,
                             const PatchPressures& pressures) {
  if (K.nonZeros() != model.pattern().nonZeros())
    throw RuntimeError("penalty split: K is not the model's pattern");
  double* val = K.valuePtr();
  for (int p : pressures.patch) {
    const size_t nn = model.patch_nodes(p).size();
    const int* pos = model.patch_positions(p).data();
    const Eigen::VectorXd& dv = volumes.dv[p];
    const double k = 2.0 * pressures.c_s[static_cast<size_t>(p)] / model.patch_volume(p);
    for (size_t V = 0; V < 3 * nn; ++V)
      for (size_t a = 0; a < nn; ++a, ++pos)
        for (int i = 0; i < 3; ++i)
          val[*pos + i] -= k * dv[static_cast<Eigen::Index>(3 * a + i)] * dv[static_cast<Eigen::Index>(V)];
  }
}

}  // namespace mumodel::mechanics
