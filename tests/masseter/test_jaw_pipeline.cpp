// SPDX-License-Identifier: GPL-3.0-or-later
// The finite-element jaw of pipelines/masseter (jaw.mk, config/jaw) at reduced size: the mesh of
// both masseters, the mandible and the first molars from the committed BodyParts3D surfaces, one
// fibre potential per head, and one solve of both sides under a tetanic ramp. The whole jaw is in
// equilibrium (the molar, condyle and origin reactions sum to zero), each head's mean fibre
// follows its origin-insertion line, and a surface file missing from the data is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "mumodel/config.hpp"
#include "run_tool.hpp"

using namespace mumodel;

namespace {

const std::string kPipe = std::string(MUMODEL_SOURCE) + "/pipelines/masseter";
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
