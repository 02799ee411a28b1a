// SPDX-License-Identifier: GPL-3.0-or-later
// parallel.near_null "rigid_per_material" on 2 ranks: GAMG with the rigid-body modes of each
// material (rigid_modes.hpp) on the benchmark's musculotendon cuboid over a bone slab of its own
// material, solved by GAMG alone (no fallback), against the one-process direct reactions.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "fe_mpi_cases.hpp"
#include "mech_support.hpp"
#include "mpi_support.hpp"
#include "mumodel/activity.hpp"
#include "mumodel/mechanics/result.hpp"
#include "run_tool.hpp"

using namespace mech_test;
using mumodel_test::run;

// 8x4x4 (40 x 10 x 10 mm), the lowest layer of cells bone (E 15 GPa: 1.5e5 times the muscle's
// shear modulus), alpha ramped to 0.5 in 2 steps (below the limit point, where GAMG converges),
// every solve to 1e-10 and `fallback` none: the 2-rank reactions are GAMG's own and must be the
// direct solver's to 1e-8; the provenance records the near-null space asked for.
TEST(MpiNearNull, PerMaterialModesReachTheDirectReactionsOnABoneSlab) {
  REQUIRE_MPI();
  TempDir d("near-null");
  Mesh mesh = musculotendon_cuboid({8, 4, 4}).first;
  for (std::int64_t c = 0; c < mesh.n_cells(); ++c)
    mesh.cell_sets[mesh.centroid(c)[2] < 0.0025 ? "bone" : "musculotendon"].push_back(c);
  write_mesh(d / "mesh.h5", mesh, Provenance::current());
  write_activity(d / "activity.h5", ramp_activity(2, 0.5), Provenance::current());
  std::ofstream(d / "material.json") << R"({"materials": [{"sets": ["musculotendon"], "law": "muscle"},
    {"sets": ["bone"], "law": "bone", "E": 1.5e10, "nu": 0.3}]})";
  const std::string args = "--mesh " + d / "mesh.h5" + " --activity " + d / "activity.h5" + " --material " +
                           d / "material.json" + " --bc " + kData + "bar.isometric.bc.json -q";
  auto config = [&](const std::string& name, const std::string& parallel) {
    std::ofstream(d / name) << R"({"time": {"grid": "activity"}, "output": {"vtk": false, "every": 100},
      "newton": {"residual_rtol": 1e-10, "krylov_forcing": 0}, "parallel": )" +
                                   parallel + "}";
    return " -c " + d / name;
  };
  auto r = run(fe(0, args + config("serial.json", "{}") + " -o " + d / "serial.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  const History serial = mechanics::read_result(d / "serial.h5").history;
  // Under the sanitizers the new near-null space alone (the whole mesh's is every other MPI test's).
  std::vector<std::string> kinds{"rigid_per_material"};
  if (!mumodel_test::kSanitized) kinds.insert(kinds.begin(), "rigid");
  for (const std::string& kind : kinds) {
    const std::string par =
        R"({"solver": "iterative", "rtol": 1e-10, "fallback": "none", "near_null": ")" + kind + R"("})";
    r = run(fe(2, args + config(kind + ".json", par) + " -o " + d / (kind + ".h5")));
    ASSERT_EQ(r.code, 0) << kind << ": " << r.err;
    const Difference diff = difference(mechanics::read_result(d / (kind + ".h5")).history, serial);
    std::printf("%s: reactions within %.2e of the direct ones\n", kind.c_str(), diff.force);
    EXPECT_LT(diff.force, 1e-8) << kind;
    const json cfg = ArtefactReader(d / (kind + ".h5"), mechanics::kResultFormat, mechanics::kResultVersion)
                         .parameters()["config"];
    EXPECT_EQ(cfg["parallel"]["near_null"], kind) << cfg.dump();
  }
}
