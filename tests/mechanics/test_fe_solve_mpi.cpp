// SPDX-License-Identifier: GPL-3.0-or-later
// fe-solve under mpirun against the one-process solver: the musculotendon cuboid with active
// stress, Cook's membrane in tet4 F-bar patches, on 1 (the one-process path stays), 2 and 3 ranks
// (3: an uneven partition);
// the same datasets, shapes, types and attributes in result.h5 (written collectively), read by
// inspect and metrics; GAMG reaching the direct solution, the same bytes twice; one rank killed
// mid-run (no result) and the run resumed on another rank count; bad input refused once; a
// two-unit kappa with the conduction delay, each rank holding its own cells' points; and a point
// activation (fe-solve --activation) read by every rank for its own cells.
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>
#include <vector>

#include "fe_mpi_cases.hpp"
#include "mech_support.hpp"
#include "mpi_support.hpp"
#include "mumodel/activity.hpp"
#include "mumodel/artefact.hpp"
#include "mumodel/elements.hpp"
#include "mumodel/kappa.hpp"
#include "mumodel/mechanics/mpi_handover.hpp"
#include "mumodel/mechanics/result.hpp"
#include "mumodel/point_activation.hpp"
#include "run_tool.hpp"

using namespace mech_test;
using mumodel_test::bin;
using mumodel_test::exists;
using mumodel_test::run;
using mumodel_test::TempDir;

namespace {

using mpi_test::layout;
using mpi_test::mpirun_args;

// Configs whose linear solves go to krylov_rtol (krylov_forcing 0): the rank counts are compared
// to 1e-9, a test of the partitioned assembly and solvers, tighter than the residual test itself,
// whose tolerance inexact solves would otherwise fill.
const std::string kRamp = R"({"time": {"grid": "activity"}, "output": {"every": 2},
  "newton": {"residual_rtol": 1e-9, "krylov_forcing": 0}})";
const std::string kCheckpoint = R"({"time": {"grid": "activity"}, "output": {"every": 5},
  "checkpoint": {"every": 3}, "newton": {"krylov_forcing": 0}})";

void expect_ranks_match_serial(const Case& c, double tol, const std::vector<int>& rank_counts = {1, 2, 3}) {
  ASSERT_EQ(run(fe(0, c.args + " -o " + c.out("serial.h5"))).code, 0);
  const auto ref = mechanics::read_result(c.out("serial.h5")).history;
  const auto shapes = layout(c.out("serial.h5"));
  ASSERT_GT(shapes.size(), 10u);
  for (int np : rank_counts) {
    const std::string out = c.out("np" + std::to_string(np) + ".h5");
    auto r = run(fe(np, c.args + " -o " + out));
    ASSERT_EQ(r.code, 0) << "np " << np << ": " << r.err;
    const Difference d = difference(mechanics::read_result(out).history, ref);
    EXPECT_LT(d.force, tol) << "np " << np;
    EXPECT_LT(d.u, tol) << "np " << np;
    EXPECT_EQ(layout(out), shapes) << "np " << np;
    const json run_info =
        ArtefactReader(out, mechanics::kResultFormat, mechanics::kResultVersion).parameters()["run"];
    EXPECT_EQ(run_info.value("ranks", 0), np);
  }
}

}  // namespace

