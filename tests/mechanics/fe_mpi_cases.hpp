// SPDX-License-Identifier: GPL-3.0-or-later
// Shared cases of the fe-solve MPI tests: fe-solve's command line on N ranks, the comparison of
// two results, the 8x4x4 musculotendon cuboid with a ramped activation, Cook's membrane and a
// muscle block in series with a bone block.
#pragma once
#include <algorithm>
#include <fstream>
#include <string>

#include "mech_support.hpp"
#include "mpi_support.hpp"
#include "mumodel/activity.hpp"
#include "mumodel/artefact.hpp"
#include "mumodel/mechanics/result.hpp"
#include "run_tool.hpp"

namespace mech_test {

using mumodel_test::bin;
using mumodel_test::TempDir;

// The command line of fe-solve on np ranks (0: without mpirun).
inline std::string fe(int np, const std::string& args) {
  if (np == 0) return bin("fe-solve") + " " + args;
  return mpi_test::command(mpi_test::mpirun_args(np, bin("fe-solve"))) + " " + args;
}

// Largest difference of every reaction component over all steps, and of the last kept
// displacement field, each over the reference's largest magnitude.
struct Difference {
  double force = 0, u = 0;
};
inline Difference difference(const History& a, const History& ref) {
  Difference d;
  double fmax = 0, umax = 0;
  for (const auto& [set, f] : ref.force) {
    const auto& g = a.force.at(set);
    EXPECT_EQ(g.size(), f.size()) << set;
    for (size_t i = 0; i < std::min(f.size(), g.size()); ++i)
      d.force = std::max(d.force, std::abs(g[i] - f[i])), fmax = std::max(fmax, std::abs(f[i]));
  }
  const auto& u = ref.snap_u.back();
  const auto& v = a.snap_u.back();
  EXPECT_EQ(u.size(), v.size());
  for (size_t i = 0; i < std::min(u.size(), v.size()); ++i)
    d.u = std::max(d.u, std::abs(v[i] - u[i])), umax = std::max(umax, std::abs(u[i]));
  d.force /= fmax;
  d.u /= umax;
  return d;
}

// The run's record (solver, fallbacks, iterations) in a result's parameters.
inline json run_info(const std::string& path) {
  return ArtefactReader(path, mechanics::kResultFormat, mechanics::kResultVersion).parameters()["run"];
}

struct Case {
  TempDir d{"fe-mpi"};
  std::string args;  // everything but -o
  std::string out(const std::string& name) const { return d / name; }
};

// The benchmark's cuboid at 8x4x4 (128 cells: 43/43/42 on 3 ranks), alpha ramped to `peak`, with
// the config `config` (JSON text).
inline Case cuboid(int steps, const std::string& config, double peak = 1.0) {
  Case c;
  write_mesh(c.d / "mesh.h5", musculotendon_cuboid({8, 4, 4}).first, Provenance::current());
  write_activity(c.d / "activity.h5", ramp_activity(steps, peak), Provenance::current());
  std::ofstream(c.d / "config.json") << config;
  c.args = "--mesh " + c.d / "mesh.h5" + " --activity " + c.d / "activity.h5" + " --material " + kData +
           "material.default.json --bc " + kData + "bar.isometric.bc.json -c " + c.d / "config.json" + " -q";
  return c;
}

// Plane-strain Cook's membrane, tet4 in F-bar patches of about 8 cells (K/mu 2500), the traction
// ramped in two steps, with the config `config` (JSON text).
inline Case cook_case(const std::string& config) {
  Case c;
  write_mesh(c.d / "mesh.h5", cook_membrane(CellType::tet4, 8).first, Provenance::current());
  std::ofstream(c.d / "bc.json") << R"({
    "fixed": [{"set": "all", "components": ["z"]}, {"set": "xmin", "components": ["x", "y"]}],
    "traction": [{"set": "xmax", "vector": [0, 1200, 0], "time": [0, 1], "scale": [0, 1]}],
    "reactions": [{"set": "xmin", "point": [0, 0, 0]}]})";
  std::ofstream(c.d / "material.json") << R"({"S_max": 0, "penalty": 1e8,
    "muscle": {"c1": 4e4, "c2": 0, "c3": 0, "c5": 0}, "tendon": {"c1": 4e4, "c2": 0, "c3": 0, "c5": 0}})";
  std::ofstream(c.d / "config.json") << config;
  c.args = "--mesh " + c.d / "mesh.h5" + " --material " + c.d / "material.json" + " --bc " + c.d / "bc.json" +
           " -c " + c.d / "config.json" + " -q";
  return c;
}

// A muscle block on a bone block in series along the fibres (two materials, the masticatory
// model's contrast): the box 40 x 10 x 10 mm in `cells` hex8, the cells with centroid x < 15 mm
// the cell set "bone" (the bone law at its default E = 15 GPa, about 1e5 times the muscle's
// shear modulus 2 (c1 + c2)), the rest "muscle" (the default law, fibres along x), alpha ramped
// to 1 in `steps`. The bone's end face at x = 0 is clamped, and so is the muscle's at x = 40 mm,
// or with `sliding` that face slides on its plane (u_x = 0): the muscle pulls on the bone across
// the interface. Reactions on both ends ("xmin", "xmax"); args without -c.
inline Case muscle_on_bone(std::array<std::int64_t, 3> cells, int steps, bool sliding) {
  Case c;
  Mesh m = box(CellType::hex8, Vec3(0.04, 0.01, 0.01), cells);
  m.cell_sets.clear();
  for (std::int64_t cell = 0; cell < m.n_cells(); ++cell) {
    double x = 0;
    for (int a = 0; a < 8; ++a) x += m.nodes(m.cells(cell, a), 0) / 8;
    m.cell_sets[x < 0.015 ? "bone" : "muscle"].push_back(cell);
  }
  write_mesh(c.d / "mesh.h5", m, Provenance::current());
  write_activity(c.d / "activity.h5", ramp_activity(steps, 1.0), Provenance::current());
  std::ofstream(c.d / "material.json") << R"({"materials": [
    {"sets": ["muscle"], "law": "muscle"}, {"sets": ["bone"], "law": "bone"}]})";
  std::ofstream(c.d / "bc.json")
      << std::string(R"({"fixed": [{"set": "xmin"})") +
             (sliding
                  ? R"(], "sliding": [{"set": "xmax", "plane": {"point": [0.04, 0, 0], "normal": [1, 0, 0]}}])"
                  : R"(, {"set": "xmax"}])") +
             R"(, "reactions": [{"set": "xmin"}, {"set": "xmax"}]})";
  c.args = "--mesh " + c.d / "mesh.h5" + " --activity " + c.d / "activity.h5" + " --material " +
           c.d / "material.json" + " --bc " + c.d / "bc.json" + " -q";
  return c;
}

}  // namespace mech_test
