// SPDX-License-Identifier: GPL-3.0-or-later
// Each head's fibre and mean-line angles against the occlusal plane and their JSON (see
// fibre_angles.hpp): the sets looked up, the mean a0 and the two centroids, then line_angles.
#include "mumodel/masseter/fibre_angles.hpp"

#include <cstdio>
#include <map>

#include "mumodel/errors.hpp"

namespace mumodel::masseter {
namespace {

const std::vector<std::int64_t>& named(const std::map<std::string, std::vector<std::int64_t>>& sets,
                                       const std::string& name, const std::string& what,
                                       const std::string& path) {
  auto it = sets.find(name);
  require_input(it != sets.end() && !it->second.empty(),
                path + ": no (or an empty) " + what + " '" + name + "'");
  return it->second;
}

json vec_json(const Vec3& v) { return {v[0], v[1], v[2]}; }

json angles_json(const LineAngles& a, const Vec3& d) {
  return {{"sagittal_deg", a.sagittal_deg},
          {"frontal_deg", a.frontal_deg},
          {"plane_deg", a.plane_deg},
          {"direction", vec_json(d)}};
}

HeadAngles head_angles(const Mesh& m, const HeadSets& h, const Vec3& n, const std::string& path) {
  HeadAngles r;
  r.set = h.set;
  const auto& cells = named(m.cell_sets, h.set, "cell set", path);
  r.cells = cells.size();
  r.fibre_direction = mean_fibre_direction(m, cells, n);
  r.origin_centroid = node_centroid(m, named(m.node_sets, h.origin, "node set", path));
  r.insertion_centroid = node_centroid(m, named(m.node_sets, h.insertion, "node set", path));
  const Vec3 line = r.origin_centroid - r.insertion_centroid;
  r.line_direction = line.normalized();
  r.line_length = line.norm();
  r.fibres = line_angles(r.fibre_direction, n, h.side);
  r.line = line_angles(line, n, h.side);
  return r;
}

}  // namespace

FibreAngles fibre_angles(const Mesh& m, const std::vector<HeadSets>& heads, const Vec3& occlusal_normal,
                         const std::string& mesh_path) {
  require_input(occlusal_normal.norm() > 0, "fibre_angles: the occlusal normal must not be zero");
  FibreAngles out;
  out.summary = {
      {"mesh", mesh_path}, {"occlusal_normal", vec_json(occlusal_normal)}, {"heads", json::object()}};
  for (const HeadSets& h : heads) {
    const HeadAngles a = head_angles(m, h, occlusal_normal, mesh_path);
    out.summary["heads"][a.set] = {{"fibres", angles_json(a.fibres, a.fibre_direction)},
                                   {"line", angles_json(a.line, a.line_direction)},
                                   {"origin_centroid_m", vec_json(a.origin_centroid)},
                                   {"insertion_centroid_m", vec_json(a.insertion_centroid)},
                                   {"line_length_m", a.line_length},
                                   {"cells", a.cells}};
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s%s %.1f/%.1f deg (line %.1f/%.1f)", out.line.empty() ? "" : ", ",
                  a.set.c_str(), a.fibres.sagittal_deg, a.fibres.frontal_deg, a.line.sagittal_deg,
                  a.line.frontal_deg);
    out.line += buf;
    out.heads.push_back(a);
  }
  return out;
}

}  // namespace mumodel::masseter
