// SPDX-License-Identifier: GPL-3.0-or-later
// Tendon bands at a muscle's attachments: gamma 0 (Eq. 6) in the cells whose centroid lies within
// a distance of the attachment's nodes.
#include "mumodel/geometry/tendon_bands.hpp"

#include "mumodel/errors.hpp"
#include "mumodel/kdtree.hpp"

namespace mumodel::geometry {

namespace {
const char* const kOfDoc = "cell set whose cells next to the attachments become tendon (gamma 0)";
const char* const kNearExpected = "a non-empty array of node set names";
const char* const kNearDoc = "node sets of the attachments (origin, insertion)";
const char* const kWithinDoc =
    "a cell of 'of' whose centroid is closer than this to a node of 'near' becomes tendon";
}  // namespace

std::vector<TendonBand> tendon_bands_from_config(Config& cfg) {
  std::vector<TendonBand> out;
  // Read only when present (the recorded parameters of a run without bands stay as they were).
  cfg.optional("tendon", "objects", "", "an array of JSON objects",
               "tendon bands at the attachments: gamma 0 in the cells of 'of' within 'within' of 'near'");
  cfg.optional("tendon[].of", "string", "", "a cell set name", kOfDoc);
  cfg.optional("tendon[].near", "strings", "", kNearExpected, kNearDoc);
  cfg.optional("tendon[].within", "number", "m", "> 0", kWithinDoc);
  if (!cfg.has("tendon")) return out;
  for (Config b : cfg.children("tendon")) {
    TendonBand t;
    t.of = b.string("of", "", {}, kOfDoc);
    if (t.of.empty()) b.fail("of", "a cell set name");
    const auto near = b.strings_optional("near", kNearExpected, kNearDoc);
    if (!near || near->empty()) b.fail("near", kNearExpected);
    t.near = *near;
    t.within = b.number_required("within", Range::positive(), "m", kWithinDoc);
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
