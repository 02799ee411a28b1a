// SPDX-License-Identifier: GPL-3.0-or-later
// Test driver of the collective result writer, run by test_collective_write.cpp under mpirun
// (MPI build): write_result from rank-specific data, or a collective ArtefactWriter that fails
// on one rank in one of the ways a real run can fail.
//   collective-write-probe result <mesh.h5> <out.h5>      every value tells which rank wrote it
//   collective-write-probe throw-outside <rank> <out.h5>  an exception between two writes
//   collective-write-probe bad-call <rank> <out.h5>       a call the writer refuses
//   collective-write-probe file-size <rank> <mesh.h5> <out.h5>  RLIMIT_FSIZE: the OS refuses the writes
#include <mpi.h>
#include <sys/resource.h>

#include <csignal>
#include <map>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "mumodel/artefact.hpp"
#include "mumodel/mechanics/boundary.hpp"
#include "mumodel/mechanics/model.hpp"
#include "mumodel/mechanics/partition.hpp"
#include "mumodel/mechanics/result.hpp"
#include "mumodel/mesh.hpp"

using namespace mumodel;
using namespace mumodel::mechanics;

namespace {

int g_rank = 0, g_size = 1;

// Two snapshots whose values encode (writer's rank, snapshot, component), so a reader can tell
// who wrote each row: the rank's own rows, as a distributed Simulation holds them; the mesh
// itself is the same on every rank.
History rank_history(const Ownership& own) {
  History h;
  h.time = {0.5, 1.0};
  h.mean_activation = {0.25, 0.5};
  h.iterations = {2, 3};
  h.cutbacks = {0, 1};
  h.residual = {1e-9, 2e-9};
  h.residual_offsets = {0, 1, 2};
  h.residual_log = {1e-3, 2e-3};
  h.snap_step = {0, 1};
  h.snap_time = h.time;
  for (int k = 0; k < 2; ++k) {
    std::vector<double> u(3 * own.nodes.size()), c(own.cells.size());
    for (size_t i = 0; i < u.size(); ++i) u[i] = 1000.0 * g_rank + 10.0 * k + static_cast<double>(i % 3);
    for (auto& v : c) v = 1000.0 * g_rank + 10.0 * k;
    h.snap_u.push_back(u);
    h.snap_alpha.push_back(c);
    for (auto& v : c) v += 0.5;
    h.snap_J.push_back(c);
    for (auto& v : c) v += 0.25;
    h.snap_stretch.push_back(c);
  }
  return h;
}

// Rank 0 prints, per dataset, whether every rank wrote it collectively and each rank's element
// count: "<name> <collective> <elements of rank 0> <of rank 1> ...".
void print_written(const std::map<std::string, ArtefactWriter::Written>& written) {
  for (const auto& [name, w] : written) {
    int coll = w.collective ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &coll, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
    unsigned long long n = w.elements;
    std::vector<unsigned long long> all(static_cast<size_t>(g_size));
    MPI_Gather(&n, 1, MPI_UNSIGNED_LONG_LONG, all.data(), 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    if (g_rank != 0) continue;
    std::printf("%s %d", name.c_str(), coll);
    for (auto e : all) std::printf(" %llu", e);
    std::printf("\n");
  }
}

std::map<std::string, ArtefactWriter::Written> write_rank_result(const std::string& mesh_path,
                                                                 const std::string& out) {
  const Mesh mesh = read_mesh(mesh_path);
  const Patches patches = volume_patches(mesh, ElementOptions{});
  const Ownership own = owned_by(partition_patches(mesh, patches, g_size), patches, g_rank);
  Provenance prov;
  prov.producer = "collective-write-probe";
  prov.command = "collective-write-probe";
  return write_result(out, mesh, Boundary{}, rank_history(own), prov, &own);
}

void run(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "result" && argc == 4) return print_written(write_rank_result(argv[2], argv[3]));
  if (argc < 4) throw std::invalid_argument("usage: see the file's header");
  const int failing = std::stoi(argv[2]);
  if (mode == "file-size" && argc == 5) {
    // As a full disk would: writes beyond 64 KiB fail with EFBIG (no signal) on that rank.
    if (g_rank == failing) {
      std::signal(SIGXFSZ, SIG_IGN);
      const rlimit lim{1 << 16, 1 << 16};
      setrlimit(RLIMIT_FSIZE, &lim);
    }
    return print_written(write_rank_result(argv[3], argv[4]));
  }
  Provenance prov;
  prov.producer = prov.command = "collective-write-probe";
  ArtefactWriter w(argv[3], "probe", 1, prov, ArtefactWriter::Collective{});
  const std::vector<double> v(8, 1.0 * g_rank);
  const Rows mine{{{static_cast<std::uint64_t>(g_rank), 1}}};
  w.write("a", std::vector<double>(static_cast<size_t>(g_size), g_rank), {static_cast<std::uint64_t>(g_size)}, "1",
          Part{&mine, 0});
  if (mode == "throw-outside" && g_rank == failing) throw std::runtime_error("failing on purpose between writes");
  // A vector shorter than the shape it claims: refused by the writer on that rank alone.
  const bool bad = mode == "bad-call" && g_rank == failing;
  w.write("b", bad ? std::vector<double>(4) : v, {8}, "1");
  w.attribute("/", "done", std::int64_t{1});
  w.commit();
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  int rc = 0;
  try {
    run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "collective-write-probe: error: rank %d: %s\n", g_rank, e.what());
    rc = 1;
  }
  MPI_Finalize();
  return rc;
}
