// SPDX-License-Identifier: GPL-3.0-or-later
// Measures the mesh tests check against: the signed volume of a tet4 cell, positive for a
// right-handed node order.
#pragma once
#include <cstdint>

#include "mumodel/mesh.hpp"

namespace mumodel_test {

inline double tet_volume(const mumodel::Mesh& m, std::int64_t c) {
  const mumodel::Vec3 a = m.nodes.row(m.cells(c, 0)), b = m.nodes.row(m.cells(c, 1)),
                      d = m.nodes.row(m.cells(c, 2)), e = m.nodes.row(m.cells(c, 3));
  return (b - a).cross(d - a).dot(e - a) / 6.0;
}

}  // namespace mumodel_test
