// SPDX-License-Identifier: GPL-3.0-or-later
// Tendon bands at a muscle's attachments: gamma 0 (Eq. 6) in the cells whose centroid lies within
// a distance of the attachment's nodes.
#include "mumodel/geometry/tendon_bands.hpp"

#include "mumodel/errors.hpp"
#include "mumodel/kdtree.hpp"

namespace mumodel::geometry {

std::vector<TendonBand> tendon_bands_from_config(Config& cfg) {
  std::vector<TendonBand> out;
  if (!cfg.has("tendon")) return out;
  for (Config b : cfg.children("tendon")) {
    TendonBand t;
    t.of = b.string("of", "", {}, "cell set whose cells next to the attachments become tendon (gamma 0)");
    if (t.of.empty()) b.fail("of", "a cell set name");
    const json& near = b.raw("near", "node sets of the attachments (origin, insertion)");
    if (!near.is_array() || near.empty()) b.fail("near", "a non-empty array of node set names");
    for (const auto& e : near) {
      if (!e.is_string()) b.fail("near", "a non-empty array of node set names");
      t.near.push_back(e.get<std::string>());
    }
    b.record("near", near);
    t.within =
        b.number("within", 0.0, Range::positive(), "m",
                 "a cell of 'of' whose centroid is closer than this to a node of 'near' becomes tendon");
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<std::int64_t> apply_tendon_bands(Mesh& mesh, const std::vector<TendonBand>& bands,
                                             const std::string& source) {
  std::vector<std::int64_t> counts;
  for (const TendonBand& b : bands) {
    const auto cells = mesh.cell_sets.find(b.of);
    require_input(cells != mesh.cell_sets.end(), source + ": tendon: no cell set '" + b.of + "' in the mesh");
    std::vector<std::int64_t> nodes;
    for (const std::string& s : b.near) {
      const auto n = mesh.node_sets.find(s);
      require_input(n != mesh.node_sets.end(), source + ": tendon: no node set '" + s + "' in the mesh");
      nodes.insert(nodes.end(), n->second.begin(), n->second.end());
    }
    require_input(!nodes.empty(), source + ": tendon: the node sets of '" + b.of + "' are empty");
    MatX3 x(static_cast<Eigen::Index>(nodes.size()), 3);
    for (size_t i = 0; i < nodes.size(); ++i) x.row(static_cast<Eigen::Index>(i)) = mesh.nodes.row(nodes[i]);
    const KdTree tree(x);
    std::int64_t n = 0;
    for (std::int64_t c : cells->second) {
      double d2 = 0;
      tree.nearest(mesh.centroid(c), &d2);
      if (d2 < b.within * b.within) mesh.gamma[c] = 0.0, ++n;
    }
    counts.push_back(n);
  }
  return counts;
}

}  // namespace mumodel::geometry
