// SPDX-License-Identifier: GPL-3.0-or-later
// fibre-track (Step 1, Eq. 8): seeds on the mid cross-section, traced both ways through a0.
#pragma once
#include <optional>

#include "mumodel/config.hpp"
#include "mumodel/geometry/seeds.hpp"
#include "mumodel/geometry/trace.hpp"
#include "mumodel/scaffolds.hpp"

namespace mumodel::geometry {

struct FibreTrackOptions {
  TraceOptions trace;
  SeedOptions seeds;
  // Several seed planes (e.g. one mid cross-section per head), each restricted to its cell set;
  // empty: the one plane of `seeds`.
  std::vector<SeedOptions> planes;
  std::vector<std::string> plane_names;  // per plane (attribute seed_planes); empty: the cell set
  bool seed_sets = false;  // record each seed's cell set (seed_set), set when a plane has `cell_sets`
  bool stop_outside_muscle = false;  // end traces where gamma <= seeds.muscle_threshold (tendon)
  // Non-empty: seeds only in, and traces end where they leave, the union of these cell sets
  // (a muscle bonded to bone in one conforming mesh, where every cell has gamma 1).
  std::vector<std::string> within_sets;
  // With planes: the section the units are laid out on (e.g. the method's one horizontal section
  // through both heads while each head is seeded on its own plane). Every seed is traced
  // from its own plane and recorded (`seeds`) moved along the layout's normal onto it; every
  // plane must be parallel to it. Empty: seeds recorded where they were seeded.
  std::optional<SeedOptions> layout;
};

// Reads the fibre-track config (keys in docs/tools/fibre-track.md); `seed` is --seed.
FibreTrackOptions fibre_track_options_from_config(Config& cfg, std::uint64_t seed);

struct FibreTrackStats {
  std::int64_t hit_max_steps = 0;  // scaffold ends stopped by the max_steps guard
  double mean_length = 0.0;        // [m], polyline length
};

// Scaffold k: the backward trace reversed, the seed, the forward trace; seed_index[k] is the
// seed's position. On a 2D mesh every scaffold is its seed alone (dim 2). With several planes the
// seeds of plane 0 come first, then plane 1's ..., and seed_plane[k] names each scaffold's plane;
// with opt.seed_sets, seed_set[k] names the cell set its seed lies in (the planes' sets in order).
Scaffolds track_fibres(const Mesh& m, const FibreTrackOptions& opt, bool quiet = true,
                       FibreTrackStats* stats = nullptr);

}  // namespace mumodel::geometry
