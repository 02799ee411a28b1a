// SPDX-License-Identifier: GPL-3.0-or-later
// Node sets by boxes and by proximity (CGAL AABB distances in cgal_distance.cpp), surfaces of
// cell sets and the interfaces between cell sets.
#include "mumodel/geometry/node_sets.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <set>

#include "cgal_distance.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/geometry/cell_sets.hpp"

namespace mumodel::geometry {

namespace {

using FaceKey = std::vector<std::int64_t>;

FaceKey face_key(const Mesh& m, const Side& s) {
  FaceKey k;
  for (int a : face_nodes(m.cell_type, s.face)) k.push_back(m.cells(s.cell, a));
  std::sort(k.begin(), k.end());
  return k;
}

[[noreturn]] void unknown_cell_set(const std::string& name, const std::vector<std::string>& known,
                                   const std::string& source, const std::string& set) {
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  throw InputError(source + ": node set '" + set + "': no cell set '" + name +
                   "' in the mesh (it has: " + (list.empty() ? "none" : list) + ")");
}

const std::vector<std::int64_t>& cell_set(const Mesh& m, const std::string& name, const std::string& source,
                                          const std::string& set) {
  auto it = m.cell_sets.find(name);
  if (it == m.cell_sets.end()) {
    std::vector<std::string> known;
    for (const auto& kv : m.cell_sets) known.push_back(kv.first);
    unknown_cell_set(name, known, source, set);
  }
  return it->second;
}

std::vector<std::int64_t> all_cells(const Mesh& m) {
  std::vector<std::int64_t> c(m.n_cells());
  for (std::int64_t i = 0; i < m.n_cells(); ++i) c[i] = i;
  return c;
}

// Triangles of the faces (quads split along a diagonal: the distance is to the same surface
// up to the quad's warp).
std::vector<std::array<std::int64_t, 3>> triangles_of(const Mesh& m, const std::vector<Side>& sides) {
  std::vector<std::array<std::int64_t, 3>> t;
  for (const Side& s : sides) {
    const auto fn = face_nodes(m.cell_type, s.face);
    std::vector<std::int64_t> v;
    for (int a : fn) v.push_back(m.cells(s.cell, a));
    for (std::size_t k = 1; k + 1 < v.size(); ++k) t.push_back({v[0], v[k], v[k + 1]});
  }
  return t;
}

std::vector<detail::Point3> points_of(const Mesh& m, const std::vector<std::int64_t>& ids) {
  std::vector<detail::Point3> p;
  p.reserve(ids.size());
  for (auto i : ids) p.push_back({m.nodes(i, 0), m.nodes(i, 1), m.nodes(i, 2)});
  return p;
}

}  // namespace

std::string interface_set_name(const std::string& a, const std::string& b) {
  return "interface:" + std::min(a, b) + ":" + std::max(a, b);
}

namespace {
const char* const kNameDoc = "name of the node set";
const char* const kOfDoc = "cell set whose surface nodes are candidates";
const char* const kNearDoc = "closed surface file the nodes lie near";
const char* const kNearScaleDoc = "the near surface's file length unit to metres";
const char* const kNearSetDoc = "cell set the nodes lie near";
const char* const kWithinDoc = "largest distance of a node from the surface or set (inside counts as 0)";
const char* const kMinDoc = "lower corner of the box (after scaling)";
const char* const kMaxDoc = "upper corner of the box (after scaling)";
const char* const kExcludeExpected = "an array of node set names";
const char* const kExcludeDoc = "node sets whose nodes this set leaves out";

// The element keys read only when present, declared so that the schema shows them also when
// the file has no node sets.
void declare_node_set_keys(Config& cfg, const std::string& key, double default_scale) {
  const std::string e = key + "[].";
  cfg.optional(e + "name", "string", "", "a non-empty name", kNameDoc);
  cfg.optional(e + "of", "string", "", "a cell set name", kOfDoc);
  cfg.optional(e + "near", "string", "", "a surface file (.off, .stl)", kNearDoc);
  cfg.optional(e + "near_scale", "number", "m per file unit", "> 0", kNearScaleDoc, default_scale);
  cfg.optional(e + "near_set", "string", "", "a cell set name", kNearSetDoc);
  cfg.optional(e + "within", "number", "m", ">= 0",
               std::string("with near or near_set (required): ") + kWithinDoc);
  cfg.optional(e + "min", "numbers", "m", "3 numbers, each any finite", kMinDoc);
  cfg.optional(e + "max", "numbers", "m", "3 numbers, each any finite", kMaxDoc);
  cfg.optional(e + "exclude", "strings", "", kExcludeExpected, kExcludeDoc);
}
}  // namespace

std::vector<NodeSetSpec> node_set_specs_from_config(Config& cfg, const std::string& key,
                                                    double default_scale) {
  std::vector<NodeSetSpec> out;
  std::vector<Config> elements = cfg.children(key);
  declare_node_set_keys(cfg, key, default_scale);
  for (Config b : elements) {
    NodeSetSpec s;
    s.name = b.string("name", "", {}, kNameDoc);
    if (s.name.empty()) b.fail("name", "a non-empty node set name");
    // Keys are read only when present, so that a box's recorded parameters stay as they were.
    if (b.has("of")) s.of = b.string("of", "", {}, kOfDoc);
    const int kinds = int(b.has("near")) + int(b.has("near_set"));
    if (kinds > 1) b.fail("name", "at most one of 'near' (a surface file) or 'near_set' (a cell set)");
    if (kinds == 0 && !(b.has("min") || b.has("max")))
      b.fail("name", "a box (min, max), 'near' (a surface file) or 'near_set' (a cell set)");
    if (b.has("near") || b.has("near_set")) {
      if (b.has("near")) {
        s.kind = NodeSetSpec::Kind::near_surface;
        s.surface = b.string("near", "", {}, kNearDoc);
        s.surface_scale =
            b.number("near_scale", default_scale, Range::positive(), "m per file unit", kNearScaleDoc);
      } else {
        s.kind = NodeSetSpec::Kind::near_set;
        s.near_set = b.string("near_set", "", {}, kNearSetDoc);
      }
      s.within = b.number_required("within", Range::at_least(0.0), "m", kWithinDoc);
    }
    // A box alone selects the nodes inside it; beside 'near' or 'near_set' it clips their
    // candidates (an insertion from the middle of the ramus down, a condyle's head only).
    if (b.has("min") || b.has("max")) {
      read_box_corners(b, kMinDoc, kMaxDoc, s.min, s.max);
      s.clip = s.kind != NodeSetSpec::Kind::box;
    }
    if (b.has("exclude")) s.exclude = *b.strings_optional("exclude", kExcludeExpected, kExcludeDoc);
    out.push_back(s);
  }
  return out;
}

std::vector<Side> set_surface_sides(const Mesh& m, const std::vector<std::int64_t>& cells) {
  std::map<FaceKey, std::pair<Side, int>> faces;
  const int nf = faces_per_cell(m.cell_type);
  for (auto c : cells)
    for (int f = 0; f < nf; ++f) {
      const Side s{c, f};
      auto [it, fresh] = faces.emplace(face_key(m, s), std::make_pair(s, 0));
      ++it->second.second;
    }
  std::vector<Side> out;
  for (const auto& [k, v] : faces)
    if (v.second == 1) out.push_back(v.first);
  std::sort(out.begin(), out.end(), [](const Side& a, const Side& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.face < b.face;
  });
  return out;
}

std::vector<std::int64_t> side_nodes(const Mesh& m, const std::vector<Side>& sides) {
  std::vector<std::int64_t> n;
  for (const Side& s : sides)
    for (int a : face_nodes(m.cell_type, s.face)) n.push_back(m.cells(s.cell, a));
  std::sort(n.begin(), n.end());
  n.erase(std::unique(n.begin(), n.end()), n.end());
  return n;
}

void require_known_cell_sets(const std::vector<NodeSetSpec>& specs, const std::vector<std::string>& known,
                             const std::string& source) {
  for (const auto& s : specs)
    for (const std::string* name : {&s.of, &s.near_set})
      if (!name->empty() && std::find(known.begin(), known.end(), *name) == known.end())
        unknown_cell_set(*name, known, source, s.name);
}

void add_node_sets(Mesh& m, const std::vector<NodeSetSpec>& specs, const std::string& source) {
  for (const auto& s : specs) {
    require_input(s.name != "boundary", source + ": node set name 'boundary' is reserved");
    require_input(s.name.find('/') == std::string::npos,
                  source + ": node set '" + s.name + "': '/' is not allowed in a name");
    require_input(!m.node_sets.count(s.name),
                  source + ": node set '" + s.name + "' exists already in the mesh");
    std::vector<std::int64_t> candidates;
    if (!s.of.empty()) {
      candidates = side_nodes(m, set_surface_sides(m, cell_set(m, s.of, source, s.name)));
    } else if (auto it = m.node_sets.find("boundary"); it != m.node_sets.end()) {
      candidates = it->second;
    } else {
      candidates = side_nodes(m, set_surface_sides(m, all_cells(m)));
    }
    const auto in_box = [&](std::int64_t n) {
      const Vec3 x = m.nodes.row(n).transpose();
      return (x.array() >= s.min.array()).all() && (x.array() <= s.max.array()).all();
    };
    if (s.clip) {
      std::vector<std::int64_t> kept;
      for (auto n : candidates)
        if (in_box(n)) kept.push_back(n);
      require_input(!kept.empty(),
                    source + ": node set '" + s.name + "': its box (min, max) holds no candidate node");
      candidates.swap(kept);
    }
    std::vector<std::int64_t> ids;
    if (s.kind == NodeSetSpec::Kind::box) {
      for (auto n : candidates)
        if (in_box(n)) ids.push_back(n);
      require_input(!ids.empty(),
                    source + ": node set '" + s.name + "': its box holds no boundary node of the mesh");
    } else {
      const auto q = points_of(m, candidates);
      std::vector<double> d;
      std::vector<char> inside(q.size(), 0);
      if (s.kind == NodeSetSpec::Kind::near_surface) {
        const std::string why = detail::distances_to_surface_file(s.surface, s.surface_scale,
                                                                  s.repair_volume_change, q, d, inside);
        if (!why.empty()) throw InputError(source + ": node set '" + s.name + "': " + why);
      } else {
        const auto& other = cell_set(m, s.near_set, source, s.name);
        require_input(s.near_set != s.of,
                      source + ": node set '" + s.name + "': 'near_set' and 'of' name the same cell set");
        std::vector<detail::Point3> pts;
        for (std::int64_t i = 0; i < m.n_nodes(); ++i)
          pts.push_back({m.nodes(i, 0), m.nodes(i, 1), m.nodes(i, 2)});
        d = detail::distances_to_triangles(pts, triangles_of(m, set_surface_sides(m, other)), q);
      }
      for (std::size_t i = 0; i < candidates.size(); ++i)
        if (inside[i] || d[i] <= s.within) ids.push_back(candidates[i]);
      require_input(!ids.empty(), source + ": node set '" + s.name + "': no surface node lies within " +
                                      std::to_string(s.within) + " m of " +
                                      (s.kind == NodeSetSpec::Kind::near_set ? "cell set '" + s.near_set + "'"
                                                                             : s.surface));
    }
    for (const auto& other : s.exclude) {
      auto it = m.node_sets.find(other);
      require_input(it != m.node_sets.end(), source + ": node set '" + s.name + "': 'exclude' names '" +
                                                 other + "', which is not a node set defined before it");
      std::vector<std::int64_t> drop = it->second, kept;
      std::sort(drop.begin(), drop.end());
      std::set_difference(ids.begin(), ids.end(), drop.begin(), drop.end(), std::back_inserter(kept));
      ids.swap(kept);
    }
    require_input(!ids.empty(), source + ": node set '" + s.name + "': nothing is left after 'exclude'");
    m.node_sets[s.name] = ids;
  }
}

void add_interface_sets(Mesh& m) {
  // Each face of a set's surface, keyed by its nodes; a face met from two sets is on their interface.
  std::map<FaceKey, std::vector<std::pair<std::string, Side>>> faces;
  for (const auto& [name, cells] : m.cell_sets)
    for (const Side& s : set_surface_sides(m, cells)) faces[face_key(m, s)].push_back({name, s});
  std::map<std::string, std::vector<Side>> sides;
  for (const auto& [k, owners] : faces)
    for (std::size_t i = 0; i < owners.size(); ++i)
      for (std::size_t j = 0; j < owners.size(); ++j) {
        if (owners[i].first >= owners[j].first) continue;  // from the set that comes first by name
        sides[interface_set_name(owners[i].first, owners[j].first)].push_back(owners[i].second);
      }
  for (auto& [name, ss] : sides) {
    std::sort(ss.begin(), ss.end(), [](const Side& a, const Side& b) {
      return a.cell != b.cell ? a.cell < b.cell : a.face < b.face;
    });
    m.node_sets[name] = side_nodes(m, ss);
    m.side_sets[name] = ss;
  }
}

}  // namespace mumodel::geometry
