// SPDX-License-Identifier: GPL-3.0-or-later
// Fibre direction and gamma fields by regions (Eq. 6 tissue interpolation parameter gamma).
#include "mumodel/geometry/fields.hpp"

#include <cmath>

#include "mumodel/errors.hpp"

namespace mumodel::geometry {
namespace {

Vec3 unit_direction(Config& cfg, const std::string& key, const std::vector<double>& v) {
  Vec3 d(v[0], v[1], v[2]);
  if (!(d.norm() > 0)) cfg.fail(key, "a non-zero direction vector");
  return d.normalized();
}

bool in_box(const Region& r, const Vec3& x) {
  return (x.array() >= r.min.array()).all() && (x.array() <= r.max.array()).all();
}

const char* const kNameDoc = "cell set to create from the region's cells (empty: none)";
const char* const kCellSetDoc = "existing cell set (e.g. a Gmsh physical group) as the region";
const char* const kMinDoc = "lower corner of the region box";
const char* const kMaxDoc = "upper corner of the region box";
const char* const kGammaDoc = "gamma inside the region";
const char* const kDirectionDoc = "a0 inside the region";

// The keys of a region, declared so that the schema shows them also when there is none.
void declare_region_keys(Config& cfg) {
  cfg.optional("regions[].name", "string", "", "any string", kNameDoc, "");
  cfg.optional("regions[].cell_set", "string", "", "any string", kCellSetDoc, "");
  cfg.optional("regions[].min", "numbers", "m", "3 numbers, each any finite", kMinDoc);
  cfg.optional("regions[].max", "numbers", "m", "3 numbers, each any finite", kMaxDoc);
  cfg.optional("regions[].gamma", "number", "1", "[0, 1]", kGammaDoc);
  cfg.optional("regions[].fibre_direction", "numbers", "1", "3 numbers, each any finite", kDirectionDoc);
}

}  // namespace

FieldSpec field_spec_from_config(Config& cfg) {
  const FieldSpec d;  // the defaults
  FieldSpec s;
  const auto dir =
      cfg.numbers("fibre_direction", {d.fibre_direction[0], d.fibre_direction[1], d.fibre_direction[2]}, 3,
                  Range::any(), "1", "fibre direction a0 everywhere outside regions (normalised)");
  s.fibre_direction = unit_direction(cfg, "fibre_direction", dir);
  s.fibre_location = cfg.choice("fibre_location", d.fibre_location, kFieldLocations,
                                "where a0 is stored: per cell, or per node (interpolated in cells)");
  s.gamma = cfg.number("gamma", d.gamma, Range::closed(0.0, 1.0), "1",
                       "tissue parameter outside regions (Eq. 6): 0 tendon, 1 muscle");
  std::vector<Config> regions = cfg.children("regions");
  declare_region_keys(cfg);
  for (Config r : regions) {
    Region g;
    g.name = r.string("name", "", {}, kNameDoc);
    g.cell_set = r.string("cell_set", "", {}, kCellSetDoc);
    if (auto v = r.numbers_optional("min", 3, Range::any(), "m", kMinDoc))
      g.min = Vec3((*v)[0], (*v)[1], (*v)[2]);
    if (auto v = r.numbers_optional("max", 3, Range::any(), "m", kMaxDoc))
      g.max = Vec3((*v)[0], (*v)[1], (*v)[2]);
    if (!g.cell_set.empty() && (r.has("min") || r.has("max")))
      r.fail("cell_set", "either cell_set or min/max, not both");
    if ((g.min.array() > g.max.array()).any()) r.fail("max", "max >= min in every component");
    g.gamma = r.number_optional("gamma", Range::closed(0.0, 1.0), "1", kGammaDoc);
    if (auto v = r.numbers_optional("fibre_direction", 3, Range::any(), "1", kDirectionDoc))
      g.fibre_direction = unit_direction(r, "fibre_direction", *v);
    s.regions.push_back(g);
  }
  return s;
}

void apply_fields(Mesh& m, const FieldSpec& in, const std::string& source) {
  FieldSpec spec = in;
  auto normalise = [&](Vec3& d) {
    require_input(d.allFinite() && d.norm() > 0, source + ": fibre directions must be non-zero and finite");
    d.normalize();
  };
  normalise(spec.fibre_direction);
  for (Region& r : spec.regions)
    if (r.fibre_direction) normalise(*r.fibre_direction);
  const std::int64_t nc = m.n_cells(), nn = m.n_nodes();
  const bool on_nodes = spec.fibre_location == FieldLocation::node;
  m.fibre_location = spec.fibre_location;
  m.fibre_direction.resize(on_nodes ? nn : nc, 3);
  m.fibre_direction.rowwise() = spec.fibre_direction.transpose();
  m.gamma = Eigen::VectorXd::Constant(nc, spec.gamma);
  std::vector<Vec3> centroid(static_cast<std::size_t>(nc));
  for (std::int64_t c = 0; c < nc; ++c) centroid[c] = m.centroid(c);
  const int npc = nodes_per_cell(m.cell_type);
  for (const Region& r : spec.regions) {
    std::vector<char> cell_in(static_cast<std::size_t>(nc), 0);
    if (!r.cell_set.empty()) {
      auto it = m.cell_sets.find(r.cell_set);
      require_input(it != m.cell_sets.end(),
                    source + ": region refers to unknown cell set '" + r.cell_set + "'");
      for (auto c : it->second) cell_in[c] = 1;
    } else {
      for (std::int64_t c = 0; c < nc; ++c) cell_in[c] = in_box(r, centroid[c]);
    }
    std::vector<std::int64_t> members;
    for (std::int64_t c = 0; c < nc; ++c) {
      if (!cell_in[c]) continue;
      members.push_back(c);
      if (r.gamma) m.gamma[c] = *r.gamma;
      if (r.fibre_direction && !on_nodes) m.fibre_direction.row(c) = r.fibre_direction->transpose();
    }
    if (r.fibre_direction && on_nodes) {
      // Node-located a0: a node belongs to a box region by its position, to a cell-set region
      // when it is a node of one of the set's cells.
      std::vector<char> node_in(static_cast<std::size_t>(nn), 0);
      if (!r.cell_set.empty()) {
        for (auto c : members)
          for (int i = 0; i < npc; ++i) node_in[m.cells(c, i)] = 1;
      } else {
        for (std::int64_t n = 0; n < nn; ++n) node_in[n] = in_box(r, m.nodes.row(n).transpose());
      }
      for (std::int64_t n = 0; n < nn; ++n)
        if (node_in[n]) m.fibre_direction.row(n) = r.fibre_direction->transpose();
    }
    if (!r.name.empty()) {
      require_input(!m.cell_sets.count(r.name),
                    source + ": region name '" + r.name + "' already names a cell set");
      m.cell_sets[r.name] = members;
    }
  }
}

}  // namespace mumodel::geometry
