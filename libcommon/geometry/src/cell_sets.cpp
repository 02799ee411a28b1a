// SPDX-License-Identifier: GPL-3.0-or-later
// Cell sets by coordinate box (see cell_sets.hpp): the centroid decides, so a box whose faces lie
// on node planes takes whole layers of cells without round-off at its faces.
#include "mumodel/geometry/cell_sets.hpp"

#include <algorithm>
#include <iterator>

#include "mumodel/errors.hpp"

namespace mumodel::geometry {

namespace {
const char* const kNameDoc = "name of the cell set";
const char* const kMinDoc = "lower corner of the box: cells whose centroid lies in [min, max]";
const char* const kMaxDoc = "upper corner of the box";
const char* const kExcludeExpected = "an array of cell set names";
const char* const kExcludeDoc =
    "cell sets (in the mesh or defined before this one) whose cells this set leaves out";
}  // namespace

void read_box_corners(Config& b, const char* min_doc, const char* max_doc, Vec3& min, Vec3& max) {
  const auto lo = b.numbers_optional("min", 3, Range::any(), "m", min_doc);
  const auto hi = b.numbers_optional("max", 3, Range::any(), "m", max_doc);
  if (!lo || !hi) b.fail(lo ? "max" : "min", "a corner [x, y, z] in metres");
  min = Vec3((*lo)[0], (*lo)[1], (*lo)[2]);
  max = Vec3((*hi)[0], (*hi)[1], (*hi)[2]);
  if ((min.array() > max.array()).any()) b.fail("max", "max >= min in every component");
}

std::vector<CellSetSpec> cell_set_specs_from_config(Config& cfg, const std::string& key) {
  std::vector<CellSetSpec> out;
  std::vector<Config> elements = cfg.children(key);
  const std::string e = key + "[].";
  cfg.optional(e + "name", "string", "", "a non-empty name", kNameDoc);
  cfg.optional(e + "min", "numbers", "m", "3 numbers, each any finite", kMinDoc);
  cfg.optional(e + "max", "numbers", "m", "3 numbers, each any finite", kMaxDoc);
  cfg.optional(e + "exclude", "strings", "", kExcludeExpected, kExcludeDoc);
  for (Config b : elements) {
    CellSetSpec s;
    s.name = b.string("name", "", {}, kNameDoc);
    if (s.name.empty()) b.fail("name", "a non-empty cell set name");
    read_box_corners(b, kMinDoc, kMaxDoc, s.min, s.max);
    if (b.has("exclude")) s.exclude = *b.strings_optional("exclude", kExcludeExpected, kExcludeDoc);
    out.push_back(s);
  }
  return out;
}

void add_cell_sets(Mesh& m, const std::vector<CellSetSpec>& specs, const std::string& source) {
  for (const auto& s : specs) {
    const std::string what = source + ": cell set '" + s.name + "'";
    require_input(s.name.find('/') == std::string::npos, what + ": '/' is not allowed in a name");
    require_input(!m.cell_sets.count(s.name), what + " exists already in the mesh");
    std::vector<std::int64_t> ids;
    for (std::int64_t c = 0; c < m.n_cells(); ++c) {
      const Vec3 x = m.centroid(c);
      if ((x.array() >= s.min.array()).all() && (x.array() <= s.max.array()).all()) ids.push_back(c);
    }
    require_input(!ids.empty(), what + ": no cell centroid lies in its box (min, max)");
    for (const auto& other : s.exclude) {
      auto it = m.cell_sets.find(other);
      require_input(it != m.cell_sets.end(),
                    what + ": 'exclude' names '" + other +
                        "', which is not a cell set of the mesh or defined before it");
      std::vector<std::int64_t> drop = it->second, kept;
      std::sort(drop.begin(), drop.end());
      std::set_difference(ids.begin(), ids.end(), drop.begin(), drop.end(), std::back_inserter(kept));
      ids.swap(kept);
    }
    require_input(!ids.empty(), what + ": nothing is left after 'exclude'");
    m.cell_sets[s.name] = ids;
  }
}

}  // namespace mumodel::geometry
