// SPDX-License-Identifier: GPL-3.0-or-later
// parallel.solver "pressure_split": the Newton systems of Eq. 1 solved as the Q1-P0 saddle point
// [K_uu B^T; B -D] [du; q] = [r; 0] (one pressure per F-bar patch, penalty_split.hpp), which
// eliminates to K du = r exactly, with PETSc's Schur field split: GAMG on K_uu, the diagonal
// Schur complement estimate C - B diag(K_uu)^-1 B^T. The pressures are scaled so that every row's residual is
// a force. Only the patches whose material has a penalty have a pressure (PatchPressures); with sliding nodes
// the system is in their rotated frames (K_uu' = T^T K_uu T, B' = B T).
#pragma once
#include <petscksp.h>

#include <memory>

#include "mumodel/config.hpp"
#include "mumodel/mechanics/model.hpp"
#include "mumodel/mechanics/partition.hpp"
#include "mumodel/mechanics/penalty_split.hpp"
#include "mumodel/mechanics/sliding.hpp"

namespace mumodel::mechanics {

class PressureSplit {
 public:
  // `local`: the rank's model (own and ghost patches of lp); `block`: local node -> PETSc block
  // row of the displacement matrix `A` (owned rows of K_uu, loaded by the caller); `constrained`
  // per global dof (in the sliding nodes' frames); `frames` and `frame_of` (per local node) the
  // sliding nodes' frames (empty: none); `keep` parallel.split_keep (patch_pressures). Makes `pc`
  // a Schur field split over [u; q] with A as its displacement block.
  PressureSplit(const Model& local, const LocalPart& lp, const std::vector<PetscInt>& block,
                const std::vector<char>& constrained, const NodeFrames& frames,
                const std::vector<int>& frame_of, Mat A, MatNullSpace near_null, PC pc, double keep);
  ~PressureSplit();
  PressureSplit(const PressureSplit&) = delete;
  PressureSplit& operator=(const PressureSplit&) = delete;

  // Filled by the assembly of the tangent (Model::assemble).
  PatchVolumes& volumes() { return volumes_; }
  // K_uu of the assembled local tangent K, in the sliding frames (the caller loads its owned rows into A).
  const SparseMatrix& displacement_block(const SparseMatrix& K);
  // The coupling and pressure blocks of the current tangent, once A holds K_uu.
  void load();
  Mat matrix() const { return nest_; }
  // Copies the displacement right-hand side b (A's layout) into the saddle point's; after the
  // solve, its displacement part into x.
  Vec rhs(Vec b);
  void displacement(Vec x) const;
  Vec solution() const { return x_; }
  json describe(PC pc) const;

 private:
  const Model& local_;
  const LocalPart& lp_;
  const std::vector<PetscInt>& block_;
  const std::vector<char>& constrained_;
  const NodeFrames& frames_;
  const std::vector<int>& frame_of_;
  PatchPressures pressures_;
  std::vector<int> own_;  // local patches with a pressure that this rank owns, in pressure order
  PetscInt q_first_ = 0, n_u_ = 0;
  PatchVolumes volumes_;
  SparseMatrix K_uu_;
  Mat B_ = nullptr, Bt_ = nullptr, C_ = nullptr, nest_ = nullptr;
  Vec b_ = nullptr, x_ = nullptr;
  IS is_[2] = {nullptr, nullptr};
};

}  // namespace mumodel::mechanics
