// SPDX-License-Identifier: GPL-3.0-or-later
// The volumetric penalty of Eq. 2 split off the F-bar tangent (Eq. 1's Newton systems): with one
// J_bar = v_P / V_P per patch its energy is c V_P (J_bar - 1)^2, so K = K_uu + B^T D^-1 B with
// B's row P = d v_P / du and D = diag(V_P / (2 c)); K_uu holds no penalty-sized terms.
#pragma once
#include "mumodel/mechanics/model.hpp"

namespace mumodel::mechanics {

// B: one row per patch, d v_P / du in the model's dof numbering (the tangent's columns).
SparseMatrix volume_gradients(const Model& model, const PatchVolumes& volumes);

// D_P = V_P / (2 c), the compliance of patch P's pressure (c = the material's penalty > 0).
Eigen::VectorXd pressure_compliance(const Model& model);

// K -= (2 c / V_P) dv_P dv_P^T for every patch, in place on K's pattern (Model::pattern()):
// the tangent becomes K_uu.
void remove_penalty_rank_one(const Model& model, const PatchVolumes& volumes, SparseMatrix& K);

}  // namespace mumodel::mechanics
