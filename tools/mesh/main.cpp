// SPDX-License-Identifier: GPL-3.0-or-later
// mesh: builds the mesh artefact (mesh.h5) from a box spec, a Gmsh file or a surface (Sect. 2.1, 2.3).
#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace mesh_tool;
  return mumodel::run_kernels(
      "mesh", "Build a mesh artefact (mesh.h5): nodes, cells, named sets, fibre_direction a0 and gamma",
      {
          {"box", "structured box mesh: hex8, tet4 (6 per hex) or quad4 cross-section (z = 0)", make_box},
          {"fibres",
           "fibre field of any mesh: normalised gradient of a Laplace potential between two node sets",
           make_fibres},
          {"from-surface", "tet4 mesh of a closed surface (OBJ, OFF, STL, PLY) by CGAL Mesh_3",
           make_from_surface},
          {"import",
           "import a Gmsh 4.1 ASCII mesh (hex8, tet4, quad4, tri3); physical groups become named sets",
           make_import},
          {"masseter", "parametric two-head masseter of one side along lines of action (hex8, SI units)",
           make_masseter},
          {"sets",
           "add cell sets (boxes) and node sets (boxes, proximity to a surface or a cell set) to a mesh.h5",
           make_sets},
      },
      argc, argv);
}
