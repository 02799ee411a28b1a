// SPDX-License-Identifier: GPL-3.0-or-later
// Shared helpers of the tests that start programs under mpirun (fe-solve, the collective writer's
// probe): the command line, whether mpirun works here, and an HDF5 file's layout.
#pragma once
#include <gtest/gtest.h>
#include <hdf5.h>

#include <map>
#include <string>
#include <vector>

#include "run_tool.hpp"

namespace mpi_test {

using mumodel_test::bin;
using mumodel_test::exists;
using mumodel_test::run;

// mpirun refuses root without these; 3 ranks on 2 cores need oversubscription (and idle ranks
// yielding their core, as ctest runs two tests at a time). Under the sanitizers OpenMPI's own
// allocations would count as leaks: memory errors are still caught.
inline std::vector<std::string> mpirun_env() {
  std::vector<std::string> env{"OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1",
                               "OMPI_MCA_rmaps_base_oversubscribe=1", "OMPI_MCA_mpi_yield_when_idle=1"};
  if (mumodel_test::kSanitized) env.push_back("ASAN_OPTIONS=detect_leaks=0");
  return env;
}

// The words that start `program` on np ranks.
inline std::vector<std::string> mpirun_args(int np, const std::string& program) {
  std::vector<std::string> a{"/usr/bin/env"};
  for (const auto& e : mpirun_env()) a.push_back(e);
  for (const std::string w : {"mpirun", "--bind-to", "none", "-np"}) a.push_back(w);
  a.push_back(std::to_string(np));
  a.push_back(program);
  return a;
}

inline std::string command(const std::vector<std::string>& words) {
  std::string cmd;
  for (const auto& w : words) cmd += (cmd.empty() ? "" : " ") + w;
  return cmd;
}

// fe-solve-mpi built, and mpirun able to start two processes here (a container may lack the
// shared memory or process control Open MPI needs). Without them these tests fail in a build that
// requires every part (the default, CI) and skip, saying so, in one configured without
// (MUMODEL_NEEDS in run_tool.hpp).
inline bool have_mpi() {
  static const bool ok = [] {
    if (!exists(bin("fe-solve-mpi")) || run("command -v mpirun").code != 0) return false;
    return run(command(mpirun_args(2, "/bin/true"))).code == 0;
  }();
  return ok;
}
#define REQUIRE_MPI()                 \
  MUMODEL_NEEDS(mpi_test::have_mpi(), \
                "fe-solve-mpi missing or mpirun cannot start 2 processes here (PETSc, Open MPI: make deps)")

// Every dataset of an HDF5 file, with its shape, stored type and attribute names
// ("(2 x 3) float 8 LE [unit]"), and "/" with the root attributes' names.
inline std::map<std::string, std::string> layout(const std::string& path) {
  std::map<std::string, std::string> m;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return m;
  auto attributes = [](hid_t obj) {
    std::string names;
    H5Aiterate2(
        obj, H5_INDEX_NAME, H5_ITER_INC, nullptr,
        [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
          *static_cast<std::string*>(out) += std::string(" ") + name;
          return 0;
        },
        &names);
    return "[" + names + " ]";
  };
  const hid_t root = H5Gopen2(f, "/", H5P_DEFAULT);
  m["/"] = attributes(root);
  H5Gclose(root);
  struct Visit {
    std::map<std::string, std::string>* m;
    decltype(attributes)* attrs;
  } v{&m, &attributes};
  auto visit = [](hid_t g, const char* name, const H5L_info_t*, void* data) -> herr_t {
    H5O_info_t info;
    if (H5Oget_info_by_name(g, name, &info, H5P_DEFAULT) < 0 || info.type != H5O_TYPE_DATASET) return 0;
    const Visit& v = *static_cast<Visit*>(data);
    const hid_t d = H5Dopen(g, name, H5P_DEFAULT);
    const hid_t s = H5Dget_space(d), t = H5Dget_type(d);
    std::vector<hsize_t> dims(static_cast<size_t>(H5Sget_simple_extent_ndims(s)));
    H5Sget_simple_extent_dims(s, dims.data(), nullptr);
    std::string text = "(";
    for (size_t i = 0; i < dims.size(); ++i) text += (i ? " x " : "") + std::to_string(dims[i]);
    const H5T_class_t c = H5Tget_class(t);
    text += std::string(") ") + (c == H5T_FLOAT ? "float" : c == H5T_INTEGER ? "integer" : "other") + " " +
            std::to_string(H5Tget_size(t)) + (H5Tget_order(t) == H5T_ORDER_LE ? " LE " : " BE ") + (*v.attrs)(d);
    H5Tclose(t);
    H5Sclose(s);
    H5Dclose(d);
    (*v.m)[name] = text;
    return 0;
  };
  H5Lvisit(f, H5_INDEX_NAME, H5_ITER_INC, visit, &v);
  H5Fclose(f);
  return m;
}

}  // namespace mpi_test
