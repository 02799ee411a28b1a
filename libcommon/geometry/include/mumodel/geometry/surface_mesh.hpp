// SPDX-License-Identifier: GPL-3.0-or-later
// `mesh from-surface`: tetrahedral (tet4) meshing of one closed triangulated surface (OBJ, OFF,
// STL, PLY) or of several as cell sets of one conforming mesh, with CGAL Mesh_3; open surfaces
// are refused, self-intersecting ones repaired (or refused when the repair fails).
#pragma once
#include <string>

#include "mumodel/config.hpp"
#include "mumodel/geometry/node_sets.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::geometry {

// The initialisers are the config's defaults (surface_mesh_options_from_config takes them from here).
struct SurfaceMeshOptions {
  double scale = 1.0;                  // file length unit -> m (1e-3 for mm)
  double size = 0.004;                 // [m] upper bound of tet circumradius and surface facet size
  double facet_distance = 0;           // [m] surface approximation error bound; 0: size / 40
  double facet_angle = 25;             // [deg] lower bound of surface facet angles (<= 30 terminates)
  double radius_edge_ratio = 3;        // upper bound of tet circumradius over shortest edge (>= 2)
  bool optimise = false;               // CGAL perturb + exude (sliver removal; not bit-reproducible)
  std::uint64_t seed = 1;              // CGAL's random generators (--seed)
  bool repair = true;                  // remove self-intersections (false: refuse such a surface)
  double repair_volume_change = 0.01;  // largest relative change of the enclosed volume by a repair
  // Named node sets of surface nodes by boxes or proximity (e.g. origin and insertion areas
  // for `mesh fibres --laplace`).
  std::vector<NodeSetSpec> node_sets;
  // Several surfaces (config `surfaces`), each a cell set; where they overlap the higher
  // priority keeps the volume. Empty: one surface given on the command line.
  struct Part {
    std::string path, set;
    bool has_priority = false;
    double priority = 0;
  };
  std::vector<Part> parts;
  double gap = 0;  // [m] gaps narrower than this between two parts are filled (0: not joined)
};
SurfaceMeshOptions surface_mesh_options_from_config(Config& cfg);

struct SurfaceRepair {
  std::string path, method;  // method: CGAL's function that removed the self-intersections
  std::int64_t intersecting_pairs = 0, faces_before = 0, faces_after = 0;
};

struct SurfaceInfo {
  std::int64_t vertices = 0, faces = 0;
  double enclosed_volume = 0;  // [m^3] of the scaled surface (several: summed, overlaps twice)
  std::vector<SurfaceRepair> repairs;
  bool seeded_start = false;  // Mesh_3 started from surface points (its own start missed)
};

// The provenance record of what was done to the surfaces (null when nothing was).
json surface_repair_record(const SurfaceInfo& info);

// Reads the surface (any file type CGAL reads by extension), checks it is a closed, non
// self-intersecting triangle mesh (InputError naming the file otherwise), scales it to metres.
// Returns the tet4 mesh (positive orientation, unused vertices dropped) with node and side sets
// `boundary`; fields are left empty (see geometry::apply_fields).
Mesh mesh_surface(const std::string& path, const SurfaceMeshOptions& opt, SurfaceInfo* info = nullptr);

// Several surfaces (opt.parts) in one mesh: cell set per part (tets by their subdomain),
// node and side sets `boundary` (outer surface) and `interface:A:B` (see add_interface_sets).
// InputError when surfaces overlap without distinct priorities, naming both.
Mesh mesh_surfaces(const SurfaceMeshOptions& opt, SurfaceInfo* info = nullptr);

// Volume of a mesh by its quadrature rule [m^3].
double mesh_volume(const Mesh& m);

// Faces that belong to exactly one cell, as (cell, local face) in face_nodes() numbering.
std::vector<Side> boundary_sides(const Mesh& m);

}  // namespace mumodel::geometry
