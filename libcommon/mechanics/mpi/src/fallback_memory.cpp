// SPDX-License-Identifier: GPL-3.0-or-later
// The fallback factorisation's memory limit and its failure report (fallback_memory.hpp): MUMPS
// checks its estimate against ICNTL(23) before it allocates the factor, and returns -19 instead.
#include "mumodel/mechanics/fallback_memory.hpp"

#include <petscmat.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace mumodel::mechanics {

namespace {

// This machine's available memory [MiB]; -1 when unknown.
double available_memory_mib() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib / 1024.0;
  return -1;
}

}  // namespace

long fallback_memory_limit_mib(double configured) {
  double mine = configured;
  if (!(mine > 0)) {
    // Ranks on one machine share its memory: each may take its part of what is available.
    MPI_Comm node = MPI_COMM_NULL;
    MPI_Comm_split_type(PETSC_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    int on_node = 1;
    MPI_Comm_size(node, &on_node);
    MPI_Comm_free(&node);
    const double avail = available_memory_mib();
    mine = avail > 0 ? avail / on_node : 0.0;
  }
  // Unknown on one rank (0) makes it unknown for all: no limit rather than a wrong one.
  double least = mine > 0 ? mine : 0.0, any_unknown = mine > 0 ? 0.0 : 1.0;
  MPI_Allreduce(MPI_IN_PLACE, &least, 1, MPI_DOUBLE, MPI_MIN, PETSC_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &any_unknown, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  return any_unknown > 0 ? 0 : std::max(1L, static_cast<long>(least));
}

std::string factor_memory_failure(PC pc, long limit_mib) {
  Mat F = nullptr;
  MatSolverType type = nullptr;
  if (PCFactorGetMatSolverType(pc, &type) != 0 || !type || std::string(type) != MATSOLVERMUMPS) return {};
  if (PCFactorGetMatrix(pc, &F) != 0 || !F) return {};
  PetscInt error = 0, estimate = 0;
  if (MatMumpsGetInfog(F, 1, &error) != 0) return {};
  if (error != -8 && error != -9 && error != -11 && error != -13 && error != -19) return {};
  MatMumpsGetInfog(F, 16, &estimate);
  std::ostringstream s;
  s << "the parallel factorisation does not fit: MUMPS needs about " << estimate << " MiB per rank";
  if (limit_mib > 0) s << " and may take " << limit_mib << " (parallel.fallback_memory)";
  s << " (MUMPS error " << error << ")";
  return s.str();
}

}  // namespace mumodel::mechanics
