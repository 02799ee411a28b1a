// SPDX-License-Identifier: GPL-3.0-or-later
// The volumetric penalty of Eq. 2 split off the F-bar tangent (Eq. 1's Newton systems): with one
// J_bar = v_P / V_P per patch its energy is c V_P (J_bar - 1)^2, so K = K_uu + B^T D^-1 B with
// B's row P = d v_P / du and D = diag(V_P / (2 c)); K_uu holds no penalty-sized terms. Any part
// c_s <= c of the penalty can be split off the same way: K_uu then keeps the rank-one terms of
// c - c_s, a volumetric stiffness that can keep it definite where the pressure's geometric
// terms 2 c (J_bar - 1) d2v, which K_uu always holds, would not. With several materials each
// patch (one material: volume_patches keeps them apart) splits its own law's penalty; a patch
// without one (bone, or a muscle of penalty 0) has no pressure and keeps its whole tangent in K_uu.
#pragma once
#include "mumodel/mechanics/material.hpp"
#include "mumodel/mechanics/model.hpp"

namespace mumodel::mechanics {

// The part of the penalty the pressures carry, c_s = c^2 / (c + k) with k = keep 2 (c1 + c2) of
// the muscle: K_uu keeps c - c_s = c k / (c + k), about k where the penalty is far larger (the
// point: a compressible-solid stiffness that AMG handles), c / 2 where they are equal, and
// never all of it. keep 0: the whole penalty goes to the pressures.
double split_penalty(const Material& mat, double keep);

// Which patches carry a pressure, and how much of their penalty.
struct PatchPressures {
  std::vector<double> law;  // per material entry: split_penalty of a muscle law with c > 0, else 0
  std::vector<int> patch;   // the patches with a pressure, in increasing order (pressure i: patch[i])
  std::vector<double> c_s;  // per patch of the model: its law's entry of `law` (0: no pressure)
};
// RuntimeError if a patch holds cells of two materials (volume_patches never makes one).
PatchPressures patch_pressures(const Model& model, double keep);
// Whether some cell of the mesh has a law with a penalty (the split has a pressure somewhere).
bool has_penalty(const MaterialMap& mat, std::int64_t n_cells);

// B: one row per pressure, d v_P / du of its patch in the model's dof numbering (the tangent's columns).
SparseMatrix volume_gradients(const Model& model, const PatchVolumes& volumes,
                              const PatchPressures& pressures);

// D_P = V_P / (2 c_s) per pressure, the compliance of patch P's pressure.
Eigen::VectorXd pressure_compliance(const Model& model, const PatchPressures& pressures);

// K -= (2 c_s / V_P) dv_P dv_P^T for every patch with a pressure, in place on K's pattern
// (Model::pattern()): the tangent becomes K_uu.
void remove_penalty_rank_one(const Model& model, const PatchVolumes& volumes, SparseMatrix& K,
                             const PatchPressures& pressures);

}  // namespace mumodel::mechanics
