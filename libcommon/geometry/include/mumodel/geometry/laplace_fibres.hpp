// SPDX-License-Identifier: GPL-3.0-or-later
// `mesh fibres --laplace`: a fibre field a0 for any mesh, the normalised gradient of a potential
// phi solving the Laplace equation (linear FE) with phi = 0 on one node set and 1 on another.
#pragma once
#include <string>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::geometry {

// The initialisers are the config's defaults (laplace_runs_from_config takes them from here).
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

// One potential of `mesh fibres`: its cell set (empty: the whole mesh) and its two node sets.
struct LaplaceRun {
  std::string of, from, to;
};

// The config of `mesh fibres` (keys in docs/tools/mesh.md) with the command line's --from, --to
// and --of (empty: not given) taken in: the options and the potentials to solve, one per entry
// of 'runs' or the one the options name.
std::vector<LaplaceRun> laplace_runs_from_config(Config& cfg, LaplaceOptions& opt, const std::string& from,
                                                 const std::string& to, const std::string& of);

// Replaces m's a0 with the potentials' fields in turn, each on its cells; a cell in two runs'
// sets is refused. Returns what the artefact records as derived values (cells that took their
// neighbours' a0, per run and in all). `source` names the mesh in messages.
json apply_laplace_runs(Mesh& m, const std::vector<LaplaceRun>& runs, const LaplaceOptions& opt,
                        const std::string& source);

}  // namespace mumodel::geometry
