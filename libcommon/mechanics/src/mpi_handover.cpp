// SPDX-License-Identifier: GPL-3.0-or-later
// The hand-over decision of fe-solve under mpirun (see the header); the config is only peeked
// at: the tool that runs reads and checks it in full.
#include "mumodel/mechanics/mpi_handover.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "mumodel/config.hpp"

namespace mumodel::mechanics {

int launched_ranks() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* s = std::getenv(v)) return std::max(1, std::atoi(s));
  return std::getenv("PMIX_RANK") ? 1 : 0;
}

bool needs_mpi_build(int argc, char** argv) {
  const int ranks = launched_ranks();
  if (ranks != 1) return ranks > 1;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "-c" || a == "--config") && i + 1 < argc) path = argv[i + 1];
    if (a.rfind("--config=", 0) == 0) path = a.substr(9);
  }
  if (path.empty()) return false;
  std::ifstream in(path);
  const json cfg = json::parse(in, nullptr, false);
  if (cfg.is_discarded() || !cfg.is_object()) return true;  // the MPI build reports what is wrong
  const auto p = cfg.find("parallel");
  return p != cfg.end() && p->is_object() && p->value("solver", json("direct")) != json("direct");
}

}  // namespace mumodel::mechanics
