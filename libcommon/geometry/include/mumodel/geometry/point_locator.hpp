// SPDX-License-Identifier: GPL-3.0-or-later
// Point location in a mesh: which cell contains a physical point and at which reference
// coordinates (used to interpolate a0 along fibre scaffolds, Eq. 8).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "mumodel/mesh.hpp"

namespace mumodel::geometry {

struct Location {
  std::int64_t cell;
  std::array<double, 3> xi;  // reference coordinates in the cell (unused components 0)
};

// A uniform grid of bins over the mesh's bounding box; every bin lists the cells whose
// (slightly inflated) bounding box overlaps it. A query tests the candidate cells of its bin
// in ascending index order with the exact inverse map (Newton for hex8/quad4, barycentric
// for tet4/tri3), so a point on a shared face always goes to the lowest-index cell.
// 2D meshes (quad4/tri3, nodes at z = 0) are located by x and y; z is ignored.
class PointLocator {
 public:
  explicit PointLocator(const Mesh& m);  // keeps a reference to m
  std::optional<Location> locate(const Vec3& p) const;
  // Tries `hint` first (e.g. the cell of the previous point of a scaffold), then the index.
  std::optional<Location> locate(const Vec3& p, std::int64_t hint) const;
  // Reference coordinates of p in cell c when p lies in c (within the tolerance).
  std::optional<std::array<double, 3>> inverse_map(std::int64_t c, const Vec3& p) const;
  const Mesh& mesh() const { return mesh_; }

 private:
  const Mesh& mesh_;
  int dim_;
  Vec3 lo_, hi_, inv_bin_;
  std::array<std::int64_t, 3> nbins_{1, 1, 1};
  std::vector<std::int64_t> bin_start_;  // CSR over bins
  std::vector<std::int64_t> bin_cells_;
  std::vector<double> cell_box_;         // n_cells x 6: lo xyz, hi xyz (inflated)
  double tol_xi_;                        // reference-coordinate tolerance for "inside"
  std::array<std::int64_t, 3> bin_of(const Vec3& p) const;
  bool in_box(std::int64_t c, const Vec3& p) const;
};

}  // namespace mumodel::geometry
