// SPDX-License-Identifier: GPL-3.0-or-later
// Structured meshes of a box (`mesh box`): hex8, tet4 (each hex split into 6 tets along its
// main diagonal) and quad4 cross-sections at z = 0; node/side sets for every face.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/geometry/fields.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::geometry {

// The initialisers are the config's defaults (box_spec_from_config takes them from here).
struct BoxSpec {
  CellType cell_type = CellType::hex8;
  Vec3 origin = Vec3::Zero();                   // [m]
  Vec3 size = Vec3(0.04, 0.01, 0.01);           // [m]; size[2] unused for quad4
  std::array<std::int64_t, 3> cells{8, 2, 2};   // per axis; cells[2] unused for quad4
  FieldSpec fields;
};

// A spec with default fields (a0 = x, gamma = 1 everywhere, no regions).
BoxSpec box_spec(CellType t, const Vec3& size, std::array<std::int64_t, 3> cells, const Vec3& origin = Vec3::Zero());

// Tendon (gamma 0) over both ends of the box along x, each L_t long with
// (L - 2 L_t) / (2 L_t) = muscle_to_tendon: the musculotendon cuboid of Sect. 2.3.2.
std::vector<Region> tendon_end_regions(const BoxSpec& spec, double muscle_to_tendon);

// Reads the `mesh box` config (keys cell_type, origin, size, cells and the field keys).
BoxSpec box_spec_from_config(Config& cfg);
// Node (i, j, k) has index i + (nx+1) (j + (ny+1) k); hex/quad cells run x fastest, and the
// six tets of a hex are consecutive. Node and side sets xmin, xmax, ymin, ymax (and zmin, zmax
// in 3D); cell sets of named regions.
Mesh make_box(const BoxSpec& spec);

}  // namespace mumodel::geometry
