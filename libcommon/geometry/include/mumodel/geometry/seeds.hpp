// SPDX-License-Identifier: GPL-3.0-or-later
// Seed points of fibre scaffolds (Step 1): a cross-section through the middle of the muscle,
// normal to an axis (default the mean fibre direction), seeded by a lattice or at random.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mumodel/geometry/point_locator.hpp"

namespace mumodel::geometry {

// Where a seed plane without a given centre passes (fibre-track's `centre` as a name).
enum class CentreRule {
  centroid,    // the volume centroid of the muscle
  mid_height,  // that centroid moved along the normal to the middle of the cells' extent along it
};
inline const std::vector<std::pair<std::string, CentreRule>> kCentreRules = {
    {"centroid", CentreRule::centroid}, {"mid_height", CentreRule::mid_height}};

struct SeedOptions {
  bool random = false;                            // false: regular lattice
  double spacing = 1e-3;                          // lattice spacing [m]
  double lattice_offset = 0.5;                    // lattice shift from the centre, in spacings (both axes)
  std::int64_t count = 1000;                      // random seeds wanted
  std::int64_t max_attempts_per_seed = 1000;      // random rejection sampling guard
  std::uint64_t seed = 1;                         // random generator seed
  std::optional<Vec3> axis;                       // plane normal; default: mean fibre direction
  std::optional<Vec3> centre;                     // point on the plane; default: centroid of the muscle
  CentreRule centre_rule = CentreRule::centroid;  // without a given centre (or `between`)
  // Without a given centre, instead: the middle of the gap along the normal between two node
  // sets, the highest node of `between[0]` and the lowest of `between[1]` (e.g. a head's
  // insertion below and its origin above: every fibre from one to the other crosses that band).
  std::vector<std::string> between;
  bool muscle_only = true;  // keep only seeds in cells with gamma > muscle_threshold
  double muscle_threshold = 0.5;
  // Non-empty: seeds, default centre and axis from these cell sets only (which must not share
  // a cell, so that every seed lies in exactly one of them).
  std::vector<std::string> cell_sets;
  // Non-empty: seeds only in cells of these sets (fibre-track's within_sets, which also ends the
  // traces there), e.g. a masseter's two heads and not the bone they are bonded to.
  std::vector<std::string> within_sets;
};

// Per cell: 1 in the union of the named cell sets, else 0; refuses a name the mesh lacks
// (naming config key `key`).
std::vector<char> cells_in_sets(const Mesh& m, const std::vector<std::string>& names, const std::string& key);

struct CrossSection {
  Vec3 centre, axis, u, v;  // plane through centre, normal axis, in-plane orthonormal u, v
};

// Principal direction of the volume-weighted structure tensor sum a0 a0^T (sign-free mean of a
// line field), over the cells `use` marks; its largest component is made positive.
Vec3 mean_fibre_direction(const Mesh& m, const std::vector<char>& use);
// The plane of the seeds. For a 2D mesh it is the mesh plane (axis z, u = x, v = y).
CrossSection cross_section(const Mesh& m, const SeedOptions& opt);
// Seeds on the plane inside the mesh (and in muscle when asked): lattice points
// centre + (i + offset) spacing u + (j + offset) spacing v in order of j then i, or `count`
// uniform random points of the plane's bounding rectangle, in order of acceptance.
// With `set_of_seed`, also the index into opt.cell_sets of the set each seed lies in.
MatX3 make_seeds(const PointLocator& loc, const CrossSection& cs, const SeedOptions& opt,
                 std::vector<std::int64_t>* set_of_seed = nullptr);

}  // namespace mumodel::geometry
