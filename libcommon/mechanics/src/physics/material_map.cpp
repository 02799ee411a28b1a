// SPDX-License-Identifier: GPL-3.0-or-later
// The per-cell-set material config of fe-solve (material_map.hpp): every cell exactly one law.
#include "mumodel/mechanics/material_map.hpp"

#include <map>

#include "mumodel/errors.hpp"

namespace mumodel::mechanics {

static const char* law_name(Law l) { return l == Law::bone ? "bone" : "muscle"; }

json MaterialMap::by_set() const {
  json j = json::object();
  for (size_t i = 0; i < laws.size(); ++i) {
    if (sets[i].empty()) j["(whole mesh)"] = law_name(laws[i].law);
    for (const std::string& s : sets[i]) j[s] = law_name(laws[i].law);
  }
  return j;
}

MaterialMap MaterialMap::restricted(const std::vector<std::int64_t>& cells) const {
  MaterialMap m = *this;
  if (cell.empty()) return m;
  m.cell.resize(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) m.cell[i] = cell[static_cast<size_t>(cells[i])];
  return m;
}

MaterialMap single_material(const Material& m) { return MaterialMap{{m}, {{}}, {}}; }

namespace {
const char* const kLawDoc = "muscle: Eqs. 2-6 (tendon by gamma); bone: compressible neo-Hookean (E, nu)";
const char* const kSetsExpected = "a non-empty array of cell set names";
const char* const kSetsDoc = "the names of the mesh's cell sets this law holds in";
}  // namespace

void declare_materials(Config& cfg) {
  cfg.optional("materials", "objects", "", "1 to 254 JSON objects",
               "a law per group of cell sets, in place of the single material: each entry takes sets, law "
               "and the keys of its law (muscle: the keys above; bone: E and nu)");
  cfg.optional("materials[].sets", "strings", "", kSetsExpected, kSetsDoc);
  cfg.optional("materials[].law", "string", "", "\"muscle\", \"bone\"", kLawDoc);
  // The bone law's keys as its reader declares them (a muscle entry's are those of the file).
  Config bone = Config::empty();
  read_bone(bone);
  for (const ParamSpec& p : bone.schema())
    cfg.optional("materials[]." + p.key, p.type, p.unit, p.allowed, p.doc, p.value);
}

MaterialMap read_materials(Config& cfg, const Mesh& mesh) {
  if (!cfg.has("materials")) {
    MaterialMap single = single_material(read_material(cfg));
    declare_materials(cfg);
    return single;
  }
  MaterialMap map;
  constexpr int none = -1;
  std::vector<int> owner(static_cast<size_t>(mesh.n_cells()), none);
  std::map<std::string, size_t> set_entry;
  std::vector<Config> entries = cfg.children("materials");
  require_input(!entries.empty() && entries.size() < 255,
                cfg.where("materials") + ": expected 1 to 254 entries of {\"sets\", \"law\", ...}");
  for (size_t e = 0; e < entries.size(); ++e) {
    Config& c = entries[e];
    const Law law = c.choice("law", Material{}.law, kLaws, kLawDoc);
    map.laws.push_back(law == Law::bone ? read_bone(c) : read_material(c));
    const auto js = c.strings_optional("sets", kSetsExpected, kSetsDoc);
    if (!js || js->empty()) c.fail("sets", kSetsExpected);
    std::vector<std::string> names;
    for (const std::string& name : *js) {
      const auto it = mesh.cell_sets.find(name);
      if (it == mesh.cell_sets.end()) {
        std::string known;
        for (const auto& kv : mesh.cell_sets) known += (known.empty() ? "" : ", ") + kv.first;
        throw InputError(c.where("sets") + ": cell set '" + name +
                         "' is not in the mesh (its cell sets: " + (known.empty() ? "none" : known) + ")");
      }
      if (auto prev = set_entry.find(name); prev != set_entry.end())
        throw InputError(c.where("sets") + ": cell set '" + name + "' already has a material (entry " +
                         std::to_string(prev->second) + "); one material per set");
      set_entry[name] = e;
      for (std::int64_t cell : it->second) {
        int& o = owner[static_cast<size_t>(cell)];
        if (o != none && o != static_cast<int>(e))
          throw InputError(c.where("sets") + ": cell " + std::to_string(cell) + " of set '" + name +
                           "' is also in a set of materials entry " + std::to_string(o) +
                           "; one material per cell");
        o = static_cast<int>(e);
      }
      names.push_back(name);
    }
    map.sets.push_back(names);
  }
  map.cell.resize(owner.size());
  for (size_t c = 0; c < owner.size(); ++c) {
    if (owner[c] == none)
      throw InputError(cfg.where("materials") + ": cell " + std::to_string(c) +
                       " is in no cell set of any entry (every cell needs a material)");
    map.cell[c] = static_cast<std::uint8_t>(owner[c]);
  }
  return map;
}

}  // namespace mumodel::mechanics
