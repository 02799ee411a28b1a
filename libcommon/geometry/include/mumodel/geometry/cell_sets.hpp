// SPDX-License-Identifier: GPL-3.0-or-later
// Named cell sets of a mesh by coordinate box (the cells whose centroid lies in it), for giving
// part of a mesh its own material (a bone block beside a muscle) after it was made.
#pragma once
#include <string>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::geometry {

struct CellSetSpec {
  std::string name;
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();  // box [m]; a cell belongs when its centroid lies in it
  std::vector<std::string> exclude;             // cell sets (of the mesh or defined before) left out
};

// The corners "min" and "max" [m] of a box entry of a set config (cell and node sets), both
// required, max >= min in every component; Config::fail naming the key otherwise.
void read_box_corners(Config& entry, const char* min_doc, const char* max_doc, Vec3& min, Vec3& max);

// The entries of the array `key` (e.g. "cell_sets"): {"name", "min", "max", "exclude"?}.
std::vector<CellSetSpec> cell_set_specs_from_config(Config& cfg, const std::string& key);

// Adds each set to m.cell_sets (ascending cell ids), in order, so that a later set can exclude
// an earlier one; InputError naming `source` and the set when the name is taken or holds '/',
// an excluded set is unknown, or the set comes out empty.
void add_cell_sets(Mesh& m, const std::vector<CellSetSpec>& specs, const std::string& source);

}  // namespace mumodel::geometry
