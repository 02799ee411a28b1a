// SPDX-License-Identifier: GPL-3.0-or-later
// The near-null space GAMG builds its coarse spaces from, for the owned rows of the Newton
// systems of Eq. 1 on N ranks: the rigid-body modes of the whole mesh, or of each material
// (parallel.near_null, rigid_modes.hpp).
#pragma once
#include <petscmat.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "mumodel/mechanics/material_map.hpp"
#include "mumodel/mechanics/parallel_options.hpp"
#include "mumodel/mechanics/sliding.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::mechanics {

// A near-null space for matrices whose rows are laid out as `like` (block size 3): this rank's
// rows are the 3 dofs of `owned_nodes` (mesh node ids, in row order). rigid, and any kind with
// one material: PETSc's six rigid-body modes of the reference coordinates; rigid_per_material
// with several: six for each material's nodes (node_bodies), orthonormalised over every rank's
// rows, whose Gram matrix `sum` adds up over the ranks (the same bits on every rank). With
// sliding nodes (`frames`, `frame_of` per owned node) the systems are in their frames (K' = T^T
// K T), and so is every mode: T^T m at those nodes (made here, not by PETSc, in either kind).
MatNullSpace near_null_space(Vec like, const Mesh& mesh, const MaterialMap& mat,
                             const std::vector<std::int64_t>& owned_nodes, NearNull kind,
                             const NodeFrames& frames, const std::vector<int>& frame_of,
                             const std::function<void(double*, int)>& sum);

}  // namespace mumodel::mechanics
