// SPDX-License-Identifier: GPL-3.0-or-later
// Shape quality of tet4/hex8 (and tri3/quad4) cells: the tetrahedron's volume against its edge
// lengths, the hexahedron's smallest scaled corner Jacobian.
#include "mumodel/cell_quality.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace mumodel {
namespace {

// The three edges leaving each hex8 corner (VTK order), right-handed on an undistorted cell.
constexpr int kHexCorners[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                   {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
constexpr int kQuadCorners[4][2] = {{1, 3}, {2, 0}, {3, 1}, {0, 2}};

}  // namespace

double cell_quality(const Mesh& mesh, const MatX3& nodes, std::int64_t cell) {
  const auto x = [&](int a) -> Vec3 { return nodes.row(mesh.cells(cell, a)).transpose(); };
  switch (mesh.cell_type) {
    case CellType::tet4: {
      const Vec3 e1 = x(1) - x(0), e2 = x(2) - x(0), e3 = x(3) - x(0);
      const double volume = e1.dot(e2.cross(e3)) / 6.0;
      double sq = 0;
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) sq += (x(a) - x(b)).squaredNorm();
      const double l_rms = std::sqrt(sq / 6.0);
      return l_rms > 0 ? 6.0 * std::sqrt(2.0) * volume / (l_rms * l_rms * l_rms) : 0.0;
    }
    case CellType::hex8: {
      double q = 1.0;
      for (const auto& c : kHexCorners) {
        const int o = static_cast<int>(&c - kHexCorners);
        const Vec3 e1 = x(c[0]) - x(o), e2 = x(c[1]) - x(o), e3 = x(c[2]) - x(o);
        const double l = e1.norm() * e2.norm() * e3.norm();
        q = std::min(q, l > 0 ? e1.dot(e2.cross(e3)) / l : 0.0);
      }
      return q;
    }
    case CellType::tri3: {
      const Vec3 e1 = x(1) - x(0), e2 = x(2) - x(0);
      const double area = 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
      const double sq = (e1.squaredNorm() + e2.squaredNorm() + (x(2) - x(1)).squaredNorm()) / 3.0;
      return sq > 0 ? 4.0 * std::sqrt(3.0) * area / (3.0 * sq) : 0.0;
    }
    case CellType::quad4: {
      double q = 1.0;
      for (const auto& c : kQuadCorners) {
        const int o = static_cast<int>(&c - kQuadCorners);
        const Vec3 e1 = x(c[0]) - x(o), e2 = x(c[1]) - x(o);
        const double l = e1.norm() * e2.norm();
        q = std::min(q, l > 0 ? (e1.x() * e2.y() - e1.y() * e2.x()) / l : 0.0);
      }
      return q;
    }
  }
  return 0.0;
}

std::vector<double> cell_qualities(const Mesh& mesh) {
  std::vector<double> q(static_cast<size_t>(mesh.n_cells()));
  for (std::int64_t c = 0; c < mesh.n_cells(); ++c)
    q[static_cast<size_t>(c)] = cell_quality(mesh, mesh.nodes, c);
  return q;
}

}  // namespace mumodel
