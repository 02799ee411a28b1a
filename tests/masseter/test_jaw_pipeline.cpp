// SPDX-License-Identifier: GPL-3.0-or-later
// The finite-element jaw of pipelines/masseter (jaw.mk, config/jaw) at reduced size: the mesh of
// both masseters, the mandible and the first molars from the committed BodyParts3D surfaces, one
// fibre potential per head, and one solve of both sides under a tetanic ramp. The whole jaw is in
// equilibrium (the molar, condyle and origin reactions sum to zero), each head's mean fibre
// follows its origin-insertion line, a surface file missing from the data is refused, and the CEM
// comparison of cem.mk at test size matches its pins and its invariants.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "masseter_test.hpp"
#include "mumodel/activity.hpp"
#include "mumodel/config.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/kappa.hpp"
#include "mumodel/point_activation.hpp"
#include "mumodel/scaffolds.hpp"
#include "run_tool.hpp"

using namespace mumodel;

namespace {

using masseter_test::kPipe;
// 8 mm cells and a 1 mm surface error (the sanitizer build 10 and 1.5 mm): about 6,000 tets in
// seconds; config/jaw/mesh.json has 3 and 0.3 mm.
const double kSize = mumodel_test::kSanitized ? 0.010 : 0.008;
const double kFacetDistance = mumodel_test::kSanitized ? 0.0015 : 0.001;

std::string in_pipe(const std::string& cmd) { return "cd " + kPipe + " && " + cmd; }

json read_json(const std::string& path) {
  std::ifstream f(path);
  return json::parse(f);
}

// Mesh and fibres once for the tests of this file.
struct JawMesh {
  mumodel_test::TempDir dir{"jaw"};
  std::string mesh = dir / "mesh.h5";
  bool ok = false;
  std::string err;
  JawMesh() {
    json cfg = read_json(kPipe + "/config/jaw/mesh.json");
    cfg["size"] = kSize;
    cfg["facet_distance"] = kFacetDistance;
    std::ofstream(dir / "mesh.json") << cfg.dump();
    auto r = mumodel_test::run(in_pipe(mumodel_test::bin("mesh") + " from-surface --config " +
                                       (dir / "mesh.json") + " --seed 1 --quiet -o " + (dir / "surface.h5")));
    if (r.code != 0) {
      err = r.err;
      return;
    }
    r = mumodel_test::run(in_pipe(mumodel_test::bin("mesh") + " fibres --laplace " + (dir / "surface.h5") +
                                  " --config config/jaw/fibres.json --quiet -o " + mesh));
    ok = r.code == 0;
    err = r.err;
  }
};

JawMesh& jaw_mesh() {
  static JawMesh m;
  return m;
}

}  // namespace

