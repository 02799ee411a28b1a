// SPDX-License-Identifier: GPL-3.0-or-later
// `mesh fibres --laplace`: a fibre field a0 for any mesh, the normalised gradient of a potential
// phi solving the Laplace equation (linear FE) with phi = 0 on one node set and 1 on another.
#pragma once
#include <string>

#include "mumodel/mesh.hpp"

namespace mumodel::geometry {

struct LaplaceOptions {
  std::string from_set = "origin";               // node set held at phi = 0
  std::string to_set = "insertion";              // node set held at phi = 1
  std::string of;                                // cell set the problem is solved on (empty: the whole mesh)
  double min_gradient = 1e-8;                    // |grad phi| * cell diameter below this: a0 undefined
  FieldLocation location = FieldLocation::cell;  // node: also node_direction (see below)
};

struct LaplaceResult {
  Eigen::VectorXd phi;                     // per node (with `of`: 0 at nodes outside the cell set)
  MatX3 direction;                         // per cell, unit grad phi at the cell's reference centroid (with
                                           // `of`: zero rows outside the cell set)
  std::vector<std::int64_t> cells;         // the cells solved on, ascending (all, or those of `of`)
  std::int64_t cells_from_neighbours = 0;  // cells with phi constant, given their neighbours' mean a0
  MatX3 node_direction;  // location node: per node, the cells' volume-weighted mean, tangent
                         // to the free surface (boundary nodes in neither set)
};

// Assembles the stiffness matrix of -div grad phi = 0 (Galerkin, the cells' own shape functions
// and fe_quadrature()), eliminates the two node sets and factorises with SimplicialLDLT.
// A cell where the gradient vanishes (all its nodes in one set) takes the normalised mean a0 of
// the cells sharing a node with it, repeated inward until every cell has one.
// With `of`, the same on that cell set alone (its cells and nodes; the node sets restricted to
// them): each head of a muscle gets its own potential between its origin and its insertion.
// InputError for an unknown or empty set, sets that share nodes, a connected component of the
// mesh (or cell set) that touches only one set or neither, and cells no defined a0 can reach.
LaplaceResult laplace_fibres(const Mesh& m, const LaplaceOptions& opt, const std::string& source);

}  // namespace mumodel::geometry
