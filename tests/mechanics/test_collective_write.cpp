// SPDX-License-Identifier: GPL-3.0-or-later
// The collective result writer (parallel HDF5, MPI build) through its test driver under mpirun:
// every rank writes the rows it owns with collective MPI-IO (each value names its writer, so the
// test fails if rank 0 wrote everything), in the one-process writer's layout; a failure on one
// rank (an exception between two writes, a call the writer refuses, the OS refusing the writes,
// a folder where no file can be created) ends every rank with exit 1 and leaves no file and no
// temporary.
#include <gtest/gtest.h>

#include <sstream>

#include "mech_support.hpp"
#include "mpi_support.hpp"
#include "mumodel/mechanics/partition.hpp"
#include "mumodel/mechanics/result.hpp"

using namespace mech_test;
using mumodel_test::exists;
using mumodel_test::run;
using mumodel_test::TempDir;

namespace {

#ifdef MUMODEL_COLLECTIVE_PROBE
const std::string kProbe = MUMODEL_COLLECTIVE_PROBE;
#else
const std::string kProbe;
#endif

#define REQUIRE_PROBE() \
  REQUIRE_MPI();        \
  MUMODEL_NEEDS(!kProbe.empty() && exists(kProbe), "collective-write-probe is built with fe-solve-mpi only")

// A deadlock would be a failure too: it ends after two minutes.
mumodel_test::RunResult probe(int np, const std::string& args) {
  return run("timeout 120 " + mpi_test::command(mpi_test::mpirun_args(np, kProbe)) + " " + args);
}

// The probe's lines "<dataset> <collective on every rank> <elements written by rank 0> ...".
struct Written {
  bool collective = false;
  std::vector<std::uint64_t> elements;
};
std::map<std::string, Written> written(const std::string& out) {
  std::map<std::string, Written> m;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string name;
    int coll = 0;
    words >> name >> coll;
    Written& w = m[name];
    w.collective = coll == 1;
    for (std::uint64_t n; words >> n;) w.elements.push_back(n);
  }
  return m;
}