TEST(MpiFeSolve, MusculotendonCuboidMatchesSerialOnOneTwoAndThreeRanks) {
  REQUIRE_MPI();
  const Case c = cuboid(10, kRamp);
  expect_ranks_match_serial(c, 1e-9);
  // The three-rank result, written collectively, is read by the other tools as the serial one:
  // its inputs verify, and the force metrics are the serial run's.
  auto v = run(bin("inspect") + " --verify " + c.out("np3.h5"));
  EXPECT_EQ(v.code, 0) << v.out << v.err;
  EXPECT_EQ(std::count(v.out.begin(), v.out.end(), '\n'), 5)
      << v.out;  // mesh, activity, material, bc, config
  for (const std::string run_name : {"serial", "np3"})
    ASSERT_EQ(run(bin("metrics") + " force -q --result " + c.out(run_name + ".h5") + " -o " +
                  c.out(run_name + ".json"))
                  .code,
              0);
  const double peak = json::parse(mumodel_test::slurp(c.out("serial.json"))).at("peak_force_N").get<double>();
  EXPECT_NEAR(json::parse(mumodel_test::slurp(c.out("np3.json"))).at("peak_force_N").get<double>(), peak,
              1e-9 * peak);
  // fe-solve's own sums have a fixed order: one rank repeats to the bit. On more, parallel MUMPS
  // schedules its work dynamically: a repeat agrees to round-off.
  ASSERT_EQ(run(fe(1, c.args + " -o " + c.out("again1.h5"))).code, 0);
  EXPECT_EQ(mumodel_test::slurp(c.out("again1.forces.csv")), mumodel_test::slurp(c.out("np1.forces.csv")));
  ASSERT_EQ(run(fe(3, c.args + " -o " + c.out("again3.h5"))).code, 0);
  const Difference d = difference(mechanics::read_result(c.out("again3.h5")).history,
                                  mechanics::read_result(c.out("np3.h5")).history);
  EXPECT_LT(d.force, 1e-11);
  EXPECT_LT(d.u, 1e-11);
  const json info = ArtefactReader(c.out("np2.h5"), mechanics::kResultFormat, mechanics::kResultVersion)
                        .parameters()["run"];
  EXPECT_EQ(info.value("pc", ""), "cholesky") << info.dump();
  EXPECT_EQ(info.value("factor_package", ""), "mumps") << info.dump();
}

// Plane-strain Cook's membrane, tet4 in F-bar patches of about 8 cells (K/mu 2500): patches cross
// no partition boundary, so the result does not depend on the rank count.
TEST(MpiFeSolve, CooksMembraneTet4PatchesMatchSerial) {
  REQUIRE_MPI();
  const Case c =
      cook_case(R"({"time": {"grid": "uniform", "dt": 0.5, "t_end": 1}, "newton": {"krylov_forcing": 0}})");
  expect_ranks_match_serial(c, 1e-9);
  const double load = 1200.0 * 16e-3 * 2e-3;  // the traction on the 16 x 2 mm right edge
  EXPECT_NEAR(last_force(mechanics::read_result(c.out("np3.h5")).history, "xmin")[1], -load, 1e-6 * load);
}

// Two motor units over the cuboid (unit 0 below mid-height, unit 1 above, both at once where
// x < 20 mm), each point's arc distance its x distance from the middle: every rank keeps its
// own cells' kappa points (KappaReader), in its local cell order, and the conduction delay reads
// the same arc distances there.
Kappa two_unit_kappa(const Mesh& mesh) {
  Kappa k = quadrature_kappa(mesh, 2);
  for (Eigen::Index e = 0; e < k.points.rows(); ++e) {
    const double x = k.points(e, 0), z = k.points(e, 2), arc = std::abs(x - 0.02);
    if (x < 0.02) {
      k.unit.insert(k.unit.end(), {0, 1});
      k.fraction.insert(k.fraction.end(), {0.3, 0.7});
      k.arc_distance.insert(k.arc_distance.end(), {arc, arc});
    } else {
      k.unit.push_back(z < 0.005 ? 0 : 1);
      k.fraction.push_back(1.0);
      k.arc_distance.push_back(arc);
    }
    k.count.push_back(1);
    k.offsets.push_back(static_cast<std::int64_t>(k.unit.size()));
  }
  return k;
}

