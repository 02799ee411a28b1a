// SPDX-License-Identifier: GPL-3.0-or-later
// fe-solve as a newcomer runs it: outputs (result.h5, .pvd/.vtu read back by VTK's own reader,
// CSV), every refused input (exit 2, one line, nothing written), checkpoint and resume after
// SIGKILL, clean stop on SIGTERM.
#include <gtest/gtest.h>
#include <H5Cpp.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "mech_support.hpp"
#include "mumodel/activity.hpp"
#include "mumodel/artefact.hpp"
#include "mumodel/kappa.hpp"
#include "mumodel/mechanics/result.hpp"
#include "run_tool.hpp"

using namespace mech_test;
using mumodel_test::bin;
using mumodel_test::exists;
using mumodel_test::run;
using mumodel_test::TempDir;

namespace {

void write_bar(const std::string& path, std::array<std::int64_t, 3> n = {8, 2, 2}, double length = 0.04) {
  Mesh m = box(CellType::hex8, Vec3(length, 0.01, 0.01), n);
  write_mesh(path, m, Provenance::current());
}

void write_ramp(const std::string& path, int n) {
  Activity a = ramp_activity(n);
  write_activity(path, a, Provenance::current());
}

std::string fe(const std::string& args) { return bin("fe-solve") + " " + args; }

size_t count_files(const std::filesystem::path& dir) {
  size_t n = 0;
  for (auto& e : std::filesystem::recursive_directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

}  // namespace

TEST(FeSolveTool, IsometricBarWritesResultViewsAndCsv) {
  TempDir d("fe-iso");
  write_bar(d / "mesh.h5");
  write_ramp(d / "activity.h5", 10);
  auto r = run(fe("--mesh " + d / "mesh.h5" + " --activity " + d / "activity.h5" + " --material " + kData +
                  "material.default.json --bc " + kData + "bar.isometric.bc.json -c " + kData +
                  "config.ramp.json -o " + d / "result.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto res = mechanics::read_result(d / "result.h5");
  const auto& h = res.history;
  ASSERT_EQ(h.n_steps(), 11u);
  const Vec3 F = last_force(h, "xmax");
  EXPECT_NEAR(F[0], 3e5 * 1e-4, 0.01 * 30.0);  // S_max * area
  EXPECT_NEAR(last_force(h, "xmin")[0], -F[0], 1e-9 * 30.0);
  EXPECT_NEAR(h.mean_activation.back(), 1.0, 1e-12);
  EXPECT_EQ(h.snap_step.back(), 10);
  std::ifstream csv(d / "result.forces.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time_s,xmax_fx_N", 0), 0u) << header;

  // VTK's own XML reader opens the last .vtu named by the .pvd and finds the arrays.
  const std::string py =
      "import sys, vtk, xml.etree.ElementTree as E\n"
      "pvd = sys.argv[1]\n"
      "files = [d.get('file') for d in E.parse(pvd).getroot().iter('DataSet')]\n"
      "r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(pvd.rsplit('/', 1)[0] + '/' + files[-1]); r.Update()\n"
      "g = r.GetOutput()\n"
      "names = sorted([g.GetCellData().GetArrayName(i) for i in range(g.GetCellData().GetNumberOfArrays())])\n"
      "print(len(files), g.GetNumberOfCells(), g.GetPointData().GetArray('displacement').GetNumberOfComponents(),\n"
      "      ','.join(names), '%.6f' % g.GetCellData().GetArray('alpha_m').GetValue(0))\n";
  std::ofstream(d / "check.py") << py;
  // Debian's interpreter, where python3-paraview's VTK lives (a python3 earlier on PATH may lack it).
  const std::string py3 = exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  auto v = run(py3 + " " + d / "check.py" + " " + d / "result.pvd");
  ASSERT_EQ(v.code, 0) << v.err;
  EXPECT_EQ(v.out, "6 32 3 J,alpha_m,fibre_stretch,gamma 1.000000\n");
  // The steps lie in one content-named folder, the only entry of result.vtu/ (docs/artefacts.md).
  std::vector<std::filesystem::path> sets;
  for (const auto& e : std::filesystem::directory_iterator(d / "result.vtu")) sets.push_back(e.path());
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_EQ(count_files(sets[0]), 6u);
  EXPECT_TRUE(mumodel_test::temporaries_below(d.path.string()).empty());
}

// The factorisation's precision is a choice of the solver (newton.factor_precision): the result's
// parameters record the resolved one, single for the defaults, double for CHOLMOD, and both reach
// the same reaction.
TEST(FeSolveTool, FactorPrecisionIsRecordedInTheProvenance) {
  TempDir d("fe-precision");
  write_bar(d / "mesh.h5");
  write_ramp(d / "activity.h5", 4);
  std::ofstream(d / "cholmod.json") << R"({"newton": {"linear_solver": "cholmod"}})";
  std::ofstream(d / "default.json") << "{}";
  std::map<std::string, double> force;
  for (const auto& [config, expected] : {std::pair{"default", "single"}, std::pair{"cholmod", "double"}}) {
    const std::string out = d / (std::string(config) + ".h5");
    auto r = run(fe("--mesh " + d / "mesh.h5" + " --activity " + d / "activity.h5" + " --bc " + kData +
                    "bar.isometric.bc.json --quiet -c " + d / (std::string(config) + ".json") + " -o " + out));
    ASSERT_EQ(r.code, 0) << r.err;
    const json p = ArtefactReader(out, mechanics::kResultFormat, mechanics::kResultVersion).parameters();
    EXPECT_EQ(p.at("config").at("newton").at("factor_precision"), expected) << config;
    force[config] = last_force(mechanics::read_result(out).history, "xmax")[0];
  }
  EXPECT_NEAR(force["default"], force["cholmod"], 1e-7 * std::abs(force["cholmod"]));
}

TEST(FeSolveTool, PrintDefaultsAndHelp) {
  auto r = run(fe("--print-defaults"));
  ASSERT_EQ(r.code, 0);
  auto j = json::parse(r.out);
  EXPECT_EQ(j["material"]["S_max"], 3e5);
  EXPECT_EQ(j["config"]["activation"]["conduction_velocity"], 4.0);
  EXPECT_EQ(run(fe("--help")).code, 0);
}

struct BadCase {
  std::string name, args, message;
};

TEST(FeSolveTool, BadInputExitTwoOneLineNothingWritten) {
  TempDir d("fe-bad");
  write_bar(d / "mesh.h5");
  write_ramp(d / "activity.h5", 4);
  // A mesh with every cell inverted (x mirrored after writing).
  write_bar(d / "inverted.h5");
  {
    H5::H5File f(d / "inverted.h5", H5F_ACC_RDWR);
    H5::DataSet ds = f.openDataSet("nodes");
    Mesh m = box(CellType::hex8, Vec3(0.04, 0.01, 0.01), {8, 2, 2});
    for (std::int64_t a = 0; a < m.n_nodes(); ++a) m.nodes(a, 0) = -m.nodes(a, 0);
    ds.write(m.nodes.data(), H5::PredType::NATIVE_DOUBLE);
  }
  // kappa computed on another mesh with the same cell counts (a longer bar).
  {
    Mesh other = box(CellType::hex8, Vec3(0.05, 0.01, 0.01), {8, 2, 2});
    Kappa k;
    k.n_units = 1;
    k.rule = fe_quadrature_name();
    k.points = quadrature_points(other, true);
    k.points_per_cell = 8;
    for (Eigen::Index e = 0; e <= k.points.rows(); ++e) k.offsets.push_back(e);
    k.unit.assign(k.points.rows(), 0);
    k.fraction.assign(k.points.rows(), 1.0);
    k.count.assign(k.points.rows(), 1);
    write_kappa(d / "kappa-other.h5", k, Provenance::current());
    k.points = quadrature_points(box(CellType::hex8, Vec3(0.04, 0.01, 0.01), {8, 2, 2}), false);
    k.rule = "centroid";
    k.points_per_cell = 1;
    k.offsets.resize(k.points.rows() + 1);
    k.unit.resize(k.points.rows());
    k.fraction.resize(k.points.rows());
    k.count.resize(k.points.rows());
    write_kappa(d / "kappa-centroid.h5", k, Provenance::current());
  }
  const std::string good = " --activity " + d / "activity.h5" + " -c " + kData + "config.ramp.json";
  const std::string iso = " --bc " + kData + "bar.isometric.bc.json";
  const std::vector<BadCase> cases = {
      {"inverted cells", "--mesh " + d / "inverted.h5" + iso + good, "inverted.h5"},
      {"missing set", "--mesh " + d / "mesh.h5" + " --bc " + kData + "bar.missing-set.bc.json" + good,
       "left_end"},
      {"kappa from another mesh", "--mesh " + d / "mesh.h5" + iso + good + " --kappa " + d / "kappa-other.h5",
       "another mesh"},
      {"kappa at centroids", "--mesh " + d / "mesh.h5" + iso + good + " --kappa " + d / "kappa-centroid.h5",
       "centroid"},
      // A file cannot carry a non-finite value: NaN is no JSON literal, and 1e999 overflows a
      // double in the parser; both are refused as malformed JSON before any range check
      // (Material.RefusesNonFiniteValuesNamingTheKey reaches that check with a json built in code).
      {"NaN literal in the material",
       "--mesh " + d / "mesh.h5" + iso + good + " --material " + kData + "material.nan.json",
       "material.nan.json: malformed JSON: parse error"},
      {"material value overflowing a double",
       "--mesh " + d / "mesh.h5" + iso + good + " --material " + kData + "material.inf.json",
       "material.inf.json: malformed JSON: number overflow parsing '1e999'"},
      {"missing activity file", "--mesh " + d / "mesh.h5" + iso + " --activity " + d / "none.h5", "none.h5"},
      {"output folder missing", "--mesh " + d / "mesh.h5" + iso + good + " -o " + d / "no/such/result.h5",
       "no/such"},
  };
  const size_t before = count_files(d.path);
  for (const auto& c : cases) {
    std::string args = c.args;
    if (args.find(" -o ") == std::string::npos) args += " -o " + d / "result.h5";
    auto r = run(fe(args));
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_EQ(r.err_lines(), 1) << c.name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("fe-solve: error: ", 0), 0u) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(count_files(d.path), before) << c.name << " left a file behind";
  }
}

TEST(FeSolveTool, NoConvergenceExitsOneWithMessage) {
  TempDir d("fe-fail");
  write_bar(d / "mesh.h5");
  write_ramp(d / "activity.h5", 2);
  std::ofstream(d / "c.json") << R"({"newton": {"max_iterations": 1, "max_cutbacks": 1}})";
  auto r = run(fe("--mesh " + d / "mesh.h5" + " --activity " + d / "activity.h5" + " --bc " + kData +
                  "bar.stretch.bc.json -c " + d / "c.json" + " -q -o " + d / "result.h5"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("cut-backs"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(d / "result.h5"));
}

namespace {

void expect_same(const mechanics::History& a, const mechanics::History& b) {
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.residual_log, b.residual_log);
  EXPECT_EQ(a.force, b.force);
  EXPECT_EQ(a.moment, b.moment);
  EXPECT_EQ(a.snap_step, b.snap_step);
  EXPECT_EQ(a.snap_u, b.snap_u);
  EXPECT_EQ(a.snap_alpha, b.snap_alpha);
}

struct ResumeCase {
  TempDir d{"fe-resume"};
  std::string config = "config.checkpoint.json";
  std::vector<std::string> args(const std::string& out) {
    return {bin("fe-solve"), "--mesh", d / "mesh.h5", "--activity", d / "activity.h5", "--bc",
            kData + "bar.stretch.bc.json", "-c", kData + config, "-q", "-o", out};
  }
  explicit ResumeCase(const std::string& cfg = "config.checkpoint.json") : config(cfg) {
    write_bar(d / "mesh.h5", {8, 2, 2});
    write_ramp(d / "activity.h5", 60);
  }
};

}  // namespace

static void resume_after_sigkill_is_identical(const std::string& config) {
  ResumeCase c(config);
  std::filesystem::create_directories(c.d / "ref");
  std::filesystem::create_directories(c.d / "cut");
  auto ref_args = c.args(c.d / "ref/result.h5");
  std::string ref_cmd;
  for (auto& s : ref_args) ref_cmd += s + " ";
  ASSERT_EQ(run(ref_cmd).code, 0);
  const pid_t pid = mumodel_test::spawn(c.args(c.d / "cut/result.h5"));
  ASSERT_TRUE(mumodel_test::wait_for_file(pid, c.d / "cut/result.checkpoint.h5")) << "no checkpoint appeared";
  kill(pid, SIGKILL);
  ASSERT_EQ(mumodel_test::wait_exit(pid), 128 + SIGKILL) << "the run ended before the kill";
  EXPECT_FALSE(exists(c.d / "cut/result.h5"));
  auto resume = c.args(c.d / "cut/result.h5");
  resume.push_back("--resume");
  std::string cmd;
  for (auto& s : resume) cmd += s + " ";
  auto r = run(cmd);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same(mechanics::read_result(c.d / "ref/result.h5").history,
              mechanics::read_result(c.d / "cut/result.h5").history);
  EXPECT_FALSE(exists(c.d / "cut/result.checkpoint.h5"));
}

TEST(FeSolveTool, ResumeAfterSigkillIsIdenticalToUninterrupted) {
  resume_after_sigkill_is_identical("config.checkpoint.json");
}

// With a reused factorisation the checkpoint carries the state it was factorised at; without it
// the resumed run would take other GMRES iterates and differ in the last bits.
TEST(FeSolveTool, ResumeWithReusedFactorisationIsIdentical) {
  resume_after_sigkill_is_identical("config.checkpoint.reuse.json");
}

TEST(FeSolveTool, SigtermStopsCleanlyKeepingCheckpoint) {
  ResumeCase c;
  const pid_t pid = mumodel_test::spawn(c.args(c.d / "result.h5"));
  ASSERT_TRUE(mumodel_test::wait_for_file(pid, c.d / "result.checkpoint.h5"));
  kill(pid, SIGTERM);
  EXPECT_EQ(mumodel_test::wait_exit(pid), 1);
  EXPECT_TRUE(exists(c.d / "result.checkpoint.h5"));
  EXPECT_FALSE(exists(c.d / "result.h5"));
  for (const auto& t : mumodel_test::temporaries_below(c.d.path.string())) ADD_FAILURE() << "left behind: " << t;
  // A resume with other parameters is refused by name.
  std::ofstream(c.d / "other.json") << R"({"time": {"grid": "activity"}, "checkpoint": {"every": 4}})";
  auto a = c.args(c.d / "result.h5");
  a[8] = c.d / "other.json";
  std::string cmd;
  for (auto& s : a) cmd += s + " ";
  auto r = run(cmd + "--resume");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("checkpoint belongs to a run"), std::string::npos) << r.err;
}
