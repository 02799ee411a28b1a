// SPDX-License-Identifier: GPL-3.0-or-later
// Two muscles of two heads each on one bone, through the real tools: one horizontal seed plane
// per muscle over both its heads (fibre-track cell_sets, mid_height), the anchor in a named head
// (innervate), the territory per head (metrics), one kappa from both muscles (homogenise --part)
// and one fe-solve run in which the bone (material bone, no motor unit) stays passive.
#include <gtest/gtest.h>

#include <fstream>

#include "mumodel/activity.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/kappa.hpp"
#include "mumodel/mechanics/result.hpp"
#include "mumodel/scaffolds.hpp"
#include "run_tool.hpp"

using namespace mumodel;
using mumodel_test::bin;
using mumodel_test::run;
using mumodel_test::TempDir;

namespace {

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// 30 x 10 x 20 mm in 6 x 4 x 5 hex8 cells: the left muscle x < 10 mm, the bone 10-20 mm, the
// right muscle x > 20 mm; each muscle's superficial head y < 5 mm, deep head y > 5 mm, fibres
// 30 deg from z in the y-z plane (they stay in their muscle).
struct TwoMuscles {
  TempDir d{"two-muscles"};
  std::string p(const std::string& name) const { return d / name; }
  TwoMuscles() {
    write_text(p("mesh.json"), R"({"size": [0.03, 0.01, 0.02], "cells": [6, 4, 5], "regions": [
      {"name": "left_sup", "max": [0.01, 0.005, 1], "fibre_direction": [0, 0.5, 0.8660254037844386]},
      {"name": "left_deep", "min": [-1, 0.005, -1], "max": [0.01, 1, 1], "fibre_direction": [0, 0.5, 0.8660254037844386]},
      {"name": "bone", "min": [0.01, -1, -1], "max": [0.02, 1, 1]},
      {"name": "right_sup", "min": [0.02, -1, -1], "max": [1, 0.005, 1], "fibre_direction": [0, -0.5, 0.8660254037844386]},
      {"name": "right_deep", "min": [0.02, 0.005, -1], "fibre_direction": [0, -0.5, 0.8660254037844386]}]})");
    for (const char* side : {"left", "right"}) {
      const std::string s = side;
      write_text(p("track-" + s + ".json"), R"({"spacing": 0.0015, "planes": [{"cell_sets": [")" + s +
                                                R"(_sup", ")" + s +
                                                R"(_deep"], "axis": [0, 0, 1], "centre": "mid_height"}]})");
      write_text(p("inn-" + s + ".json"),
                 R"({"ratios": [6, 12, 18], "R": 0.0016, "D": 0.001, "delta_R": 0.0006,
        "delta_D": 0.001, "anchor": {"cell_set": ")" +
                     s + R"(_deep", "toward": [)" + (s == "left" ? "-1" : "1") +
                     R"(, 0, 0], "offset": 0.0025}})");
    }
  }
};

}  // namespace