TEST(MpiFeSolve, MotorUnitKappaWithConductionDelayMatchesSerial) {
  REQUIRE_MPI();
  const auto mesh = musculotendon_cuboid({8, 4, 4}).first;
  Case c;
  write_mesh(c.d / "mesh.h5", mesh, Provenance::current());
  write_kappa(c.d / "kappa.h5", two_unit_kappa(mesh), Provenance::current());
  // Unit 0 ramps to 0.8 over the run, unit 1 starts at t = 0.5 s.
  Activity act;
  act.kind = "constant";
  act.alpha.resize(5, 2);
  for (int i = 0; i <= 4; ++i) {
    act.time.push_back(i / 4.0);
    act.alpha(i, 0) = 0.2 * i;
    act.alpha(i, 1) = i < 2 ? 0.0 : 0.4 * (i - 2);
  }
  write_activity(c.d / "activity.h5", act, Provenance::current());
  // 0.05 m/s over arc distances up to 20 mm: delays up to 0.4 s, half the run.
  std::ofstream(c.d / "config.json") << R"({"time": {"grid": "activity"}, "output": {"every": 2},
    "activation": {"propagate": true, "conduction_velocity": 0.05},
    "newton": {"residual_rtol": 1e-9, "krylov_forcing": 0}})";
  const std::string inputs = "--mesh " + c.d / "mesh.h5" + " --activity " + c.d / "activity.h5" +
                             " --material " + kData + "material.default.json --bc " + kData +
                             "bar.isometric.bc.json -c " + c.d / "config.json" + " -q";
  c.args = inputs + " --kappa " + c.d / "kappa.h5";
  expect_ranks_match_serial(c, 1e-9, {3});  // 3 uneven shares; 1 and 2 as the other cases
  // The activation is not the same everywhere: the recorded cell means differ between units.
  const auto res = mechanics::read_result(c.out("np3.h5")).history;
  const auto& alpha = res.snap_alpha.back();
  EXPECT_GT(*std::max_element(alpha.begin(), alpha.end()) - *std::min_element(alpha.begin(), alpha.end()),
            0.1);
  EXPECT_EQ(alpha, mechanics::read_result(c.out("serial.h5")).history.snap_alpha.back());

  // A kappa wrong in its last point only is refused by every rank alike (each checks the whole
  // file, whichever rank holds that point): exit 2, once, no result.
  Kappa bad = two_unit_kappa(mesh);
  bad.fraction.back() = 0.5;
  const Kappa good = two_unit_kappa(mesh);
  write_kappa(c.d / "bad.h5", good, Provenance::current());
  {
    H5::H5File f(c.d / "bad.h5", H5F_ACC_RDWR);
    f.openDataSet("fraction").write(bad.fraction.data(), H5::PredType::NATIVE_DOUBLE);
  }
  const auto r = run(fe(3, inputs + " --kappa " + c.d / "bad.h5" + " -o " + c.out("refused.h5")));
  EXPECT_EQ(r.code, 2) << r.err;
  size_t lines = 0;
  for (size_t p = r.err.find("fe-solve: error:"); p != std::string::npos;
       p = r.err.find("fe-solve: error:", p + 1))
    ++lines;
  EXPECT_EQ(lines, 1u) << r.err;
  EXPECT_NE(r.err.find("sums to"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(c.out("refused.h5")));
}

