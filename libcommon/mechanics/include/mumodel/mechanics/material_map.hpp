// SPDX-License-Identifier: GPL-3.0-or-later
// Which constitutive law (material.hpp: the muscle of Eqs. 2-6 or bone) each cell of the mesh
// has: one material for the whole mesh, or one per group of cell sets.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/mechanics/material.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::mechanics {

struct MaterialMap {
  std::vector<Material> laws;                  // one per entry of the config
  std::vector<std::vector<std::string>> sets;  // the cell sets of each law (empty: whole mesh)
  std::vector<std::uint8_t> cell;              // law of every cell; empty: all cells law 0

  int of_cell(std::int64_t c) const { return cell.empty() ? 0 : cell[static_cast<size_t>(c)]; }
  bool single() const { return laws.size() == 1; }
  // Set name -> law name ("muscle"/"bone"), for the result's provenance.
  json by_set() const;
  // The same map for the cells `cells` of this one (a rank's local mesh).
  MaterialMap restricted(const std::vector<std::int64_t>& cells) const;
};

// The whole mesh of one law (the single-material config, and tests).
MaterialMap single_material(const Material& m);

// Reads the material config: without a key "materials", the single muscle material of
// read_material; with "materials" (an array of {"sets": [...], "law": "muscle"|"bone", ...the
// law's keys}), one law per group of cell sets. InputError naming the file and key for an
// unknown set, a set under two entries, a cell in no set or in sets of two laws.
MaterialMap read_materials(Config& cfg, const Mesh& mesh);
// Declares "materials", read only when present, for the schema (--print-defaults=table).
void declare_materials(Config& cfg);

}  // namespace mumodel::mechanics
