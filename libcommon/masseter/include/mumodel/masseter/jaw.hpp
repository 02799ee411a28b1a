// SPDX-License-Identifier: GPL-3.0-or-later
// The anatomical jaw (Sect. 2.3.3, Step 3): the bite force and its angles from the molar's
// reaction of a finite-element solve (the method's Table 2 quantities), and the fibre angles of a
// head against the occlusal plane (the sagittal and frontal conventions of Gaudy et al. 2000).
// Body frame: +x the subject's left, +y posterior, +z superior.
#pragma once
#include <cstdint>
#include <vector>

#include "mumodel/masseter/bite.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::masseter {

// The bite force on the food: the force the molar exerts on its support, minus the support's
// reaction on the molar (fe-solve's reaction of the fixed occlusal nodes).
Vec3 bite_force_from_reaction(const Vec3& molar_reaction);

// Table 2 of the method: components F_LR (+ left), F_PA (+ anterior), F_CC (+ cranial), the
// magnitude, the horizontal angle (in the horizontal plane, 0 deg anterior, -90 deg left, -180
// deg posterior), the angle to the horizontal plane (elevation, + cranial) and the angle to the
// vertical midsagittal plane (+ towards the left).
struct BiteTable {
  BiteComponents components;
  double elevation_deg = 0;
  double sagittal_deg = 0;
};
BiteTable bite_table(const Vec3& bite_force);

// Angles of a line (any direction; taken pointing to the side of the occlusal normal) against the
// occlusal plane: `sagittal_deg` in the projection on the plane spanned by the normal and the
// plane's anterior direction (60: up and forwards, 90: perpendicular, > 90: up and backwards);
// `frontal_deg` in the projection on the plane of the normal and the plane's lateral direction
// of `side` (+1 left, -1 right; < 90: the top leans laterally); `plane_deg` the 3D angle to the
// plane. `occlusal_normal` points up, need not be unit; anterior is -y projected on the plane.
struct LineAngles {
  double sagittal_deg = 0, frontal_deg = 0, plane_deg = 0;
};
LineAngles line_angles(const Vec3& direction, const Vec3& occlusal_normal, int side);

// Volume-weighted mean of the cell a0 of `cells` (tet4 cells with cell a0: an InputError
// otherwise), each taken pointing to the side of `up` before summing (the sign of a0 is free),
// normalised.
Vec3 mean_fibre_direction(const Mesh& m, const std::vector<std::int64_t>& cells, const Vec3& up);

// Mean coordinate of the nodes `nodes` [m].
Vec3 node_centroid(const Mesh& m, const std::vector<std::int64_t>& nodes);

}  // namespace mumodel::masseter
