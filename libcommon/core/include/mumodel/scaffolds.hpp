// SPDX-License-Identifier: GPL-3.0-or-later
// The scaffolds artefact (mumodel.scaffolds): seed points and the points of every fibre
// scaffold (Eq. 8), ragged as CSR.
#pragma once
#include <string>
#include <vector>

#include "mumodel/artefact.hpp"
#include "mumodel/types.hpp"

namespace mumodel {

inline constexpr const char* kScaffoldsFormat = "mumodel.scaffolds";
inline constexpr int kScaffoldsVersion = 1;

struct Scaffolds {
  MatX3 seeds;                           // n_sc x 3 [m]
  std::vector<std::int64_t> offsets;     // n_sc + 1; scaffold k is points[offsets[k], offsets[k+1])
  MatX3 points;                          // n_points x 3 [m], ordered along each scaffold
  std::vector<std::int64_t> seed_index;  // n_sc: position of the seed within its scaffold
  int dim = 3;                           // 2 for a cross-section (scaffolds are the seeds)
  // Optional, for seeds on several planes: names of the planes (their cell set, or their
  // `name` for a plane over several sets) and, per scaffold, the index of its plane. Both empty
  // for one plane.
  std::vector<std::string> seed_plane_names;
  std::vector<std::int64_t> seed_plane;
  // Optional, for planes over several cell sets (e.g. one section through both heads of a
  // muscle): names of the cell sets seeded and, per scaffold, the index of the set its seed lies
  // in. Both empty otherwise.
  std::vector<std::string> seed_set_names;
  std::vector<std::int64_t> seed_set;

  std::int64_t size() const { return seeds.rows(); }
  // The cell set of every seed when known: seed_set, or else seed_plane (one set per plane).
  bool has_seed_sets() const { return !seed_set.empty() || !seed_plane.empty(); }
  const std::vector<std::string>& set_names() const {
    return seed_set.empty() ? seed_plane_names : seed_set_names;
  }
  std::int64_t set_of(std::int64_t k) const { return seed_set.empty() ? seed_plane[k] : seed_set[k]; }
};

void validate_scaffolds(const Scaffolds& s, const std::string& source);
void write_scaffolds(const std::string& path, const Scaffolds& s, const Provenance& prov);
Scaffolds read_scaffolds(const std::string& path);

}  // namespace mumodel