TEST(MpiFeSolve, PointActivationMatchesSerial) {
  REQUIRE_MPI();
  const auto mesh = musculotendon_cuboid({8, 4, 4}).first;
  Case c;
  write_mesh(c.d / "mesh.h5", mesh, Provenance::current());
  // A front running along x: alpha_m = 0.6 where x < (t / 1 s) * 0.02 m, 0 ahead of it.
  PointActivation pa;
  pa.rule = fe_quadrature_name();
  pa.points_per_cell = static_cast<std::int64_t>(fe_quadrature(mesh.cell_type).weight.size());
  pa.points = quadrature_points(mesh, true);
  pa.stimulation = "central";
  const auto np = static_cast<size_t>(pa.n_points());
  for (int i = 0; i <= 4; ++i) {
    pa.time.push_back(i / 4.0);
    for (size_t e = 0; e < np; ++e) pa.alpha.push_back(pa.points(e, 0) < 0.02 * i / 4.0 ? 0.6 : 0.0);
  }
  write_point_activation(c.d / "activation.h5", pa, Provenance::current());
  std::ofstream(c.d / "config.json") << kRamp;
  c.args = "--mesh " + c.d / "mesh.h5" + " --activation " + c.d / "activation.h5" + " --material " + kData +
           "material.default.json --bc " + kData + "bar.isometric.bc.json -c " + c.d / "config.json" + " -q";
  expect_ranks_match_serial(c, 1e-9, {3});  // 3 uneven shares, as the kappa case
  const auto alpha = mechanics::read_result(c.out("np3.h5")).history.snap_alpha.back();
  EXPECT_EQ(alpha, mechanics::read_result(c.out("serial.h5")).history.snap_alpha.back());
  EXPECT_GT(*std::max_element(alpha.begin(), alpha.end()), 0.5);
  EXPECT_LT(*std::min_element(alpha.begin(), alpha.end()), 0.1);
}

// GMRES + GAMG with the rigid-body near-null space converges to the direct solution, on one rank
// and two; the same bytes twice.
TEST(MpiFeSolve, IterativeGamgReachesTheDirectSolution) {
  REQUIRE_MPI();
  // Solves to rtol (krylov_forcing 0), as in kRamp: past alpha 0.8 a residual at Newton's tolerance
  // still allows errors above the 1e-7 compared here along the soft mode.
  const Case c = cuboid(5, R"({"time": {"grid": "activity"}, "output": {"every": 2},
    "newton": {"residual_rtol": 1e-9, "krylov_forcing": 0}, "parallel": {"solver": "iterative", "rtol": 1e-9}})");
  ASSERT_EQ(run(fe(0, c.args + " -o " + c.out("serial.h5"))).code, 0);
  const auto serial = mechanics::read_result(c.out("serial.h5")).history;
  // One rank: fe-solve-mpi too (iterative), its result written collectively by that one rank.
  for (int np : {1, 2}) {
    auto r = run(fe(np, c.args + " -o " + c.out("gamg.h5")));
    ASSERT_EQ(r.code, 0) << "np " << np << ": " << r.err;
    const Difference d = difference(mechanics::read_result(c.out("gamg.h5")).history, serial);
    EXPECT_LT(d.force, 1e-7) << "np " << np;
    EXPECT_LT(d.u, 1e-7) << "np " << np;
    EXPECT_EQ(layout(c.out("gamg.h5")), layout(c.out("serial.h5"))) << "np " << np;
  }
  // GAMG's sums have a fixed order: a repeat writes the same bytes, collective writes included.
  const std::string first = mumodel_test::slurp(c.out("gamg.h5"));
  ASSERT_EQ(run(fe(2, c.args + " -o " + c.out("gamg.h5"))).code, 0);
  EXPECT_TRUE(mumodel_test::slurp(c.out("gamg.h5")) == first)
      << "two np 2 iterative runs wrote different bytes";
  const json info = ArtefactReader(c.out("gamg.h5"), mechanics::kResultFormat, mechanics::kResultVersion)
                        .parameters()["run"];
  EXPECT_EQ(info.value("pc", ""), "gamg") << info.dump();
}

