// SPDX-License-Identifier: GPL-3.0-or-later
// Tetrahedral meshing of closed surfaces (the CGAL Mesh_3 calls are in cgal_mesh3.cpp and
// cgal_multi_mesh3.cpp): config, canonical node and cell order, positive tets, boundary and
// interface sets, cell sets per surface, volumes.
#include "mumodel/geometry/surface_mesh.hpp"

#include <CGAL/assertions.h>  // with CGAL_HEADER_ONLY, brings the handlers' definitions

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <set>

#include "cgal_mesh3.hpp"
#include "mumodel/errors.hpp"

namespace mumodel::geometry {

SurfaceMeshOptions surface_mesh_options_from_config(Config& cfg) {
  SurfaceMeshOptions o;
  o.scale = cfg.number("scale", o.scale, Range::positive(), "m per file unit",
                       "file length unit to metres (1e-3 for mm)");
  o.size = cfg.number("size", o.size, Range::positive(), "m",
                      "upper bound of tet circumradius and of surface facet size (after scaling)");
  o.facet_distance = cfg.number("facet_distance", o.facet_distance, Range::at_least(0.0), "m",
                                "bound of the surface approximation error; 0: size / 40");
  o.facet_angle = cfg.number("facet_angle", o.facet_angle, Range::closed(1.0, 30.0), "deg",
                             "lower bound of surface facet angles");
  o.radius_edge_ratio = cfg.number("radius_edge_ratio", o.radius_edge_ratio, Range::at_least(2.0), "1",
                                   "upper bound of tet circumradius over shortest edge");
  o.optimise = cfg.boolean("optimise", o.optimise,
                           "run CGAL's perturb and exude sliver optimisers (their result depends on memory "
                           "addresses, so the mesh is then not bit-reproducible)");
  // Keys that came later are read only when present, so that the parameters recorded for
  // the configs of before stay byte for byte what they were; declared, so that the schema
  // shows them.
  const char* const repair_doc =
      "remove self-intersections with CGAL (false: refuse a self-intersecting surface)";
  const char* const change_doc =
      "largest relative change of the enclosed volume a repair may make (else the surface is refused)";
  const char* const file_doc = "closed surface file of this part";
  const char* const set_doc = "name of the part's cell set";
  const char* const priority_doc = "where parts overlap the higher priority keeps the volume";
  const char* const gap_doc =
      "gaps between two parts narrower than this are filled by the nearer part (0: not joined)";
  cfg.optional("repair", "boolean", "", "true or false", repair_doc, o.repair);
  cfg.optional("repair_volume_change", "number", "1", "[0, 1]", change_doc, o.repair_volume_change);
  if (cfg.has("repair")) o.repair = cfg.boolean("repair", o.repair, repair_doc);
  if (cfg.has("repair_volume_change"))
    o.repair_volume_change =
        cfg.number("repair_volume_change", o.repair_volume_change, Range::closed(0.0, 1.0), "1", change_doc);
  o.node_sets = node_set_specs_from_config(cfg, "node_sets", o.scale);
  for (auto& s : o.node_sets) s.repair_volume_change = o.repair_volume_change;
  cfg.optional("surfaces", "objects", "", "an array of JSON objects",
               "several closed surfaces meshed together, each part a cell set (in place of the one input)");
  cfg.optional("surfaces[].file", "string", "", "a surface file", file_doc);
  cfg.optional("surfaces[].set", "string", "", "a cell set name without '/' or ':'", set_doc);
  cfg.optional("surfaces[].priority", "number", "1", "any finite", priority_doc);
  cfg.optional("gap", "number", "m", ">= 0", std::string("with surfaces: ") + gap_doc, o.gap);
  std::set<std::string> sets;
  for (Config p : cfg.has("surfaces") ? cfg.children("surfaces") : std::vector<Config>{}) {
    SurfaceMeshOptions::Part part;
    part.path = p.string("file", "", {}, file_doc);
    part.set = p.string("set", "", {}, set_doc);
    if (part.path.empty()) p.fail("file", "a surface file");
    if (part.set.empty() || part.set.find('/') != std::string::npos ||
        part.set.find(':') != std::string::npos)
      p.fail("set", "a cell set name without '/' or ':'");
    if (!sets.insert(part.set).second) p.fail("set", "a set name not used by another surface");
    if (p.has("priority")) {
      part.has_priority = true;
      part.priority = p.number("priority", part.priority, Range::any(), "1", priority_doc);
    }
    o.parts.push_back(part);
  }
  if (!o.parts.empty()) o.gap = cfg.number("gap", o.gap, Range::at_least(0.0), "m", gap_doc);
  return o;
}

namespace {

detail::Mesh3Answer checked(detail::Mesh3Answer ans, SurfaceInfo* info) {
  if (ans.status == detail::Mesh3Answer::Status::bad_input) throw InputError(ans.message);
  if (ans.status == detail::Mesh3Answer::Status::failed) throw RuntimeError(ans.message);
  if (info) {
    info->vertices = ans.surface_vertices;
    info->faces = ans.surface_faces;
    info->enclosed_volume = ans.enclosed_volume;
    info->seeded_start = ans.seeded_start;
    info->repairs.clear();
    for (const auto& r : ans.repairs)
      info->repairs.push_back({r.path, r.method, r.intersecting_pairs, r.faces_before, r.faces_after});
  }
  return ans;
}

// CGAL's cell and vertex order follows memory addresses, so the mesh is put into a canonical
// order: nodes by coordinates, each tet's nodes ascending (then made positive), cells by nodes.
// labels (when given) are permuted with the cells.
Mesh canonical_mesh(detail::Mesh3Answer& ans, std::vector<int>* labels) {
  std::vector<Vec3> pts;
  for (const auto& p : ans.points) pts.emplace_back(p[0], p[1], p[2]);
  auto& tets = ans.tets;
  std::vector<std::int64_t> order(pts.size()), rank(pts.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
    return std::lexicographical_compare(pts[a].data(), pts[a].data() + 3, pts[b].data(), pts[b].data() + 3);
  });
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = static_cast<std::int64_t>(i);
  Mesh m;
  m.cell_type = CellType::tet4;
  m.nodes.resize(pts.size(), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) m.nodes.row(rank[i]) = pts[i].transpose();
  for (auto& t : tets) {
    for (auto& v : t) v = rank[v];
    std::sort(t.begin(), t.end());
    const Vec3 a = m.nodes.row(t[0]), b = m.nodes.row(t[1]), d = m.nodes.row(t[2]), e = m.nodes.row(t[3]);
    if ((b - a).cross(d - a).dot(e - a) < 0) std::swap(t[1], t[2]);
  }
  std::vector<std::size_t> corder(tets.size());
  std::iota(corder.begin(), corder.end(), 0);
  std::sort(corder.begin(), corder.end(), [&](std::size_t a, std::size_t b) { return tets[a] < tets[b]; });
  m.cells.resize(tets.size(), 4);
  if (labels) labels->resize(tets.size());
  for (std::size_t c = 0; c < tets.size(); ++c) {
    for (int i = 0; i < 4; ++i) m.cells(c, i) = tets[corder[c]][i];
    if (labels) (*labels)[c] = ans.labels[corder[c]];
  }
  m.side_sets["boundary"] = boundary_sides(m);
  m.node_sets["boundary"] = side_nodes(m, m.side_sets["boundary"]);
  return m;
}

}  // namespace