TEST(TwoMusclesTool, SectionSeedingAnchorTerritoryKappaAndSolve) {
  const TwoMuscles m;
  auto r = run(bin("mesh") + " box -c " + m.p("mesh.json") + " -q -o " + m.p("mesh.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const std::string side : {"left", "right"}) {
    r = run(bin("fibre-track") + " " + m.p("mesh.h5") + " -c " + m.p("track-" + side + ".json") + " -o " +
            m.p("sc-" + side + ".h5"));
    ASSERT_EQ(r.code, 0) << r.err;
    // The plane z = 10 mm (mid-height of 0-20 mm) through the muscle's centroid: x and y on a
    // 1.5 mm lattice from its centroid, 6 x 6 seeds, 18 per head.
    EXPECT_NE(r.err.find("18 in '" + side + "_sup', 18 in '" + side + "_deep'"), std::string::npos) << r.err;
    const Scaffolds sc = read_scaffolds(m.p("sc-" + side + ".h5"));
    ASSERT_EQ(sc.size(), 36);
    EXPECT_EQ(sc.seed_set_names, (std::vector<std::string>{side + "_sup", side + "_deep"}));
    for (std::int64_t k = 0; k < sc.size(); ++k) {
      EXPECT_NEAR(sc.seeds(k, 2), 0.01, 1e-15);
      EXPECT_EQ(sc.seed_set[k], sc.seeds(k, 1) > 0.005 ? 1 : 0);
    }
    r = run(bin("innervate") + " " + m.p("sc-" + side + ".h5") + " -c " + m.p("inn-" + side + ".json") +
            " -q -o " + m.p("inn-" + side + ".h5"));
    ASSERT_EQ(r.code, 0) << r.err;
    // The deep head's seeds centre on x = 5 (25) mm, y = 7.25 mm; 2.5 mm toward -x (+x): the
    // seed at x = 2.75 (27.25) mm, y = 7.25 mm.
    const Innervation inn = read_innervation(m.p("inn-" + side + ".h5"));
    const Vec3 expected(side == "left" ? 0.00275 : 0.02725, 0.00725, 0.01);
    EXPECT_LT((inn.anchor - expected).norm(), 1e-12) << inn.anchor.transpose();
    // metrics territory with unit 1 recruited: D = 1 mm holds only the anchor, and R (grown to
    // 2.2 mm) only seeds of the deep head: all 6 of its fibres there.
    r = run(bin("metrics") + " territory " + m.p("sc-" + side + ".h5") + " " + m.p("inn-" + side + ".h5") +
            " --active 1 -q -o " + m.p("territory-" + side + ".json"));
    ASSERT_EQ(r.code, 0) << r.err;
    const json t = json::parse(mumodel_test::slurp(m.p("territory-" + side + ".json")));
    const json& heads = t.at("seed_sets");
    EXPECT_EQ(heads.at(side + "_deep").at("fibres"), 18);
    EXPECT_EQ(heads.at(side + "_sup").at("fibres"), 18);
    EXPECT_EQ(heads.at(side + "_deep").at("active_fibres"), 6);
    EXPECT_EQ(heads.at(side + "_sup").at("active_fibres"), 0);
    EXPECT_EQ(heads.at(side + "_deep").at("active_units"), 1);
    EXPECT_GT(t.at("muni").at("mean").get<double>(), 0);
    EXPECT_TRUE(t.at("d_c").at("value_m").is_number());
  }
  write_text(m.p("homogenise.json"), R"({"fill_empty": true})");
  r = run(bin("homogenise") + " " + m.p("mesh.h5") + " --part left_sup,left_deep " + m.p("sc-left.h5") + " " +
          m.p("inn-left.h5") + " --part right_sup,right_deep " + m.p("sc-right.h5") + " " +
          m.p("inn-right.h5") + " -c " + m.p("homogenise.json") + " -o " + m.p("kappa.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("2 parts onto 960 evaluation points"), std::string::npos) << r.err;
  // Every unit i active at 0.5: alpha_m = 0.5 sum_i kappa_i, 0.5 in muscle, 0 in bone.
  Activity a;
  a.time = {0.0, 1.0};
  a.alpha = MatXd::Zero(2, 3);
  a.alpha.row(1).setConstant(0.5);
  write_activity(m.p("activity.h5"), a, Provenance::current());
  write_text(m.p("material.json"), R"({"materials": [{"sets": ["bone"], "law": "bone"},
    {"sets": ["left_sup", "left_deep", "right_sup", "right_deep"], "law": "muscle"}]})");
  write_text(
      m.p("bc.json"),
      R"({"fixed": [{"set": "zmin"}, {"set": "zmax"}], "reactions": [{"set": "zmin"}, {"set": "zmax"}]})");
  write_text(m.p("fe.json"), R"({"time": {"grid": "uniform", "dt": 1, "t_end": 1}, "output": {"every": 1}})");
  r = run(bin("fe-solve") + " --mesh " + m.p("mesh.h5") + " --kappa " + m.p("kappa.h5") + " --activity " +
          m.p("activity.h5") + " --material " + m.p("material.json") + " --bc " + m.p("bc.json") + " -c " +
          m.p("fe.json") + " -q -o " + m.p("result.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto res = mechanics::read_result(m.p("result.h5"));
  const auto& alpha = res.history.snap_alpha.back();
  ASSERT_EQ(alpha.size(), 120u);
  const Mesh mesh = read_mesh(m.p("mesh.h5"));
  for (const auto& [set, cells] : mesh.cell_sets)
    for (const auto c : cells)
      EXPECT_NEAR(alpha[c], set == "bone" ? 0.0 : 0.5, 1e-14) << set << " cell " << c;
  // The active muscles pull on their fixed ends: the two supports' reactions balance.
  const auto& f0 = res.history.force.at("zmin");
  const auto& f1 = res.history.force.at("zmax");
  const Vec3 F0(f0[3], f0[4], f0[5]), F1(f1[3], f1[4], f1[5]);
  EXPECT_GT(F0.norm(), 0);
  EXPECT_LT((F0 + F1).norm(), 1e-8 * F0.norm());
}
