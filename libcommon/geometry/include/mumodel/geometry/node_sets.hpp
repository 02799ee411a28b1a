// SPDX-License-Identifier: GPL-3.0-or-later
// Named node sets of a mesh's surface nodes: inside a coordinate box, or within a distance of a
// closed surface file or of another cell set (an origin on a bone, an insertion on the mandible);
// the surfaces of cell sets and the interfaces between them.
#pragma once
#include <string>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::geometry {

struct NodeSetSpec {
  std::string name;
  // Candidates: the surface nodes of this cell set (its outer boundary and its interfaces with
  // other sets); empty: the nodes of the mesh's boundary.
  std::string of;
  enum class Kind { box, near_surface, near_set } kind = Kind::box;
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();  // box [m]
  bool clip = false;                   // near_surface / near_set with a box: only candidates inside it
  std::vector<std::string> exclude;    // node sets (defined before this one) whose nodes are left out
  std::string surface;                 // near_surface: closed surface file
  double surface_scale = 1;            // its file unit to metres
  double repair_volume_change = 0.01;  // as SurfaceMeshOptions (the surface is repaired alike)
  std::string near_set;                // near_set: the other cell set
  double within = 0;                   // [m] largest distance (inside a surface counts as 0)
};

// The entries of the array `key` (e.g. "node_sets"): {"name", "of"?} plus either "min"/"max"
// (a box), or "near" (surface file, "near_scale" its unit, default `default_scale`) or
// "near_set" (a cell set), with "within" [m], optionally clipped to a box "min"/"max"; "exclude"
// lists node sets whose nodes it leaves out (two heads' origins that share interface nodes).
std::vector<NodeSetSpec> node_set_specs_from_config(Config& cfg, const std::string& key,
                                                    double default_scale);

// InputError (naming `source` and the set) when a spec's `of` or `near_set` is not in `known`:
// the check before meshing, where the cell sets are known from the config.
void require_known_cell_sets(const std::vector<NodeSetSpec>& specs, const std::vector<std::string>& known,
                             const std::string& source);

// Adds each set to m.node_sets (ascending node ids); InputError naming `source` and the set
// when a name is reserved or taken, a cell set is unknown, or the set comes out empty.
void add_node_sets(Mesh& m, const std::vector<NodeSetSpec>& specs, const std::string& source);

// Faces of the cells in `cells` that no other cell of `cells` shares, as (cell, local face),
// outward from the set; sorted by cell then face.
std::vector<Side> set_surface_sides(const Mesh& m, const std::vector<std::int64_t>& cells);

// Nodes of those faces, ascending.
std::vector<std::int64_t> side_nodes(const Mesh& m, const std::vector<Side>& sides);

// For every pair of cell sets A < B (by name) that share faces: side set and node set
// "interface:A:B", the faces from A's cells (outward from A) and their nodes.
void add_interface_sets(Mesh& m);

std::string interface_set_name(const std::string& a, const std::string& b);

}  // namespace mumodel::geometry
