// SPDX-License-Identifier: GPL-3.0-or-later
// parallel.solver "pressure_split" under mpirun (Eq. 1's Newton systems as the Q1-P0 saddle
// point of the penalty): the direct solution on the cuboid and on Cook's membrane in tet4 F-bar
// patches, and Krylov iterations per solve that grow far less with the penalty than GAMG's.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>

#include "fe_mpi_cases.hpp"
#include "mpi_support.hpp"
#include "mumodel/artefact.hpp"

using namespace mech_test;
using mumodel_test::exists;
using mumodel_test::run;

namespace {

// Krylov iterations per linear solve from fe-solve's closing line.
double krylov_per_solve(const std::string& err) {
  std::smatch m;
  if (!std::regex_search(err, m, std::regex(R"(([0-9]+) linear solves \(([0-9]+) Krylov iterations\))"))) return -1;
  return std::stod(m[2]) / std::stod(m[1]);
}

// The case on 2 ranks with the split against the one-process direct solver, to 1e-7 of the largest
// reaction and displacement (the GAMG test's tolerance).
void expect_split_matches_serial(const Case& c) {
  ASSERT_EQ(run(fe(0, c.args + " -o " + c.out("serial.h5"))).code, 0);
  auto r = run(fe(2, c.args + " -o " + c.out("split.h5")));
  ASSERT_EQ(r.code, 0) << r.err;
  const Difference d =
      difference(mechanics::read_result(c.out("split.h5")).history, mechanics::read_result(c.out("serial.h5")).history);
  EXPECT_LT(d.force, 1e-7);
  EXPECT_LT(d.u, 1e-7);
}

}  // namespace

// To the tolerance of the GAMG test (IterativeGamgReachesTheDirectSolution), alpha ramped to 0.7
// (the cuboid's tangent turns indefinite near 0.8).
TEST(MpiPressureSplit, CuboidReachesTheDirectSolution) {
  REQUIRE_MPI();
  const Case c = cuboid(4, R"({"time": {"grid": "activity"}, "output": {"every": 2},
    "newton": {"residual_rtol": 1e-9}, "parallel": {"solver": "pressure_split", "rtol": 1e-9}})", 0.7);
  expect_split_matches_serial(c);
  const json info = run_info(c.out("split.h5"));
  EXPECT_EQ(info.value("pc", ""), "fieldsplit") << info.dump();
  EXPECT_EQ(info.value("solver", ""), "pressure_split") << info.dump();
}

// Plane-strain Cook's membrane in tet4 F-bar patches, K/mu 2500: multi-cell patches, one pressure
// each, on 2 ranks against the one-process direct solver.
TEST(MpiPressureSplit, CooksMembraneTet4PatchesReachTheDirectSolution) {
  REQUIRE_MPI();
  const Case c = cook_case(R"({"time": {"grid": "uniform", "dt": 0.5, "t_end": 1},
    "newton": {"residual_rtol": 1e-9}, "parallel": {"solver": "pressure_split", "rtol": 1e-9}})");
  expect_split_matches_serial(c);
}

// 16x4x4 cuboid, alpha to 0.7 in 4 steps, penalty 10 mu and the default 1267 mu (mu = 2 (c1 + c2)
// of the muscle): GAMG's iterations per solve grow about 12 times (docs/parallel.md), the split's
// a few times less than that.
TEST(MpiPressureSplit, IterationsGrowFarLessWithThePenaltyThanGamg) {
  REQUIRE_MPI();
  TempDir d{"fe-split"};
  write_mesh(d / "mesh.h5", musculotendon_cuboid({16, 4, 4}).first, Provenance::current());
  write_activity(d / "activity.h5", ramp_activity(4, 0.7), Provenance::current());
  const double mu = 2 * (35600.0 + 3860.0);
  std::map<std::string, double> its;
  for (const std::string solver : {"iterative", "pressure_split"})
    for (const double k : {10.0, 1e8 / mu}) {
      const std::string tag = solver + std::to_string(static_cast<int>(k));
      std::ofstream(d / (tag + ".material.json")) << json{{"penalty", k * mu}}.dump();
      std::ofstream(d / (tag + ".json")) << json{{"time", {{"grid", "activity"}}},
                                                 {"output", {{"vtk", false}}},
                                                 {"parallel", {{"solver", solver}}}}.dump();
      auto r = run(fe(1, "--mesh " + d / "mesh.h5" + " --activity " + d / "activity.h5" + " --material " +
                             d / (tag + ".material.json") + " --bc " + kData + "bar.isometric.bc.json -c " +
                             d / (tag + ".json") + " -o " + d / (tag + ".h5")));
      ASSERT_EQ(r.code, 0) << tag << ": " << r.err;
      its[tag] = krylov_per_solve(r.err);
      ASSERT_GT(its[tag], 0) << r.err;
      std::printf("%s, penalty %.0f mu: %.1f Krylov iterations per solve\n", solver.c_str(), k, its[tag]);
    }
  const double gamg = its["iterative1267"] / its["iterative10"], split = its["pressure_split1267"] / its["pressure_split10"];
  std::printf("growth 10 mu -> 1267 mu: GAMG x%.2f, pressure split x%.2f\n", gamg, split);
  // Measured (2026-12-17): GAMG x13.4, the split x2.57 with the default split_keep (x2.75 with
  // the whole penalty in the pressures); the split's growth saturates as c grows, where the
  // pressure block stops mattering beside B K^-1 B^T.
  EXPECT_GT(gamg, 8.0);
  EXPECT_LT(split, 3.5);
  EXPECT_LT(3 * split, gamg);
}

