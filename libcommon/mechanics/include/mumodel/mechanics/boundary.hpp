// SPDX-License-Identifier: GPL-3.0-or-later
// Boundary conditions of fe-solve from the boundary-condition JSON: named node or side sets
// fixed or moved (piecewise-linear in time) per component, dead nominal tractions on side sets,
// node sets sliding without friction on a plane or surface, and the sets whose reaction force
// and moment (about a point) are reported.
#pragma once
#include <string>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/mechanics/sliding.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::mechanics {

// Piecewise-linear function of time, held constant outside its samples. The initialisers of the
// structs below are the BC file's defaults (read_boundary takes them from here).
struct TimeTable {
  std::vector<double> time, value;
  double at(double t) const;
};

struct DirichletBC {
  std::string set;
  std::vector<std::int64_t> nodes;
  int component = 0;              // 0 x, 1 y, 2 z
  TimeTable value{{0.0}, {0.0}};  // prescribed displacement [m]; fixed: constant 0
};

struct TractionBC {
  std::string set;
  std::vector<Side> sides;
  Vec3 traction = Vec3::Zero();   // nominal (reference-area) traction at scale 1 [Pa]
  TimeTable scale{{0.0}, {1.0}};  // without a table the traction acts in full from the start
};

// u . n = 0 at every node of the set, n its normal (unit, fixed at the reference state).
struct SlidingBC {
  std::string set;
  std::vector<std::int64_t> nodes;
  std::vector<Vec3> normal;  // per node
  double tolerance = 1e-6;   // largest distance of a node from its plane or surface [m]
  double surface_scale = 1;  // the surface file's unit [m per file unit]
};

struct ReactionSet {
  std::string set;
  std::vector<std::int64_t> nodes;
  Vec3 point = Vec3::Zero();  // moments are taken about it, in the current configuration [m]
};

struct Boundary {
  std::vector<DirichletBC> dirichlet;
  std::vector<TractionBC> traction;
  std::vector<ReactionSet> reactions;
  std::vector<SlidingBC> sliding;
  NodeFrames frames;  // the rotated frames of every sliding node (sliding.hpp)
};

// frames.find of every node of `nodes` (a mesh's, or a rank's local nodes in their order).
std::vector<int> frame_index(const NodeFrames& frames, const std::vector<std::int64_t>& nodes);

// Reads and checks the BC config against the mesh: unknown set names, components and
// malformed tables are InputErrors naming the file, key and set. Every key is declared for the
// schema, also those of the sections a file leaves out (the empty file and mesh: every key).
Boundary read_boundary(Config& cfg, const Mesh& mesh);

// Nodes of a named node set, or of the faces of a side set of that name.
std::vector<std::int64_t> set_nodes(const Mesh& mesh, const std::string& name, const std::string& where);

// Consistent nodal forces of the tractions at time t (dead load, reference configuration).
Eigen::VectorXd external_forces(const Mesh& mesh, const Boundary& bc, double t);

}  // namespace mumodel::mechanics
