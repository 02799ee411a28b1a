// SPDX-License-Identifier: GPL-3.0-or-later
// The per-cell/per-node fields of a mesh artefact: fibre_direction a0 (constant or per region)
// and gamma (Eq. 6 tissue parameter, 0 tendon, 1 muscle) by regions; shared by `mesh box` and
// `mesh import`.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::geometry {

// The config's names of where a field is stored (Config::choice, name_of).
inline const std::vector<std::pair<std::string, FieldLocation>> kFieldLocations = {
    {"cell", FieldLocation::cell}, {"node", FieldLocation::node}};

// A region is a coordinate box (a cell belongs when its centroid, a node when its position, lies
// in [min, max]) or an existing cell set; it can name a new cell set and override a0 and gamma.
struct Region {
  std::string name;                   // cell set to create (empty: none)
  std::string cell_set;               // non-empty: the region is this existing cell set
  Vec3 min = Vec3::Constant(-std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(std::numeric_limits<double>::infinity());
  std::optional<double> gamma;
  std::optional<Vec3> fibre_direction;  // normalised
};

// The initialisers are the config's defaults (field_spec_from_config takes them from here).
struct FieldSpec {
  Vec3 fibre_direction = Vec3::UnitX();
  FieldLocation fibre_location = FieldLocation::cell;
  double gamma = 1.0;
  std::vector<Region> regions;  // applied in order: later regions override earlier ones
};

// Reads keys fibre_direction, fibre_location, gamma and regions of `cfg` (strict; see
// docs/tools/mesh.md).
FieldSpec field_spec_from_config(Config& cfg);
// Sets m.fibre_direction, m.fibre_location, m.gamma and the cell sets of named regions.
// InputError (naming `source`) when a region refers to an unknown cell set.
void apply_fields(Mesh& m, const FieldSpec& spec, const std::string& source);

}  // namespace mumodel::geometry