// Full activation with the fibres on the force-length law's ascending limb (lambda_opt 1.05),
// 16x4x4, 10 steps: with the whole penalty in the pressures (split_keep 0) K_uu holds the
// pressure's geometric terms and no volumetric stiffness, and the split fails (without the
// fallback factorisation, which would carry it); keeping 10 shear
// moduli of it in K_uu (the default) reaches the one-process direct solution.
TEST(MpiPressureSplit, KeptVolumetricStiffnessCarriesTheSplitToFullActivation) {
  REQUIRE_MPI();
  TempDir d{"fe-split-keep"};
  write_mesh(d / "mesh.h5", musculotendon_cuboid({16, 4, 4}).first, Provenance::current());
  write_activity(d / "activity.h5", ramp_activity(10, 1.0), Provenance::current());
  std::ofstream(d / "material.json") << R"({"lambda_opt": 1.05})";
  const std::string args = "--mesh " + d / "mesh.h5" + " --activity " + d / "activity.h5" + " --material " +
                           d / "material.json" + " --bc " + kData + "bar.isometric.bc.json";
  auto config = [&](const std::string& name, const std::string& parallel) {
    std::ofstream(d / name) << R"({"time": {"grid": "activity"}, "output": {"vtk": false},
      "newton": {"residual_rtol": 1e-9, "max_cutbacks": 2}, "parallel": )" + parallel + "}";
    return " -c " + d / name;
  };
  ASSERT_EQ(run(fe(0, args + config("serial.json", "{}") + " -o " + d / "serial.h5")).code, 0);
  auto r = run(fe(1, args + config("keep0.json", R"({"solver": "pressure_split", "split_keep": 0, "fallback": "none"})") + " -o " +
                         d / "keep0.h5"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_FALSE(exists(d / "keep0.h5"));
  r = run(fe(1, args + config("keep.json", R"({"solver": "pressure_split", "rtol": 1e-9})") + " -o " + d / "keep.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  std::printf("split_keep 10: %.1f Krylov iterations per solve\n", krylov_per_solve(r.err));
  const Difference diff =
      difference(mechanics::read_result(d / "keep.h5").history, mechanics::read_result(d / "serial.h5").history);
  EXPECT_LT(diff.force, 1e-7);
  EXPECT_LT(diff.u, 1e-7);
  EXPECT_DOUBLE_EQ(run_info(d / "keep.h5")["pressure_split"].value("pressure_penalty", 0.0),
                   1e8 * 1e8 / (1e8 + 10 * 2 * (35600.0 + 3860.0)));
}

// The split needs one J_bar per patch: plain F (element.volumetric "standard") is refused once.
TEST(MpiPressureSplit, StandardVolumetricIsRefused) {
  REQUIRE_MPI();
  const Case c = cuboid(2, R"({"time": {"grid": "activity"}, "element": {"volumetric": "standard"},
    "parallel": {"solver": "pressure_split"}})");
  auto r = run(fe(2, c.args + " -o " + c.out("r.h5")));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("element.volumetric"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(c.out("r.h5")));
}

// Nothing to split: the split's pressures carry the muscle's penalty, and a mesh all of bone (or
// of a muscle with penalty 0) has none; refused once as bad input, no result.
TEST(MpiPressureSplit, MeshWithoutPenaltyIsRefused) {
  REQUIRE_MPI();
  const Case c = muscle_on_bone({4, 2, 2}, 1, false);
  std::ofstream(c.d / "material.json") << R"({"materials": [{"sets": ["muscle", "bone"], "law": "bone"}]})";
  std::ofstream(c.d / "config.json") << R"({"time": {"grid": "activity"}, "parallel": {"solver": "pressure_split"}})";
  auto r = run(fe(2, c.args + " -c " + c.d / "config.json" + " -o " + c.out("r.h5")));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("needs a muscle material with a penalty above 0"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("fe-solve: error:"), r.err.rfind("fe-solve: error:")) << r.err;  // once, not per rank
  EXPECT_FALSE(exists(c.out("r.h5")));
}