json surface_repair_record(const SurfaceInfo& info) {
  json out = json::object();
  for (const auto& r : info.repairs)
    out["repairs"].push_back({{"surface", r.path},
                              {"method", r.method},
                              {"intersecting_face_pairs", r.intersecting_pairs},
                              {"faces_before", r.faces_before},
                              {"faces_after", r.faces_after}});
  if (info.seeded_start) out["mesh3_start"] = "surface points";
  return out.empty() ? json() : out;
}

// The criteria and reading options both requests share.
template <class Request>
void fill_request(Request& req, const SurfaceMeshOptions& opt) {
  req.scale = opt.scale;
  req.size = opt.size;
  req.facet_distance = opt.facet_distance > 0 ? opt.facet_distance : opt.size / 40.0;
  req.facet_angle = opt.facet_angle;
  req.radius_edge_ratio = opt.radius_edge_ratio;
  req.optimise = opt.optimise;
  req.repair = opt.repair;
  req.repair_volume_change = opt.repair_volume_change;
  req.seed = static_cast<unsigned>(opt.seed);
}

Mesh mesh_surface(const std::string& path, const SurfaceMeshOptions& opt, SurfaceInfo* info) {
  detail::Mesh3Request req;
  req.path = path;
  fill_request(req, opt);
  // When CGAL's own start misses the surface, Mesh_3 warns on stderr (several lines) before the
  // seeded start takes over; the tool's messages say what happened instead.
  const CGAL::Failure_function previous =
      CGAL::set_warning_handler([](const char*, const char*, const char*, int, const char*) {});
  detail::Mesh3Answer raw;
  try {
    raw = detail::cgal_mesh3(req);
  } catch (...) {
    CGAL::set_warning_handler(previous);
    throw;
  }
  CGAL::set_warning_handler(previous);
  detail::Mesh3Answer ans = checked(std::move(raw), info);
  return canonical_mesh(ans, nullptr);
}

Mesh mesh_surfaces(const SurfaceMeshOptions& opt, SurfaceInfo* info) {
  require_input(!opt.parts.empty(), "surfaces: at least one surface is needed");
  detail::MultiMesh3Request req;
  for (const auto& p : opt.parts) req.parts.push_back({p.path, p.has_priority, p.priority});
  fill_request(req, opt);
  req.gap = opt.gap;
  detail::Mesh3Answer ans = checked(detail::cgal_multi_mesh3(req), info);
  std::vector<int> labels;
  Mesh m = canonical_mesh(ans, &labels);
  for (std::size_t c = 0; c < labels.size(); ++c)
    m.cell_sets[opt.parts.at(labels[c]).set].push_back(static_cast<std::int64_t>(c));
  add_interface_sets(m);
  return m;
}

std::vector<Side> boundary_sides(const Mesh& m) {
  std::vector<std::int64_t> all(m.n_cells());
  std::iota(all.begin(), all.end(), std::int64_t{0});
  return set_surface_sides(m, all);
}

double mesh_volume(const Mesh& m) {
  const QuadratureRule& rule = fe_quadrature(m.cell_type);
  const int npc = nodes_per_cell(m.cell_type), dim = m.dim();
  std::vector<double> N(npc), dN(npc * dim);
  double v = 0;
  for (std::int64_t c = 0; c < m.n_cells(); ++c)
    for (std::size_t q = 0; q < rule.weight.size(); ++q) {
      shape_functions(m.cell_type, rule.xi[q].data(), N.data(), dN.data());
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(dim, dim);
      for (int a = 0; a < npc; ++a)
        for (int i = 0; i < dim; ++i)
          for (int j = 0; j < dim; ++j) J(i, j) += m.nodes(m.cells(c, a), i) * dN[a * dim + j];
      v += rule.weight[q] * J.determinant();
    }
  return v;
}

}  // namespace mumodel::geometry