void expect_rows_of_their_owners(const Mesh& mesh, int np, const std::string& dir) {
  write_mesh(dir + "/mesh.h5", mesh, Provenance::current());
  const std::string out = dir + "/np" + std::to_string(np) + ".h5";
  auto r = probe(np, "result " + dir + "/mesh.h5 " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  // The same partition as the probe's (METIS with a fixed seed), computed here.
  const Patches patches = volume_patches(mesh, ElementOptions{});
  const Partition part = partition_patches(mesh, patches, np);
  std::vector<int> cell_rank(static_cast<size_t>(mesh.n_cells()));
  for (size_t p = 0; p < patches.size(); ++p)
    for (std::int64_t c : patches[p]) cell_rank[c] = part.patch_rank[p];
  std::vector<std::uint64_t> nodes_of(np, 0), cells_of(np, 0);
  for (int q : part.node_rank) ++nodes_of[q];
  for (int q : cell_rank) ++cells_of[q];
  const std::uint64_t npc = static_cast<std::uint64_t>(mesh.cells.cols()), nk = 2;

  // Per node and per cell: every rank its own rows; the small datasets: rank 0 alone.
  const auto w = written(r.out);
  ASSERT_EQ(w.size(), 15u) << r.out;
  for (const auto& [name, how] : w) {
    EXPECT_TRUE(how.collective) << name;
    ASSERT_EQ(how.elements.size(), static_cast<size_t>(np)) << name;
    for (int q = 0; q < np; ++q) {
      std::uint64_t want = q == 0 ? (name == "newton/residual_offsets" ? 3 : 2) : 0;
      if (name == "mesh/nodes") want = 3 * nodes_of[q];
      if (name == "snapshots/displacement") want = nk * 3 * nodes_of[q];
      if (name == "mesh/cells") want = npc * cells_of[q];
      if (name == "snapshots/alpha_m" || name == "snapshots/J" || name == "snapshots/fibre_stretch")
        want = nk * cells_of[q];
      EXPECT_EQ(how.elements[q], want) << name << " rank " << q;
    }
  }
  // Every value says who wrote it (1000 rank + 10 snapshot + component, J + 0.5, stretch + 0.75).
  const Result res = read_result(out);
  const History& h = res.history;
  ASSERT_EQ(h.snap_u.size(), nk);
  size_t wrong = 0;
  for (size_t k = 0; k < nk; ++k) {
    for (std::int64_t a = 0; a < mesh.n_nodes(); ++a)
      for (int i = 0; i < 3; ++i)
        wrong += h.snap_u[k][3 * a + i] != 1000.0 * part.node_rank[a] + 10.0 * k + i;
    for (std::int64_t c = 0; c < mesh.n_cells(); ++c) {
      const double by = 1000.0 * cell_rank[c] + 10.0 * k;
      wrong += (h.snap_alpha[k][c] != by) + (h.snap_J[k][c] != by + 0.5) + (h.snap_stretch[k][c] != by + 0.75);
    }
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_TRUE(res.nodes == mesh.nodes);
  EXPECT_TRUE(res.cells == mesh.cells);
  // The layout of the one-process writer given the same history.
  mechanics::write_result(dir + "/serial.h5", mesh, Boundary{}, h, Provenance::current());
  const auto serial = mpi_test::layout(dir + "/serial.h5");
  ASSERT_EQ(serial.size(), 16u);  // the root's attributes and 15 datasets
  EXPECT_EQ(mpi_test::layout(out), serial);
}

}  // namespace

TEST(CollectiveResult, EveryRankWritesTheRowsItOwns) {
  REQUIRE_PROBE();
  TempDir hex{"coll-hex"}, tet{"coll-tet"};
  expect_rows_of_their_owners(box(CellType::hex8, Vec3(0.04, 0.01, 0.01), {8, 4, 4}), 2, hex.path.string());
  // tet4 F-bar patches: a rank's cells are scattered through the numbering; 3 uneven shares.
  expect_rows_of_their_owners(box(CellType::tet4, Vec3(0.04, 0.01, 0.01), {4, 2, 2}), 3, tet.path.string());
}

TEST(CollectiveResult, AFailureOnOneRankEndsEveryRankAndLeavesNoFile) {
  REQUIRE_PROBE();
  TempDir d{"coll-fail"};
  // 64 KiB of nodes and cells: the later rows of every rank lie beyond a 64 KiB file-size limit.
  const std::string mesh = d / "mesh.h5", out = d / "out.h5";
  write_mesh(mesh, box(CellType::hex8, Vec3(0.04, 0.01, 0.01), {16, 8, 8}), Provenance::current());
  const std::vector<std::pair<std::string, std::string>> cases{
      {"throw-outside 1 " + out, "writing stopped by an error outside the writer (rank 1)"},
      {"bad-call 1 " + out, "dataset 'b': data size does not match its shape (rank 1)"},
      {"file-size 1 " + mesh + " " + out, "(rank 1)"},
      {"file-size 0 " + mesh + " " + out, "(rank 0)"},
      // Not even root can create a file there: rank 0 cannot reserve the temporary.
      {"result " + mesh + " /proc/mumodel-probe.h5", "/proc/mumodel-probe.h5: cannot create a file in '/proc'"}};
  for (const auto& [args, message] : cases) {
    auto r = probe(2, args);
    EXPECT_EQ(r.code, 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    // Both ranks reached the end with an error (no rank left waiting, none aborted).
    size_t errors = 0;
    for (size_t p = r.err.find("probe: error: rank"); p != std::string::npos; p = r.err.find("probe: error: rank", p + 1))
      ++errors;
    EXPECT_EQ(errors, 2u) << args << ": " << r.err;
    if (args.rfind("file-size", 0) == 0) {
      EXPECT_NE(r.err.find("cannot write dataset"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(exists(out)) << args;
    EXPECT_TRUE(mumodel_test::temporaries_of(out).empty()) << args;
  }
  EXPECT_TRUE(mumodel_test::temporaries_of("/proc/mumodel-probe.h5").empty());
}
