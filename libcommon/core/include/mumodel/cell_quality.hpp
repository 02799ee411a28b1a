// SPDX-License-Identifier: GPL-3.0-or-later
// Shape quality of a mesh's cells, 1 for the ideal shape and 0 for a degenerate one (negative
// when inverted): what tells a sliver or a squashed cell, where finite strains go wrong first.
#pragma once
#include <vector>

#include "mumodel/mesh.hpp"

namespace mumodel {

// tet4: 6 sqrt(2) V / l_rms^3 (V the signed volume, l_rms the root mean square of the six edge
// lengths): 1 for the regular tetrahedron. hex8: the smallest scaled Jacobian over the eight
// corners (the determinant of the three edges leaving a corner, each of unit length): 1 for a
// rectangular box. tri3 / quad4: the same in the x-y plane (4 sqrt(3) A / (3 l_rms^2); the
// corners' sines). `nodes` the coordinates to measure (the mesh's own, or deformed ones).
double cell_quality(const Mesh& mesh, const MatX3& nodes, std::int64_t cell);
std::vector<double> cell_qualities(const Mesh& mesh);

}  // namespace mumodel
