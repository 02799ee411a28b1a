// SPDX-License-Identifier: GPL-3.0-or-later
// Shared helpers of the MPI tests of fe-solve: mpirun command lines, the skip when mpirun cannot
// start here, result comparisons and the 8x4x4 musculotendon cuboid case.
#pragma once
#include <hdf5.h>

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "mech_support.hpp"
#include "mumodel/activity.hpp"
#include "mumodel/mechanics/result.hpp"
#include "run_tool.hpp"

namespace mech_test {

using mumodel_test::bin;
using mumodel_test::exists;
using mumodel_test::run;
using mumodel_test::TempDir;

inline const std::string kData = std::string(MUMODEL_TESTDATA) + "/fe-solve/";

// mpirun refuses root without these; 3 ranks on 2 cores need oversubscription (and idle ranks
// yielding their core, as ctest runs two tests at a time). Under the sanitizers OpenMPI's own
// allocations would count as leaks: memory errors are still caught.
inline std::vector<std::string> mpirun_env() {
  std::vector<std::string> env{"OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1",
                               "OMPI_MCA_rmaps_base_oversubscribe=1", "OMPI_MCA_mpi_yield_when_idle=1"};
  if (mumodel_test::kSanitized) env.push_back("ASAN_OPTIONS=detect_leaks=0");
  return env;
}

inline std::vector<std::string> mpirun_args(int np) {
  std::vector<std::string> a{"/usr/bin/env"};
  for (const auto& e : mpirun_env()) a.push_back(e);
  for (const std::string w : {"mpirun", "--bind-to", "none", "-np"}) a.push_back(w);
  a.push_back(std::to_string(np));
  a.push_back(bin("fe-solve"));
  return a;
}

// The command line of fe-solve on np ranks (0: without mpirun).
inline std::string fe(int np, const std::string& args) {
  if (np == 0) return bin("fe-solve") + " " + args;
  std::string cmd;
  for (const auto& w : mpirun_args(np)) cmd += w + " ";
  return cmd + args;
}

// fe-solve-mpi built, and mpirun able to start two processes here (a container may lack the
// shared memory or process control Open MPI needs: then these tests skip, saying so).
inline bool have_mpi() {
  static const bool ok = [] {
    if (!exists(bin("fe-solve-mpi")) || run("command -v mpirun").code != 0) return false;
    std::string cmd;
    for (const auto& w : mpirun_args(2)) cmd += w + " ";
    return run(cmd.substr(0, cmd.rfind(bin("fe-solve"))) + "/bin/true").code == 0;
  }();
  return ok;
}
#define REQUIRE_MPI() \
  if (!have_mpi())    \
  GTEST_SKIP() << "fe-solve-mpi missing or mpirun cannot start 2 processes here (PETSc, Open MPI: make deps)"

// Every dataset of an HDF5 file with its shape.
inline std::map<std::string, std::vector<hsize_t>> datasets(const std::string& path) {
  std::map<std::string, std::vector<hsize_t>> m;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return m;
  auto visit = [](hid_t g, const char* name, const H5L_info_t*, void* data) -> herr_t {
    H5O_info_t info;
    if (H5Oget_info_by_name(g, name, &info, H5P_DEFAULT) < 0 || info.type != H5O_TYPE_DATASET) return 0;
    const hid_t d = H5Dopen(g, name, H5P_DEFAULT);
    const hid_t s = H5Dget_space(d);
    std::vector<hsize_t> dims(static_cast<size_t>(H5Sget_simple_extent_ndims(s)));
    H5Sget_simple_extent_dims(s, dims.data(), nullptr);
    H5Sclose(s);
    H5Dclose(d);
    (*static_cast<std::map<std::string, std::vector<hsize_t>>*>(data))[name] = dims;
    return 0;
  };
  H5Lvisit(f, H5_INDEX_NAME, H5_ITER_INC, visit, &m);
  H5Fclose(f);
  return m;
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

}  // namespace mech_test