// One step of the tetanic ramp (alpha 0.2 at 0.05 s), Newton tightened so that the supports' sum
// is set by the equilibrium, not by the residual tolerance.
TEST(JawPipeline, WholeJawInEquilibrium) {
  auto& m = jaw_mesh();
  ASSERT_TRUE(m.ok) << m.err;
  const auto& d = m.dir;
  auto r = mumodel_test::run(
      in_pipe(mumodel_test::bin("mu-activity") + " --config config/activity-small.json --quiet -o " +
              (d / "activity.h5") + " && " + mumodel_test::bin("mu-activity") + " constant --activity " +
              (d / "activity.h5") + " --tetanic --quiet -o " + (d / "max.h5")));
  ASSERT_EQ(r.code, 0) << r.err;
  json fe = read_json(kPipe + "/config/jaw/fe.json");
  fe["time"]["t_end"] = 0.05;
  fe["newton"]["residual_rtol"] = 1e-12;
  fe["newton"]["residual_atol"] = 1e-10;
  fe["output"]["csv"] = false;
  std::ofstream(d / "fe.json") << fe.dump();
  r = mumodel_test::run(in_pipe(mumodel_test::bin("fe-solve") + " --mesh " + m.mesh + " --activity " +
                                (d / "max.h5") +
                                " --material config/jaw/material.json --bc config/jaw/bc.json -c " +
                                (d / "fe.json") + " -q -o " + (d / "result.h5")));
  ASSERT_EQ(r.code, 0) << r.err;
  r = mumodel_test::run(mumodel_test::bin("metrics") + " bite --reactions " + (d / "result.h5") +
                        " --set right_occlusal --summary " + (d / "bite.json") + " -q -o " +
                        (d / "bite.csv"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json pk = read_json(d / "bite.json")["peak"];
  std::printf("[ jaw      ] %s\n", pk.dump().c_str());
  // Every support is a reaction set: the molar, both condyles and the four origins.
  EXPECT_EQ(pk["reactions_at_peak_N"].size(), 7u);
  double sum[3] = {0, 0, 0}, largest = 0;
  for (const auto& [name, f] : pk["reactions_at_peak_N"].items()) {
    double n2 = 0;
    for (int i = 0; i < 3; ++i) {
      sum[i] += f[i].get<double>();
      n2 += f[i].get<double>() * f[i].get<double>();
    }
    largest = std::max(largest, std::sqrt(n2));
  }
  EXPECT_GT(largest, 1.0);  // the muscles pull: a load, not a trivial zero
  for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(sum[i]), 1e-8 * largest) << "component " << i;
  // The bite presses the food upwards (the molar's reaction on the mandible points down).
  EXPECT_GT(pk["F_CC_N"].get<double>(), 0);
  EXPECT_EQ(pk["time_s"].get<double>(), 0.05);
}

// Each head's volume-weighted mean a0 against its line from insertion centroid to origin centroid
// (computed from the node sets alone, not from the potential), in the sagittal and frontal
// projections. The Laplace field of a sheet bends towards its attachment faces, so the two agree
// only to within 15 deg (at 3 mm: superficial 3 deg, deep 12 deg sagittal; pipelines/masseter/jaw.md).
TEST(JawPipeline, FibreAnglesFollowTheHeadsLines) {
  auto& m = jaw_mesh();
  ASSERT_TRUE(m.ok) << m.err;
  const auto r = mumodel_test::run(mumodel_test::bin("metrics") + " fibre-angles --mesh " + m.mesh +
                                   " --quiet -o " + (m.dir / "angles.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json heads = read_json(m.dir / "angles.json")["heads"];
  ASSERT_EQ(heads.size(), 4u);
  for (const auto& [name, h] : heads.items()) {
    std::printf("[ jaw      ] %s fibres %.1f/%.1f deg, line %.1f/%.1f deg\n", name.c_str(),
                h["fibres"]["sagittal_deg"].get<double>(), h["fibres"]["frontal_deg"].get<double>(),
                h["line"]["sagittal_deg"].get<double>(), h["line"]["frontal_deg"].get<double>());
    for (const char* k : {"sagittal_deg", "frontal_deg"})
      EXPECT_NEAR(h["fibres"][k].get<double>(), h["line"][k].get<double>(), 15.0) << name << " " << k;
  }
  // The lines against their independent measurement on the surfaces (jaw.md: deep 107-109 deg,
  // superficial 89-92 deg sagittal): the node sets differ (about 20 mesh nodes per origin at 8 mm
  // against every surface vertex within 1.5 mm), so within 10 deg.
  for (const char* h : {"left_deep", "right_deep"})
    EXPECT_NEAR(heads[h]["line"]["sagittal_deg"].get<double>(), 108, 10) << h;
  for (const char* h : {"left_superficial", "right_superficial"})
    EXPECT_NEAR(heads[h]["line"]["sagittal_deg"].get<double>(), 90.5, 10) << h;
}

TEST(JawPipeline, MissingSurfaceFileIsRefused) {
  mumodel_test::TempDir d("jaw-bad");
  json cfg = read_json(kPipe + "/config/jaw/mesh.json");
  cfg["surfaces"][1]["file"] = "data/FMA99999.stl";
  std::ofstream(d / "mesh.json") << cfg.dump();
  const auto r = mumodel_test::run(in_pipe(mumodel_test::bin("mesh") + " from-surface --config " +
                                           (d / "mesh.json") + " --quiet -o " + (d / "m.h5")));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_EQ(r.err.rfind("mesh: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("FMA99999.stl"), std::string::npos) << r.err;
  EXPECT_FALSE(mumodel_test::exists(d / "m.h5"));
}

namespace {
// time_s,force_N rows of a metrics force CSV.
std::vector<std::pair<double, double>> force_series(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::pair<double, double>> rows;
  while (std::getline(in, line)) {
    double t = 0, f = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf", &t, &f) == 2) rows.emplace_back(t, f);
  }
  return rows;
}

// The longest arc from an innervated scaffold's seed point (its innervation zone) to either end [m].
double longest_half_fibre(const std::string& scaffolds, const std::string& innervation) {
  const Scaffolds sc = read_scaffolds(scaffolds);
  const Innervation inv = read_innervation(innervation);
  double longest = 0;
  for (std::int64_t k = 0; k < sc.size(); ++k) {
    if (inv.unit[static_cast<size_t>(k)] < 0) continue;
    double before = 0, after = 0;
    const std::int64_t a = sc.offsets[k], b = sc.offsets[k + 1], s = a + sc.seed_index[k];
    for (std::int64_t p = a + 1; p < b; ++p)
      (p <= s ? before : after) += (sc.points.row(p) - sc.points.row(p - 1)).norm();
    longest = std::max({longest, before, after});
  }
  return longest;
}
}  // namespace

// The CEM comparison of cem.mk (pipelines/masseter/cem.md) at test size on the reduced jaw: both
// masseters, a scaffold every 2 mm of each section, 3 units of 3, 6 and 9 fibres per side at fixed
// rates, the fibres at dx 0.5 mm and dt 16 us (cem.json's other keys), fe-solve with cem-fe.json
// every 5 ms up to 50 ms (sanitizer build: 30 ms on its coarser mesh), the three runs through
// metrics force and pipelines/masseter/scripts/cem.py. Invariants, independent of the pins: the instantaneous
// fibres vote the single-cell activation at the scaffold points as homogenise does, so their alpha_m is sum_i
// kappa_i alpha_i of the pool run at every point and time, and their bite force the homogenised model's; the
// propagating case starts later, by at most the longest fibre half over the conduction speed. Pins (Release):
// pinned/jaw-cem-test.json.
TEST(JawPipeline, CemComparisonMatchesItsPinsAndInvariants) {
  auto& m = jaw_mesh();
  ASSERT_TRUE(m.ok) << m.err;
  mumodel_test::TempDir d("jaw-cem");
  const std::string cem = d / "cem";
  std::filesystem::create_directories(cem);
  const double t_end = mumodel_test::kSanitized ? 0.03 : 0.05;
  std::string parts;
  for (const std::string side : {"left", "right"}) {
    const json track = {{"spacing", 0.002},
                        {"planes",
                         {{{"cell_sets", {side + "_superficial", side + "_deep"}},
                           {"name", side},
                           {"axis", {0, 0, 1}},
                           {"centre", "mid_height"}}}}};
    std::ofstream(d / ("track-" + side + ".json")) << track.dump();
    std::ofstream(d / "innervate.json")
        << json{{"ratios", {3, 6, 9}}, {"R", 0.01}, {"D", 0.01}, {"anchor", "centre"}}.dump();
    const std::string sc = d / ("scaffolds-" + side + ".h5"), inn = d / ("innervation-" + side + ".h5");
    const auto r = mumodel_test::run(mumodel_test::bin("fibre-track") + " " + m.mesh + " --config " +
                                     (d / ("track-" + side + ".json")) + " -q -o " + sc + " && " +
                                     mumodel_test::bin("innervate") + " " + sc + " --config " +
                                     (d / "innervate.json") + " -q -o " + inn);
    ASSERT_EQ(r.code, 0) << r.err;
    parts += " --part " + side + "_superficial," + side + "_deep " + sc + " " + inn;
  }
  // The pipeline's configs, cut to the test's size.
  json act = read_json(kPipe + "/config/cem.json"), fe = read_json(kPipe + "/config/cem-fe.json");
  act.erase("doc");
  act["pool"] = {{"units", 3}};
  act["protocol"] = {
      {"kind", "fixed-rates"}, {"rates", {30, 25, 20}}, {"offset_step", 0.005}, {"duration", t_end}};
  act["fibres"]["dx"] = 5e-4;
  act["fibres"]["dt"] = 1.6e-5;
  std::ofstream(d / "fibres.json") << act.dump();
  act.erase("fibres");
  std::ofstream(d / "pool.json") << act.dump();
  fe["time"]["t_end"] = t_end;
  fe["time"]["stride"] = 2;
  std::ofstream(d / "fe.json") << fe.dump();
  std::ofstream(d / "homogenise.json") << read_json(kPipe + "/config/cem-homogenise.json").dump();
  const std::string B = MUMODEL_BIN, act_h5 = cem + "/activity.h5", kappa = cem + "/kappa.h5";
  auto r = mumodel_test::run(B + "/mu-activity --config " + (d / "pool.json") + " -q -o " + act_h5 + " && " +
                             B + "/homogenise " + m.mesh + parts + " --config " + (d / "homogenise.json") +
                             " -q -o " + kappa);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const std::string c : {"central", "instantaneous"}) {
    r = mumodel_test::run(B + "/mu-activity fibres --config " + (d / "fibres.json") + " --mesh " + m.mesh +
                          parts + " --stimulation " + c + " -o " + cem + "/activation-" + c + ".h5");
    ASSERT_EQ(r.code, 0) << r.err;
    std::ofstream(cem + "/activation-" + c + ".log")
        << r.err;  // the cost line cem.py reads, as cem.mk keeps it
  }
  const std::string solve =
      " --material config/jaw/material.json --bc config/jaw/bc.json --config " + (d / "fe.json") + " -q";
  for (const std::string run : {"homogenised", "cem-central", "cem-instantaneous"}) {
    const std::string in = run == "homogenised"
                               ? " --kappa " + kappa + " --activity " + act_h5
                               : " --activation " + cem + "/activation-" + run.substr(4) + ".h5";
    const std::string res = cem + "/result-" + run + ".h5";
    r = mumodel_test::run(in_pipe(B + "/fe-solve --mesh " + m.mesh + in + solve + " -o " + res + " && " + B +
                                  "/metrics force --result " + res + " --activity " + act_h5 +
                                  " --set right_occlusal --csv " + cem + "/force-" + run + ".csv -q -o " +
                                  cem + "/force-" + run + ".json"));
    ASSERT_EQ(r.code, 0) << run << ": " << r.err;
  }
  r = mumodel_test::run("python3 " + kPipe + "/scripts/cem.py summary " + cem +
                        " homogenised cem-central cem-instantaneous");
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = read_json(cem + "/summary.json");
  std::printf("[ jaw cem  ] %s\n", s.dump().c_str());

  // The instantaneous fibres carry the pool's single-cell activation (to its solver tolerance)
  // through kappa's own voting.
  const PointActivation inst = read_point_activation(cem + "/activation-instantaneous.h5");
  const Kappa k = read_kappa(kappa);
  const Activity pool = read_activity(act_h5);
  ASSERT_EQ(inst.time, pool.time);
  ASSERT_EQ(inst.n_points(), k.size());
  EXPECT_EQ(inst.count, k.count);
  const auto np = static_cast<size_t>(inst.n_points());
  double worst = 0;
  for (size_t t = 0; t < inst.time.size(); ++t)
    for (size_t e = 0; e < np; ++e) {
      double expected = 0;
      for (std::int64_t j = k.offsets[e]; j < k.offsets[e + 1]; ++j)
        expected += k.fraction[j] * pool.alpha(static_cast<Eigen::Index>(t), k.unit[j]);
      worst = std::max(worst, std::abs(inst.alpha[t * np + e] - expected));
    }
  EXPECT_LE(worst, 1e-5);
  // ... so the same bite force, to the Newton tolerance (1e-6 N) and that 1e-5 of activation.
  const auto hom = force_series(cem + "/force-homogenised.csv"),
             ins = force_series(cem + "/force-cem-instantaneous.csv");
  ASSERT_EQ(hom.size(), ins.size());
  const double peak = s["homogenised"]["peak_force_N"].get<double>();
  ASSERT_GT(peak, 1.0);
  for (size_t i = 0; i < hom.size(); ++i)
    EXPECT_NEAR(ins[i].second, hom[i].second, 1e-4 * peak) << hom[i].first;
  EXPECT_NEAR(s["cem_instantaneous_minus_homogenised_time_to_force_s"].get<double>(), 0.0, 1e-5);
  // Propagation delays the force, by no more than the longest way from a junction to a fibre's end.
  std::smatch speed;
  std::ifstream log(cem + "/activation-central.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(std::regex_search(text, speed, std::regex("conduction speed ([0-9.eE+-]+) m/s"))) << text;
  const double c = std::stod(speed[1]);
  const double longest = std::max(longest_half_fibre(d / "scaffolds-left.h5", d / "innervation-left.h5"),
                                  longest_half_fibre(d / "scaffolds-right.h5", d / "innervation-right.h5"));
  const double delay = s["cem_delay_of_time_to_force_s"].get<double>();
  EXPECT_GT(delay, 0.0);
  EXPECT_GT(s["cem_delay_of_emd_s"].get<double>(), 0.0);
  EXPECT_LT(delay, longest / c) << "longest fibre half " << longest << " m at " << c << " m/s";
  EXPECT_EQ(s["cem-central"]["cost"]["fibres"].get<int>(), 36);

  if (mumodel_test::kSanitized) return;  // the pins are of the Release size
  const json pin = read_json(kPipe + "/pinned/jaw-cem-test.json");
  for (const auto& [run, values] : pin["runs"].items())
    for (const auto& [q, ref] : values.items()) {
      const json& tol = pin["tolerances"][q];
      const double allowed =
          tol["abs"].get<double>() + tol["rel"].get<double>() * std::abs(ref.get<double>());
      EXPECT_NEAR(s[run][q].get<double>(), ref.get<double>(), allowed) << run << " " << q;
    }
}
