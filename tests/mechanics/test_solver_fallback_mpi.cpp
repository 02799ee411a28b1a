// SPDX-License-Identifier: GPL-3.0-or-later
// The scalable solvers under mpirun (parallel.solver iterative and pressure_split, Eq. 1's Newton
// systems) where they cannot solve a system alone: the parallel factorisation of
// parallel.fallback takes it over and every solver, on 2 and 3 ranks, reaches the reactions of
// the one-process direct solver; a muscle block between bone-stiff blocks (contrast 1e5); and
// hopeless Krylov solves given up early, the iterative solver's and the direct path's reused
// factor's; a muscle block in series with a bone block (two materials, contrast 1e5), clamped and sliding.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "fe_mpi_cases.hpp"
#include "mpi_support.hpp"
#include "mumodel/artefact.hpp"

using namespace mech_test;
using mumodel_test::exists;
using mumodel_test::run;

namespace {

// Every solve to 1e-10 of its right-hand side and Newton to 1e-10 of the force scale, so that
// two converged runs differ by far less than the 1e-8 compared; `max_cutbacks` 2 keeps a failing
// run short.
const char* kTight = R"("newton": {"residual_rtol": 1e-10, "krylov_forcing": 0, "max_cutbacks": 2})";

using Cuboid = Case;  // a case's folder and its arguments without -c (config below)

// The benchmark's musculotendon cuboid (both ends fixed), alpha ramped to 1 in `steps` steps;
// `tendon` scales the tendon's constants c1, c2, c3 (1: the default tendon, 1000 times the
// muscle's shear modulus).
Cuboid cuboid(std::array<std::int64_t, 3> cells, int steps, double tendon) {
  Cuboid c;
  write_mesh(c.d / "mesh.h5", musculotendon_cuboid(cells).first, Provenance::current());
  write_activity(c.d / "activity.h5", ramp_activity(steps, 1.0), Provenance::current());
  std::ofstream(c.d / "material.json")
      << json{{"tendon", {{"c1", 3.56e7 * tendon}, {"c2", 3.86e6 * tendon}, {"c3", 2.0e7 * tendon}}}}.dump();
  c.args = "--mesh " + c.d / "mesh.h5" + " --activity " + c.d / "activity.h5" + " --material " +
           c.d / "material.json" + " --bc " + kData + "bar.isometric.bc.json -q";
  return c;
}

std::string config(const Cuboid& c, const std::string& name, const std::string& parallel) {
  std::ofstream(c.d / name) << R"({"time": {"grid": "activity"}, "output": {"vtk": false, "every": 100}, )" +
                                   std::string(kTight) + R"(, "parallel": )" + parallel + "}";
  return " -c " + c.d / name;
}

// Every solver of `solvers` on 2 and 3 ranks (`ranks`) against the one-process direct solver: the reactions
// to 1e-8 of the largest; returns the fallback systems of each iterative run.
std::map<std::string, long> expect_every_solver_matches_direct(
    const Cuboid& c, const std::string& extra,
    const std::vector<std::string>& solvers = {"direct", "pressure_split", "iterative"},
    const std::vector<int>& ranks = {2, 3}) {
  std::map<std::string, long> fallbacks;
  auto r = run(fe(0, c.args + config(c, "serial.json", "{}") + " -o " + c.d / "serial.h5"));
  EXPECT_EQ(r.code, 0) << r.err;
  if (r.code != 0) return fallbacks;
  const History serial = mechanics::read_result(c.d / "serial.h5").history;
  for (const std::string& solver : solvers)
    for (int np : ranks) {
      const std::string tag = solver + "-np" + std::to_string(np);
      const std::string par = R"({"solver": ")" + solver + R"(", "rtol": 1e-10)" + extra + "}";
      r = run(fe(np, c.args + config(c, tag + ".json", par) + " -o " + c.d / (tag + ".h5")));
      EXPECT_EQ(r.code, 0) << tag << ": " << r.err;
      if (r.code != 0) continue;
      const Difference diff = difference(mechanics::read_result(c.d / (tag + ".h5")).history, serial);
      EXPECT_LT(diff.force, 1e-8) << tag;
      const json info = run_info(c.d / (tag + ".h5"));
      if (solver != "direct") fallbacks[tag] = info["fallback"].value("systems", -1L);
      std::printf("%s: reactions within %.2e of the direct ones; %s\n", tag.c_str(), diff.force,
                  info.contains("fallback") ? info["fallback"].dump().c_str() : "");
    }
  return fallbacks;
}

}  // namespace