// A rank killed mid-run ends the run with exit 1 and no result. The checkpoint (global numbering) resumes on
// three ranks to the uninterrupted two-rank result. 30 steps: the first checkpoint (step 3) leaves 27 steps
// for the kill to land in, seconds even in the optimised build.
TEST(MpiFeSolve, KilledRankEndsTheRunAndItResumesOnAnotherRankCount) {
  REQUIRE_MPI();
  const Case c = cuboid(30, kCheckpoint);
  ASSERT_EQ(run(fe(2, c.args + " -o " + c.out("ref.h5"))).code, 0);
  auto args = mpirun_args(2, bin("fe-solve"));
  std::istringstream words(c.args);
  for (std::string w; words >> w;) args.push_back(w);
  args.push_back("-o");
  args.push_back(c.out("cut.h5"));
  const pid_t pid = mumodel_test::spawn(args);
  ASSERT_TRUE(mumodel_test::wait_for_file(pid, c.out("cut.checkpoint.h5"))) << "no checkpoint appeared";
  // The ranks are fe-solve-mpi processes, each the child of an fe-solve (its supervisor) that
  // this mpirun started (env execs mpirun in place: the same pid); kill the last one started.
  struct Proc {
    std::string comm, state;
    long ppid = 0;
  };
  auto proc = [](pid_t p) {
    Proc r;
    std::string pid_s;
    std::ifstream("/proc/" + std::to_string(p) + "/stat") >> pid_s >> r.comm >> r.state >> r.ppid;
    return r;
  };
  std::vector<pid_t> ranks;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const pid_t p = static_cast<pid_t>(std::atol(e.path().filename().c_str()));
    const Proc r = p > 0 ? proc(p) : Proc{};
    if (r.comm == "(fe-solve-mpi)" && r.ppid > 0 && proc(static_cast<pid_t>(r.ppid)).ppid == pid)
      ranks.push_back(p);
  }
  ASSERT_EQ(ranks.size(), 2u) << "the two ranks not found";
  kill(*std::max_element(ranks.begin(), ranks.end()), SIGKILL);
  EXPECT_EQ(mumodel_test::wait_exit(pid), 1);
  // No rank outlives the run (the survivor is not left waiting for the dead one).
  auto running = [&](pid_t p) {
    const Proc r = proc(p);
    return r.comm == "(fe-solve-mpi)" && r.state != "Z";
  };
  for (pid_t p : ranks) {
    for (int i = 0; i < 100 && running(p); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_FALSE(running(p)) << "rank " << p << " still running";
  }
  EXPECT_FALSE(exists(c.out("cut.h5")));
  ASSERT_TRUE(exists(c.out("cut.checkpoint.h5")));
  auto r = run(fe(3, c.args + " -o " + c.out("cut.h5") + " --resume"));
  ASSERT_EQ(r.code, 0) << r.err;
  const Difference d = difference(mechanics::read_result(c.out("cut.h5")).history,
                                  mechanics::read_result(c.out("ref.h5")).history);
  EXPECT_LT(d.force, 1e-9);
  EXPECT_LT(d.u, 1e-9);
  EXPECT_FALSE(exists(c.out("cut.checkpoint.h5")));
}

