// SPDX-License-Identifier: GPL-3.0-or-later
// The Q1-P0 pressure field split of the MPI path (Eq. 1's Newton systems, Eq. 2's penalty; see
// the header). Row P of the coupling is k_P e_P^T with e_P = dv_P / |dv_P| and the pressure
// block -k_P, k_P = 2 c_s |dv_P|^2 / V_P (c_s: the part of its material's penalty patch P's pressure
// carries): eliminating the pressure adds k_P e_P e_P^T = (2 c_s / V_P) dv_P dv_P^T back to K_uu, and a
// pressure row's residual s acts as the force s e_P.
#include "mumodel/mechanics/pressure_split.hpp"

#include <algorithm>

#include "mumodel/mechanics/penalty_split.hpp"
#include "mumodel/mechanics/petsc_check.hpp"

namespace mumodel::mechanics {
namespace {

using petsc::check;

// A diagonal matrix of n local rows (values set later).
Mat diagonal(PetscInt n) {
  Mat M = nullptr;
  check(MatCreateAIJ(PETSC_COMM_WORLD, n, n, PETSC_DETERMINE, PETSC_DETERMINE, 1, nullptr, 0, nullptr, &M),
        "MatCreateAIJ");
  PetscInt lo = 0, hi = 0;
  check(MatGetOwnershipRange(M, &lo, &hi), "MatGetOwnershipRange");
  for (PetscInt i = lo; i < hi; ++i) check(MatSetValue(M, i, i, 1.0, INSERT_VALUES), "MatSetValue");
  check(MatAssemblyBegin(M, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(M, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  return M;
}

// The split's documented defaults (docs/mechanics.md, "On N ranks"), unless PETSC_OPTIONS gives them;
// parallel.petsc_options, inserted after, overrides them.
void default_option(const char* name, const char* value) {
  PetscBool given = PETSC_FALSE;
  check(PetscOptionsHasName(nullptr, nullptr, name, &given), "PetscOptionsHasName");
  if (!given) check(PetscOptionsSetValue(nullptr, name, value), "PetscOptionsSetValue");
}

}  // namespace

PressureSplit::PressureSplit(const Model& local, const LocalPart& lp, const std::vector<PetscInt>& block,
                             const std::vector<char>& constrained, const NodeFrames& frames,
                             const std::vector<int>& frame_of, Mat A, MatNullSpace near_null, PC pc,
                             double keep)
    : local_(local),
      lp_(lp),
      block_(block),
      constrained_(constrained),
      frames_(frames),
      frame_of_(frame_of),
      pressures_(patch_pressures(local, keep)) {
  for (int p : pressures_.patch)
    if (lp.cell_owned[local.patch_cells(p).front()]) own_.push_back(p);
  const auto n_q = static_cast<PetscInt>(own_.size());
  PetscInt lo = 0, hi = 0;
  check(MatGetLocalSize(A, &n_u_, nullptr), "MatGetLocalSize");
  check(MatGetOwnershipRange(A, &lo, &hi), "MatGetOwnershipRange");
  // B with its fixed pattern (the free dofs of each owned patch), zeros until load().
  std::vector<PetscInt> dnnz(own_.size(), 0), onnz(own_.size(), 0), cols;
  std::vector<PetscScalar> zeros;
  for (size_t i = 0; i < own_.size(); ++i)
    for (std::int64_t a : local.patch_nodes(own_[i]))
      for (int k = 0; k < 3; ++k) {
        if (constrained[3 * lp.global_node[a] + k]) continue;
        const PetscInt col = 3 * block[a] + k;
        ++((col >= lo && col < hi) ? dnnz : onnz)[i];
      }
  check(MatCreateAIJ(PETSC_COMM_WORLD, n_q, n_u_, PETSC_DETERMINE, PETSC_DETERMINE, 0, dnnz.data(), 0,
                     onnz.data(), &B_),
        "MatCreateAIJ");
  // A rank's pressures follow those of the ranks before it (patches without a penalty have none).
  check(MatGetOwnershipRange(B_, &q_first_, nullptr), "MatGetOwnershipRange");
  for (size_t i = 0; i < own_.size(); ++i) {
    cols.clear();
    for (std::int64_t a : local.patch_nodes(own_[i]))
      for (int k = 0; k < 3; ++k)
        if (!constrained[3 * lp.global_node[a] + k]) cols.push_back(3 * block[a] + k);
    zeros.assign(cols.size(), 0.0);
    const PetscInt row = q_first_ + static_cast<PetscInt>(i);
    check(MatSetValues(B_, 1, &row, static_cast<PetscInt>(cols.size()), cols.data(), zeros.data(),
                       INSERT_VALUES),
          "MatSetValues");
  }
  check(MatAssemblyBegin(B_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(B_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  check(MatTranspose(B_, MAT_INITIAL_MATRIX, &Bt_), "MatTranspose");
  C_ = diagonal(n_q);
  Mat blocks[4] = {A, Bt_, B_, C_};
  check(MatCreateNest(PETSC_COMM_WORLD, 2, nullptr, 2, nullptr, blocks, &nest_), "MatCreateNest");
  check(MatNestGetISs(nest_, is_, nullptr), "MatNestGetISs");
  // Plain vectors in the nest's layout (each rank: its displacements, then its pressures).
  check(VecCreateMPI(PETSC_COMM_WORLD, n_u_ + n_q, PETSC_DETERMINE, &b_), "VecCreateMPI");
  check(VecDuplicate(b_, &x_), "VecDuplicate");
  check(VecSet(b_, 0.0), "VecSet");

  // GAMG on K_uu gets the rigid-body modes through the displacement index set.
  check(PetscObjectCompose(reinterpret_cast<PetscObject>(is_[0]), "nearnullspace",
                           reinterpret_cast<PetscObject>(near_null)),
        "PetscObjectCompose");
  check(ISSetBlockSize(is_[0], 3), "ISSetBlockSize");
  check(PCSetType(pc, PCFIELDSPLIT), "PCSetType");
  check(PCFieldSplitSetIS(pc, "u", is_[0]), "PCFieldSplitSetIS");
  check(PCFieldSplitSetIS(pc, "p", is_[1]), "PCFieldSplitSetIS");
  check(PCFieldSplitSetType(pc, PC_COMPOSITE_SCHUR), "PCFieldSplitSetType");
  check(PCFieldSplitSetSchurFactType(pc, PC_FIELDSPLIT_SCHUR_FACT_UPPER), "PCFieldSplitSetSchurFactType");
  // S ~ C - B diag(K_uu)^-1 B^T (PETSc's selfp; sparse: patches sharing a node couple), Jacobi. It
  // took fewer iterations than the pressure mass over the shear modulus (Stokes' estimate) at
  // 16x4x4 and 32x8x8 (docs/parallel.md).
  check(PCFieldSplitSetSchurPre(pc, PC_FIELDSPLIT_SCHUR_PRE_SELFP, nullptr), "PCFieldSplitSetSchurPre");
  default_option("-fieldsplit_u_ksp_type", "preonly");
  default_option("-fieldsplit_u_pc_type", "gamg");
  default_option("-fieldsplit_p_ksp_type", "preonly");
  default_option("-fieldsplit_p_pc_type", "jacobi");
}

PressureSplit::~PressureSplit() {
  MatDestroy(&nest_);
  MatDestroy(&B_);
  MatDestroy(&Bt_);
  MatDestroy(&C_);
  VecDestroy(&b_);
  VecDestroy(&x_);
}

const SparseMatrix& PressureSplit::displacement_block(const SparseMatrix& K) {
  K_uu_ = K;
  remove_penalty_rank_one(local_, volumes_, K_uu_, pressures_);
  if (!frames_.empty()) rotate_tangent(K_uu_, frame_of_, frames_);
  return K_uu_;
}

void PressureSplit::load() {
  std::vector<PetscInt> cols;
  std::vector<PetscScalar> vals;
  Eigen::VectorXd rotated;
  for (size_t i = 0; i < own_.size(); ++i) {
    const int p = own_[i];
    const double c = pressures_.c_s[static_cast<size_t>(p)];
    const auto& nodes = local_.patch_nodes(p);
    const Eigen::VectorXd* g = &volumes_.dv[p];
    if (!frames_.empty()) {  // B' = B T: each sliding node's 3 entries in its frame, Q^T dv_a
      rotated = *g;
      for (size_t a = 0; a < nodes.size(); ++a)
        if (const int f = frame_of_[nodes[a]]; f >= 0)
          rotated.segment<3>(3 * static_cast<Eigen::Index>(a)) =
              frames_.Q[static_cast<size_t>(f)].transpose() * g->segment<3>(3 * static_cast<Eigen::Index>(a));
      g = &rotated;
    }
    const Eigen::VectorXd& dv = *g;
    const double norm = dv.norm(), k = 2.0 * c * norm * norm / local_.patch_volume(p);
    cols.clear();
    vals.clear();
    for (size_t a = 0; a < nodes.size(); ++a)
      for (int j = 0; j < 3; ++j)
        if (!constrained_[3 * lp_.global_node[nodes[a]] + j]) {
          cols.push_back(3 * block_[nodes[a]] + j);
          vals.push_back(k * dv[static_cast<Eigen::Index>(3 * a + j)] / norm);
        }
    const PetscInt row = q_first_ + static_cast<PetscInt>(i);
    check(MatSetValues(B_, 1, &row, static_cast<PetscInt>(cols.size()), cols.data(), vals.data(),
                       INSERT_VALUES),
          "MatSetValues");
    check(MatSetValue(C_, row, row, -k, INSERT_VALUES), "MatSetValue");
  }
  for (Mat M : {B_, C_}) {
    check(MatAssemblyBegin(M, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
    check(MatAssemblyEnd(M, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  }
  check(MatTranspose(B_, MAT_REUSE_MATRIX, &Bt_), "MatTranspose");
  check(MatAssemblyBegin(nest_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(nest_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
}

Vec PressureSplit::rhs(Vec b) {
  const PetscScalar* from = nullptr;
  PetscScalar* to = nullptr;
  check(VecGetArrayRead(b, &from), "VecGetArrayRead");
  check(VecGetArray(b_, &to), "VecGetArray");
  std::copy(from, from + n_u_, to);  // the pressure rows stay 0
  check(VecRestoreArray(b_, &to), "VecRestoreArray");
  check(VecRestoreArrayRead(b, &from), "VecRestoreArrayRead");
  return b_;
}

void PressureSplit::displacement(Vec x) const {
  const PetscScalar* from = nullptr;
  PetscScalar* to = nullptr;
  check(VecGetArrayRead(x_, &from), "VecGetArrayRead");
  check(VecGetArray(x, &to), "VecGetArray");
  std::copy(from, from + n_u_, to);
  check(VecRestoreArray(x, &to), "VecRestoreArray");
  check(VecRestoreArrayRead(x_, &from), "VecRestoreArrayRead");
}

json PressureSplit::describe(PC pc) const {
  PCFieldSplitSchurPreType pre = PC_FIELDSPLIT_SCHUR_PRE_SELFP;
  Mat user = nullptr;
  check(PCFieldSplitGetSchurPre(pc, &pre, &user), "PCFieldSplitGetSchurPre");
  // PETSc 3.18 has no getter for the factorisation: the option, else the default set above.
  char fact[64] = "upper";
  PetscBool set = PETSC_FALSE;
  check(PetscOptionsGetString(nullptr, nullptr, "-pc_fieldsplit_schur_fact_type", fact, sizeof fact, &set),
        "PetscOptionsGetString");
  // One material: its pressures' penalty; several: one per material entry, 0 where it has none.
  const json penalty = pressures_.law.size() == 1 ? json(pressures_.law.front()) : json(pressures_.law);
  return json{{"pressures", "one per volume patch with a penalty (Q1-P0)"},
              {"pressure_penalty", penalty},
              {"schur_fact_type", fact},
              {"schur_precondition", PCFieldSplitSchurPreTypes[pre]}};
}

}  // namespace mumodel::mechanics
