// SPDX-License-Identifier: GPL-3.0-or-later
// The near-null space of the Newton systems of Eq. 1 under PETSc (see near_null_space.hpp): the
// whole mesh's rigid-body modes as PETSc makes them, or each material's, orthonormalised here.
#include "mumodel/mechanics/near_null_space.hpp"

#include "mumodel/mechanics/petsc_check.hpp"
#include "mumodel/mechanics/rigid_modes.hpp"

namespace mumodel::mechanics {

using petsc::check;

MatNullSpace near_null_space(Vec like, const Mesh& mesh, const MaterialMap& mat,
                             const std::vector<std::int64_t>& owned_nodes, NearNull kind,
                             const NodeFrames& frames, const std::vector<int>& frame_of,
                             const std::function<void(double*, int)>& sum) {
  MatNullSpace out = nullptr;
  const bool one_body = kind == NearNull::rigid || mat.single();
  if (one_body && frames.empty()) {
    Vec coords = nullptr;
    check(VecDuplicate(like, &coords), "VecDuplicate");
    check(VecSetBlockSize(coords, 3), "VecSetBlockSize");
    PetscScalar* c = nullptr;
    check(VecGetArray(coords, &c), "VecGetArray");
    for (size_t i = 0; i < owned_nodes.size(); ++i)
      for (int k = 0; k < 3; ++k) c[3 * i + k] = mesh.nodes(owned_nodes[i], k);
    check(VecRestoreArray(coords, &c), "VecRestoreArray");
    check(MatNullSpaceCreateRigidBody(coords, &out), "MatNullSpaceCreateRigidBody");
    check(VecDestroy(&coords), "VecDestroy");
    return out;
  }
  const std::vector<int> body =
      one_body ? std::vector<int>(static_cast<size_t>(mesh.n_nodes()), 0) : node_bodies(mesh, mat);
  const int n_bodies = one_body ? 1 : static_cast<int>(mat.laws.size());
  Eigen::MatrixXd modes = rigid_modes(mesh, owned_nodes, body, body_centres(mesh, body, n_bodies));
  // A rotation per node keeps every inner product of two modes: the Gram matrix is the same.
  for (Eigen::Index j = 0; j < modes.cols(); ++j) {
    Eigen::VectorXd m = modes.col(j);
    rotate_vector(m, frame_of, frames, true);
    modes.col(j) = m;
  }
  Eigen::MatrixXd gram = modes.transpose() * modes;
  sum(gram.data(), static_cast<int>(gram.size()));
  const Eigen::MatrixXd q = orthonormalised(modes, gram);
  std::vector<Vec> vecs(static_cast<size_t>(q.cols()), nullptr);
  for (Eigen::Index j = 0; j < q.cols(); ++j) {
    check(VecDuplicate(like, &vecs[j]), "VecDuplicate");
    PetscScalar* v = nullptr;
    check(VecGetArray(vecs[j], &v), "VecGetArray");
    for (Eigen::Index r = 0; r < q.rows(); ++r) v[r] = q(r, j);
    check(VecRestoreArray(vecs[j], &v), "VecRestoreArray");
  }
  check(MatNullSpaceCreate(PetscObjectComm(reinterpret_cast<PetscObject>(like)), PETSC_FALSE,
                           static_cast<PetscInt>(vecs.size()), vecs.data(), &out),
        "MatNullSpaceCreate");
  for (Vec& v : vecs) check(VecDestroy(&v), "VecDestroy");
  return out;
}

}  // namespace mumodel::mechanics
