// SPDX-License-Identifier: GPL-3.0-or-later
// Tendinous attachments: the cells of a muscle's cell set next to its origin or insertion become
// tendon (gamma 0 of Eq. 6), the aponeurosis through which a muscle such as the masseter attaches.
#pragma once
#include <string>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::geometry {

struct TendonBand {
  std::string of;                 // the cell set whose cells may become tendon
  std::vector<std::string> near;  // node sets (the attachments)
  double within = 0;              // [m] a cell whose centroid is closer than this to a node of `near`
};

// The optional `tendon` list of a config: [{"of": set, "near": [node sets], "within": m}, ...].
std::vector<TendonBand> tendon_bands_from_config(Config& cfg);
// Sets gamma to 0 in every band's cells; the count per band. InputError naming `source` for a
// cell set or node set the mesh does not have.
std::vector<std::int64_t> apply_tendon_bands(Mesh& mesh, const std::vector<TendonBand>& bands,
                                             const std::string& source);

}  // namespace mumodel::geometry