TEST(MpiFeSolve, BadInputIsRefusedOnceBeforeAnyWork) {
  REQUIRE_MPI();
  Case c = cuboid(4, kRamp);
  auto r = run(fe(2, c.args + " --bc " + kData + "bar.missing-set.bc.json -o " + c.out("r.h5")));
  EXPECT_EQ(r.code, 2) << r.err;
  size_t lines = 0;
  for (size_t p = r.err.find("fe-solve: error:"); p != std::string::npos;
       p = r.err.find("fe-solve: error:", p + 1))
    ++lines;
  EXPECT_EQ(lines, 1u) << r.err;
  EXPECT_FALSE(exists(c.out("r.h5")));
  // PETSc options PETSc does not know: refused as input, naming the key, once.
  const Case p =
      cuboid(4, R"({"time": {"grid": "activity"}, "parallel": {"petsc_options": "-ksp_type nosuch"}})");
  r = run(fe(2, p.args + " -o " + p.out("p.h5")));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("parallel.petsc_options"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("PETSC ERROR"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(p.out("p.h5")));
  // More ranks than volume patches (one cell).
  write_mesh(c.d / "one.h5", box(CellType::hex8, Vec3(0.04, 0.01, 0.01), {1, 1, 1}), Provenance::current());
  std::ofstream(c.d / "uniform.json") << R"({"time": {"grid": "uniform", "dt": 1, "t_end": 1}})";
  r = run(fe(2, "--mesh " + c.d / "one.h5" + " --bc " + kData + "bar.isometric.bc.json -c " +
                    c.d / "uniform.json" + " -q -o " + c.out("one-r.h5")));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("fewer than the 2 ranks"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(c.out("one-r.h5")));
}

// On one rank the direct path stays in the one-process tool; the iterative one, or more ranks,
// need the MPI build.
TEST(MpiHandover, OneRankStaysInProcessUnlessIterative) {
  TempDir d{"fe-handover"};
  std::ofstream(d / "direct.json") << R"({"parallel": {"solver": "direct"}})";
  std::ofstream(d / "iterative.json") << R"({"parallel": {"solver": "iterative"}})";
  const std::string direct = d / "direct.json", iterative = d / "iterative.json";
  char tool[] = "fe-solve", c[] = "-c", long_c[] = "--config";
  std::vector<char> dp(direct.begin(), direct.end()), ip(iterative.begin(), iterative.end());
  dp.push_back(0), ip.push_back(0);
  char* with_direct[] = {tool, c, dp.data()};
  char* with_iterative[] = {tool, long_c, ip.data()};
  char* without[] = {tool};
  const char* saved = std::getenv("OMPI_COMM_WORLD_SIZE");
  const std::string keep = saved ? saved : "";
  unsetenv("OMPI_COMM_WORLD_SIZE");
  if (!std::getenv("PMI_SIZE") && !std::getenv("PMIX_SIZE") && !std::getenv("PMIX_RANK")) {
    EXPECT_EQ(mechanics::launched_ranks(), 0);
    EXPECT_FALSE(mechanics::needs_mpi_build(3, with_iterative));
  }
  setenv("OMPI_COMM_WORLD_SIZE", "1", 1);
  EXPECT_EQ(mechanics::launched_ranks(), 1);
  EXPECT_FALSE(mechanics::needs_mpi_build(1, without));
  EXPECT_FALSE(mechanics::needs_mpi_build(3, with_direct));
  EXPECT_TRUE(mechanics::needs_mpi_build(3, with_iterative));
  // The joined forms the tool's parser takes as well: -cFILE and --config=FILE.
  for (const std::string joined : {"-c" + iterative, "--config=" + iterative}) {
    std::vector<char> j(joined.begin(), joined.end());
    j.push_back(0);
    char* with_joined[] = {tool, j.data()};
    EXPECT_TRUE(mechanics::needs_mpi_build(2, with_joined)) << joined;
  }
  setenv("OMPI_COMM_WORLD_SIZE", "3", 1);
  EXPECT_TRUE(mechanics::needs_mpi_build(3, with_direct));
  if (saved)
    setenv("OMPI_COMM_WORLD_SIZE", keep.c_str(), 1);
  else
    unsetenv("OMPI_COMM_WORLD_SIZE");
}

// The supervisor passes an exit status through, turns death by a signal into 1 (mpirun would
// say 137 for SIGKILL), and gives 2 when the build cannot be started.
TEST(MpiHandover, SupervisorMapsASignalToExitOne) {
  auto status = [](const std::string& exe, std::vector<std::string> words) {
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    return mechanics::run_supervised(exe, argv.data(), "fe-solve");
  };
  EXPECT_EQ(status("/bin/sh", {"sh", "-c", "exit 0"}), 0);
  EXPECT_EQ(status("/bin/sh", {"sh", "-c", "exit 2"}), 2);
  EXPECT_EQ(status("/bin/sh", {"sh", "-c", "kill -KILL $$"}), 1);
  EXPECT_EQ(status("/bin/sh", {"sh", "-c", "kill -TERM $$"}), 1);
  EXPECT_EQ(status("/nonexistent/fe-solve-mpi", {"fe-solve-mpi"}), 2);
}