// The 16x4x4 cuboid (tendon 1000 times the muscle) to alpha 1 in 10 steps with a Krylov budget
// (parallel.max_iterations 90) that the pressure split needs up to alpha 0.9 and exceeds at
// alpha 1, as it exceeds 1000 at 48x12x12 (docs/parallel.md): alone it stops at t = 1 s, every
// cut-back failing too (GAMG at t = 0.1 s). The fallback factorisation takes the systems it
// cannot solve, and both reach the direct reactions (the budget is not the direct solver's: its
// runs on 2 and 3 ranks are MpiFeSolve.MusculotendonCuboidMatchesSerialOnOneTwoAndThreeRanks).
TEST(MpiSolverFallback, StuckIterativeStepReachesTheDirectReactions) {
  REQUIRE_MPI();
  // Under the sanitizers, 8x4x4 with a budget of 20 that the split exceeds from the first step.
  const bool small = mumodel_test::kSanitized;
  const Cuboid c =
      cuboid(small ? std::array<std::int64_t, 3>{8, 4, 4} : std::array<std::int64_t, 3>{16, 4, 4}, 10, 1.0);
  const std::string budget = small ? "20" : "90";
  const auto fb = expect_every_solver_matches_direct(c, R"(, "max_iterations": )" + budget,
                                                     {"pressure_split", "iterative"});
  // Without the fallback the same run fails, as before parallel.fallback existed.
  auto r = run(fe(
      2, c.args +
             config(c, "none.json",
                    R"({"solver": "pressure_split", "rtol": 1e-10, "fallback": "none", "max_iterations": )" +
                        budget + "}") +
             " -o " + c.d / "none.h5"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_FALSE(exists(c.d / "none.h5"));
  ASSERT_TRUE(fb.count("pressure_split-np2"));
  EXPECT_GT(fb.at("pressure_split-np2"), 0);
  EXPECT_GT(fb.at("iterative-np2"), 0);
}

// A muscle block between two blocks 1e5 times stiffer (the tendon regions with the tendon's
// constants scaled 100 times, as bone beside muscle), 8x4x4, alpha to 1 in 5 steps.
TEST(MpiSolverFallback, BoneContrastBlocksReachTheDirectReactions) {
  REQUIRE_MPI();
  const Cuboid c = cuboid({8, 4, 4}, 5, 100.0);
  expect_every_solver_matches_direct(c, "");
}

// A muscle block in series with a bone block (two materials: the pressure split's pressures in
// the muscle's patches only, the bone's whole tangent in K_uu), 8x2x2 cells, the bone 1e5 times
// the muscle's shear modulus, alpha to 1 in 4 steps: every solver on 2 and 3 ranks reaches the one-process
// direct reactions to 1e-8; the split records the muscle's pressure penalty and none for bone.
// Under the sanitizers the scalable solvers alone (direct on N ranks: the cuboid tests).
TEST(MpiSolverFallback, MuscleOnBoneReachesTheDirectReactionsWithEverySolver) {
  REQUIRE_MPI();
  const Case c = muscle_on_bone({8, 2, 2}, 4, false);
  if (mumodel_test::kSanitized)
    expect_every_solver_matches_direct(c, "", {"pressure_split", "iterative"});
  else
    expect_every_solver_matches_direct(c, "");
  const json split = run_info(c.out("pressure_split-np2.h5"))["pressure_split"];
  const double mu = 2 * (3.56e4 + 3.86e3);
  ASSERT_TRUE(split["pressure_penalty"].is_array()) << split.dump();
  EXPECT_DOUBLE_EQ(split["pressure_penalty"][0].get<double>(), 1e8 * 1e8 / (1e8 + 10 * mu));
  EXPECT_EQ(split["pressure_penalty"][1].get<double>(), 0.0);
}

// The same with the muscle's end face sliding on its plane (u_x = 0; the nodal frames rotated,
// K_uu' = T^T K_uu T and B' = B T): the split alone (no fallback) on 2 and 3 ranks reaches the
// direct reactions. With B left unrotated the split's systems are not the tangent's, and its
// Newton attempts fail (the fallback's factor then redid 4 of them). Under the sanitizers on 3 ranks only.
TEST(MpiSolverFallback, MuscleOnBoneSlidingSplitReachesTheDirectReactions) {
  REQUIRE_MPI();
  const Case c = muscle_on_bone({8, 2, 2}, 4, true);
  expect_every_solver_matches_direct(c, R"(, "fallback": "none")", {"pressure_split"},
                                     mumodel_test::kSanitized ? std::vector<int>{3} : std::vector<int>{2, 3});
}

// A solve the iterative solver cannot finish is given up early (parallel.give_up_from), not after
// max_iterations: GAMG replaced by Jacobi in GMRES(10), which on the nearly incompressible
// cuboid does not reach 1e-10 in 1000 iterations. With give_up_from 0 the failed solve spends all
// 1000 before the fallback takes it; by default it is given up after fewer, its projected miss
// said in the message, and both runs reach the direct reactions.
TEST(MpiSolverFallback, HopelessSolveIsGivenUpBeforeMaxIterations) {
  REQUIRE_MPI();
  const Cuboid c = cuboid({8, 4, 4}, 2, 1.0);
  auto r = run(fe(0, c.args + config(c, "serial.json", "{}") + " -o " + c.d / "serial.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  const History serial = mechanics::read_result(c.d / "serial.h5").history;
  const std::string loud = c.args.substr(0, c.args.rfind(" -q"));  // the fallback's line is on stderr
  std::map<std::string, std::string> err;
  for (const std::string from : {"0", "20"}) {
    const std::string par =
        R"({"solver": "iterative", "rtol": 1e-10, "petsc_options": "-pc_type jacobi -ksp_gmres_restart 10", "give_up_from": )" +
        from + "}";
    r = run(fe(2, loud + config(c, from + ".json", par) + " -o " + c.d / (from + ".h5")));
    ASSERT_EQ(r.code, 0) << from << ": " << r.err;
    EXPECT_LT(difference(mechanics::read_result(c.d / (from + ".h5")).history, serial).force, 1e-8) << from;
    err[from] = r.err;
  }
  EXPECT_NE(err["0"].find("the iterative solver failed (1000 Krylov iterations)"), std::string::npos)
      << err["0"];
  const auto at = err["20"].find("the iterative solver failed (given up after ");
  ASSERT_NE(at, std::string::npos) << err["20"];
  const int its =
      std::stoi(err["20"].substr(at + std::string("the iterative solver failed (given up after ").size()));
  std::printf("given up after %d Krylov iterations\n", its);
  EXPECT_GE(its, 20);
  EXPECT_LT(its, 1000);
}

// The direct path's reused factor on N ranks gives a hopeless GMRES up early, as one process does
// (ReusedFactorisation.HopelessReuseIsGivenUpBeforeMaxIterations): the 16x4x4 cuboid to alpha 1
// in one step, its Newton systems solved by GMRES(1) (restart 1, "-ksp_gmres_restart 1") with the
// factor of the first one. Minimal-residual steps with a factor of the unloaded tangent cannot
// reach 1e-10 in krylov_max_iterations on the loaded ones: with krylov_give_up_from 0 every such
// attempt spends all of them before the tangent is refactorised; with 5 each is given up between
// 5 and max_iterations, and both runs take the same Newton path to the one-process reactions.
TEST(MpiSolverFallback, HopelessReusedFactorIsGivenUpBeforeMaxIterations) {
  REQUIRE_MPI();
  // Under the sanitizers the watched run alone, with a budget of 30 (its attempts still fail).
  const std::string budget = mumodel_test::kSanitized ? "30" : "100";
  const std::vector<std::string> froms =
      mumodel_test::kSanitized ? std::vector<std::string>{"5"} : std::vector<std::string>{"0", "5"};
  const Cuboid c = cuboid({16, 4, 4}, 1, 1.0);
  auto r = run(fe(0, c.args + config(c, "serial.json", "{}") + " -o " + c.d / "serial.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  const History serial = mechanics::read_result(c.d / "serial.h5").history;
  const std::string verbose = c.args.substr(0, c.args.rfind(" -q")) + " -v";
  const std::regex failed(R"(linear solve: Krylov (\d+) iterations failed)");
  std::map<std::string, std::vector<int>> attempts;
  for (const std::string& from : froms) {
    std::ofstream(c.d / (from + ".json"))
        << R"({"time": {"grid": "activity"}, "output": {"vtk": false, "every": 100}, "newton": {"residual_rtol": 1e-10, )"
           R"("krylov_forcing": 0, "chord_factor": 0, "krylov_max_iterations": )" +
               budget + R"(, "krylov_refactor_iterations": )" + budget + R"(, "krylov_give_up_from": )" +
               from + R"(}, "parallel": {"solver": "direct", "petsc_options": "-ksp_gmres_restart 1"}})";
    r = run(fe(2, verbose + " -c " + c.d / (from + ".json") + " -o " + c.d / (from + ".h5")));
    ASSERT_EQ(r.code, 0) << from << ": " << r.err;
    EXPECT_LT(difference(mechanics::read_result(c.d / (from + ".h5")).history, serial).force, 1e-8) << from;
    for (auto it = std::sregex_iterator(r.err.begin(), r.err.end(), failed); it != std::sregex_iterator();
         ++it)
      attempts[from].push_back(std::stoi((*it)[1]));
  }
  std::printf("failed reuse attempts: %zu with give_up_from 0, %zu with 5; iterations with 5:",
              attempts["0"].size(), attempts["5"].size());
  for (int n : attempts["5"]) std::printf(" %d", n);
  std::printf("\n");
  ASSERT_FALSE(attempts["5"].empty());
  if (!mumodel_test::kSanitized) {
    for (int n : attempts["0"]) EXPECT_EQ(n, std::stoi(budget));
    EXPECT_EQ(attempts["5"].size(), attempts["0"].size());
  }
  for (int n : attempts["5"]) {
    EXPECT_GE(n, 5);
    EXPECT_LT(n, std::stoi(budget));
  }
}

// The step-level last resort (parallel.fallback_retry): a Newton attempt that fails although the
// iterative solver solved every one of its systems within its tolerance. GAMG's solves are
// loosened to 1e-1 of their right-hand side (-ksp_rtol 0.1, which the fallback's own options
// prefix keeps from the factorisation), so Newton converges about linearly and 4 iterations
// (newton.max_iterations) cannot bring the 8x4x4 cuboid's residual to 1e-10 of the force scale,
// which the direct solver's quadratic convergence reaches in 3; no solve fails, so the
// system-level fallback never starts. Without the retry the first step fails (no cut-backs:
// exit 1, no result); with it every failed attempt is redone on the factorisation, said on
// stderr and counted in the provenance, and the run reaches the one-process direct reactions to
// 1e-8: `iterative` on 2 ranks and (not under the sanitizers) `pressure_split` on 3.
TEST(MpiSolverFallback, FailedNewtonAttemptIsRedoneOnTheFactor) {
  REQUIRE_MPI();
  const Cuboid c = cuboid({8, 4, 4}, 2, 1.0);
  const std::string loud = c.args.substr(0, c.args.rfind(" -q"));  // the redo's line is on stderr
  const auto cfg = [&](const std::string& name, const std::string& parallel) {
    std::ofstream(c.d / name)
        << R"({"time": {"grid": "activity"}, "output": {"vtk": false, "every": 100}, "newton": {"residual_rtol": 1e-10, )"
           R"("krylov_forcing": 0, "max_iterations": 4, "max_cutbacks": 0}, "parallel": )" +
               parallel + "}";
    return " -c " + c.d / name;
  };
  auto r = run(fe(0, c.args + cfg("serial.json", "{}") + " -o " + c.d / "serial.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  const History serial = mechanics::read_result(c.d / "serial.h5").history;
  const auto par = [](const std::string& solver, const std::string& retry) {
    return R"({"solver": ")" + solver +
           R"(", "rtol": 1e-10, "petsc_options": "-ksp_rtol 0.1", "fallback_retry": )" + retry + "}";
  };
  r = run(fe(2, loud + cfg("none.json", par("iterative", "false")) + " -o " + c.d / "none.h5"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_FALSE(exists(c.d / "none.h5"));
  EXPECT_EQ(r.err.find("the iterative solver failed"), std::string::npos) << r.err;  // no solve failed
  EXPECT_EQ(r.err.find("is redone"), std::string::npos) << r.err;
  std::vector<std::pair<std::string, int>> runs{{"iterative", 2}};
  if (!mumodel_test::kSanitized) runs.emplace_back("pressure_split", 3);
  for (const auto& [solver, np] : runs) {
    const std::string tag = solver + "-np" + std::to_string(np);
    r = run(fe(np, loud + cfg(tag + ".json", par(solver, "true")) + " -o " + c.d / (tag + ".h5")));
    ASSERT_EQ(r.code, 0) << tag << ": " << r.err;
    const Difference diff = difference(mechanics::read_result(c.d / (tag + ".h5")).history, serial);
    EXPECT_LT(diff.force, 1e-8) << tag;
    long redone = 0;
    for (auto at = r.err.find("this attempt is redone with GMRES + the parallel factorisation");
         at != std::string::npos; at = r.err.find("this attempt is redone", at + 1))
      ++redone;
    const json fb = run_info(c.d / (tag + ".h5"))["fallback"];
    std::printf("%s: reactions within %.2e of the direct ones, %ld attempts redone; %s\n", tag.c_str(),
                diff.force, redone, fb.dump().c_str());
    EXPECT_GT(redone, 0) << tag << ": " << r.err;
    EXPECT_EQ(fb.value("attempts", -1L), redone) << tag;
    EXPECT_EQ(r.err.find("the iterative solver failed"), std::string::npos) << tag;
  }
}

// The fallback where its factor does not fit (parallel.fallback_memory): the scalable paths serve
// where the direct factor is too big, and there the fallback's is too; it must fail, not have the
// ranks killed for want of memory. The stuck step of StuckIterativeStepReachesTheDirectReactions
// with 1 MiB per rank allowed: MUMPS refuses the factorisation before allocating it (its error
// -19), the run says so once, goes on as with `fallback` none (cut-backs) and fails as that run
// does (exit 1, no result), where with the default limit (the machine's available memory) the
// same run reaches the direct reactions (the test above).
TEST(MpiSolverFallback, FallbackThatDoesNotFitFailsCleanly) {
  REQUIRE_MPI();
  const bool small = mumodel_test::kSanitized;
  const Cuboid c =
      cuboid(small ? std::array<std::int64_t, 3>{8, 4, 4} : std::array<std::int64_t, 3>{16, 4, 4}, 10, 1.0);
  const std::string loud = c.args.substr(0, c.args.rfind(" -q"));
  const std::string par = R"({"solver": "pressure_split", "rtol": 1e-10, "fallback_memory": 1, "max_iterations": )" +
                          std::string(small ? "20" : "90") + "}";
  const auto r = run(fe(2, loud + config(c, "tiny.json", par) + " -o " + c.d / "tiny.h5"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_FALSE(exists(c.d / "tiny.h5"));
  const std::string said = "the parallel factorisation does not fit";
  const size_t at = r.err.find(said);
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(said, at + 1), std::string::npos) << "said more than once:\n" << r.err;
  EXPECT_NE(r.err.find("may take 1 (parallel.fallback_memory) (MUMPS error -19)"), std::string::npos) << r.err;
  std::smatch m;
  const std::string line = r.err.substr(at, r.err.find('\n', at) - at);
  ASSERT_TRUE(std::regex_search(line, m, std::regex("needs about ([0-9]+) MiB per rank"))) << line;
  EXPECT_GT(std::stol(m[1]), 1) << line;  // MUMPS's own estimate, above the limit it refused
  EXPECT_EQ(r.err.find("is redone"), std::string::npos) << r.err;  // no retry on a factor that cannot be made
}
