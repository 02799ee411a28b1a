// SPDX-License-Identifier: GPL-3.0-or-later
// `metrics fibre-angles` as a function: each head's mean fibre direction and its mean line from
// the insertion centroid to the origin centroid, as angles against the occlusal plane (the
// sagittal and frontal projections of Gaudy et al. 2000, jaw.hpp), and the JSON the tool writes.
#pragma once
#include <string>
#include <vector>

#include "mumodel/masseter/jaw.hpp"

namespace mumodel::masseter {

// One head of a mesh: its cell set, the node sets of its origin and insertion, and its side
// (+1 left, -1 right: the lateral direction of its frontal angle).
struct HeadSets {
  std::string set, origin, insertion;
  int side = 1;
};

// One head's figures. Centroids and length in m; directions unit vectors.
struct HeadAngles {
  std::string set;
  Vec3 fibre_direction, line_direction, origin_centroid, insertion_centroid;
  LineAngles fibres, line;
  double line_length = 0;
  std::size_t cells = 0;
};

// The figures of every head, in the order given. A set missing from `m` or empty is an InputError
// naming `mesh_path`; `occlusal_normal` points up and need not be unit (not zero).
struct FibreAngles {
  std::vector<HeadAngles> heads;
  json summary;      // {"mesh", "occlusal_normal", "heads": {set: {"fibres", "line", ...}}}
  std::string line;  // "left_superficial 60.1/80.2 deg (line 59.0/81.0), ...": sagittal/frontal
};
FibreAngles fibre_angles(const Mesh& m, const std::vector<HeadSets>& heads, const Vec3& occlusal_normal,
                         const std::string& mesh_path);

}  // namespace mumodel::masseter
