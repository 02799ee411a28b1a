// SPDX-License-Identifier: GPL-3.0-or-later
// Bite force and angles from the molar reaction of the finite-element jaw (Sect. 2.3.3, Step 3;
// Table 2), and fibre angles against the occlusal plane (Gaudy et al. 2000's conventions).
#include "mumodel/masseter/jaw.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "mumodel/errors.hpp"

namespace mumodel::masseter {
namespace {

constexpr double kPi = 3.14159265358979323846;

double degrees(double rad) { return rad * 180.0 / kPi; }

}  // namespace

Vec3 bite_force_from_reaction(const Vec3& molar_reaction) { return -molar_reaction; }

BiteTable bite_table(const Vec3& f) {
  BiteTable t;
  t.components = bite_components(f);
  const double n = f.norm();
  if (n > 0) {
    t.elevation_deg = degrees(std::asin(std::clamp(f[2] / n, -1.0, 1.0)));
    t.sagittal_deg = degrees(std::asin(std::clamp(f[0] / n, -1.0, 1.0)));
  }
  return t;
}

LineAngles line_angles(const Vec3& direction, const Vec3& occlusal_normal, int side) {
  require_input(occlusal_normal.norm() > 0 && direction.norm() > 0, "line_angles: zero direction or normal");
  require_input(side == 1 || side == -1, "line_angles: side must be +1 (left) or -1 (right)");
  const Vec3 n = occlusal_normal.normalized();
  Vec3 d = direction.normalized();
  if (d.dot(n) < 0) d = -d;
  const Vec3 anterior = (-Vec3::UnitY() - (-Vec3::UnitY()).dot(n) * n).normalized();
  const Vec3 lateral = (side * Vec3::UnitX() - (side * Vec3::UnitX()).dot(n) * n).normalized();
  LineAngles a;
  a.sagittal_deg = degrees(std::atan2(d.dot(n), d.dot(anterior)));
  a.frontal_deg = degrees(std::atan2(d.dot(n), d.dot(lateral)));
  a.plane_deg = degrees(std::asin(std::clamp(d.dot(n), -1.0, 1.0)));
  return a;
}

Vec3 mean_fibre_direction(const Mesh& m, const std::vector<std::int64_t>& cells, const Vec3& up) {
  require_input(m.fibre_location == FieldLocation::cell && m.fibre_direction.rows() == m.n_cells(),
                "mean_fibre_direction: the mesh needs cell a0");
  require_input(m.cell_type == CellType::tet4, "mean_fibre_direction: tet4 cells");
  Vec3 sum = Vec3::Zero();
  for (auto c : cells) {
    const Vec3 x0 = m.nodes.row(m.cells(c, 0)).transpose();
    const double v = std::abs((Vec3(m.nodes.row(m.cells(c, 1)).transpose()) - x0)
                                  .cross(Vec3(m.nodes.row(m.cells(c, 2)).transpose()) - x0)
                                  .dot(Vec3(m.nodes.row(m.cells(c, 3)).transpose()) - x0)) /
                     6.0;
    Vec3 a = m.fibre_direction.row(c).transpose();
    if (a.dot(up) < 0) a = -a;
    sum += v * a;
  }
  require_input(sum.norm() > 0, "mean_fibre_direction: no cell with a fibre direction");
  return sum.normalized();
}

Vec3 node_centroid(const Mesh& m, const std::vector<std::int64_t>& nodes) {
  require_input(!nodes.empty(), "node_centroid: no nodes");
  Vec3 s = Vec3::Zero();
  for (auto n : nodes) s += m.nodes.row(n).transpose();
  return s / static_cast<double>(nodes.size());
}

}  // namespace mumodel::masseter
