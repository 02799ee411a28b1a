// SPDX-License-Identifier: GPL-3.0-or-later
// pipelines/masseter at reduced size (SMALL=1): the study runs end to end and matches its pins,
// the table has a row per distribution, bite forces are finite and cranial; recruiting only one
// head's units turns the horizontal bite-force angle the way that head's fibres point; the
// study's scripts: the two bite-force angles, the behaviour over a run, the refused tables.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "masseter_test.hpp"
#include "mumodel/activity.hpp"
#include "mumodel/geometry/point_locator.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/mesh.hpp"
#include "mumodel/scaffolds.hpp"
#include "run_tool.hpp"

using namespace mumodel;

namespace {

using masseter_test::kPipe;

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

// The study's make at reduced size; the model named (the study's default is the jaw).
std::string make(const std::string& out, const std::string& extra, const std::string& model = "parametric") {
  return "make -s -C " + kPipe + " BIN=" + MUMODEL_BIN + " SMALL=1 OUT=" + out + " MODEL=" + model + " " +
         extra + " 2>&1";
}

// Peak bite force of a run: the bite.csv row with the largest magnitude.
std::map<std::string, double> peak(const std::string& bite_csv) {
  const auto rows = read_csv(bite_csv);
  std::map<std::string, double> best;
  for (size_t i = 1; i < rows.size(); ++i) {
    const double mag = std::stod(rows[i][4]);
    if (best.empty() || mag > best["magnitude"])
      best = {{"lr", std::stod(rows[i][1])},
              {"pa", std::stod(rows[i][2])},
              {"cc", std::stod(rows[i][3])},
              {"magnitude", mag},
              {"angle", std::stod(rows[i][5])}};
  }
  return best;
}

// The distributions a reduced study runs: all seven, or in the sanitizer build 1 and 6 only (a
// copy of the model's table, config/study.json or config/jaw/study.json, in dir); returns the make
// argument that selects that copy.
std::string study_of_this_build(const mumodel_test::TempDir& dir, std::vector<std::string>& dists,
                                const std::string& table = "config/study.json") {
  dists = {"1", "2", "3", "4", "5", "6", "7"};
  if (!mumodel_test::kSanitized) return "";
  std::ifstream in(kPipe + "/" + table);
  json study = json::parse(in), kept = json::array();
  for (const auto& d : study["distributions"])
    if (d["name"] == "1" || d["name"] == "6") kept.push_back(d);
  study["distributions"] = kept;
  std::ofstream(dir / "study.json") << study.dump(1);
  dists = {"1", "6"};
  return " STUDY=" + (dir / "study.json");
}

}  // namespace

// The reduced study end to end, against its pins (pinned/summary-small.json,
// pipelines/masseter/scripts/pin.py): a change that moves a bite force, an angle or a territory metric beyond
// its stated tolerance fails here. The sanitizer build runs distributions 1 and 6, the status quo and the
// maximal bite only, against the same pins.
TEST(MasseterPipeline, SmallStudyRunsEndToEndAndMatchesItsPins) {
  mumodel_test::TempDir dir("masseter-study");
  std::vector<std::string> dists;
  const std::string extra = study_of_this_build(dir, dists);
  const std::string out = dir / "out";
  const auto r = mumodel_test::run(make(out, "-j2 all report" + extra));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const auto rows = read_csv(out + "/summary.csv");
  ASSERT_EQ(rows.size(), dists.size() + 3);  // header, the distributions, const, max
  ASSERT_EQ(rows[0].size(), 23u);
  EXPECT_EQ(rows[0][0], "distribution");
  EXPECT_EQ(rows[0][6], "peak_force_N");
  EXPECT_EQ(rows[0][10], "F_CC_N");
  EXPECT_EQ(rows[0][14], "dc_m");
  EXPECT_EQ(rows[0][16], "superficial_share");
  EXPECT_EQ(rows[0][19], "vertical_plane_angle_deg");
  EXPECT_EQ(rows[0][22], "found");
  std::map<std::string, size_t> at;
  for (size_t i = 0; i < dists.size(); ++i) {
    EXPECT_EQ(rows[i + 1][0], dists[i]);
    at[dists[i]] = i + 1;
  }
  const size_t n = dists.size();
  EXPECT_EQ(rows[n + 1][0], "const");
  EXPECT_EQ(rows[n + 2][0], "max");
  const double f_max = std::stod(rows[n + 2][6]);
  for (size_t i = 1; i < rows.size(); ++i) {
    const double f = std::stod(rows[i][6]), cc = std::stod(rows[i][10]);
    EXPECT_TRUE(std::isfinite(f) && f > 0) << rows[i][0];
    EXPECT_GT(cc, 0.0) << "bite force of " << rows[i][0] << " is not cranial";
    EXPECT_GT(cc, 0.5 * f) << rows[i][0];
    // Every unit tetanic everywhere (alpha = 1) bites harder than any submaximal activity.
    if (i < n + 2) {
      EXPECT_GT(f_max, f) << rows[i][0];
    }
    const std::string found = rows[i][22];
    EXPECT_TRUE(found == "posterior" || found == "anterior" || found == "switching")
        << rows[i][0] << ": " << found;
  }
  // The distributions recruit different fibres: the overlap matrix is symmetric with a unit
  // diagonal, and the scattered distribution 6 (D = 300 mm) shares less than 80 % of its
  // recruited fibres with the confined distribution 1 and puts more of them in the superficial head.
  const auto ov = read_csv(out + "/overlap.csv");
  ASSERT_EQ(ov.size(), n + 1);
  for (size_t i = 1; i <= n; ++i) {
    ASSERT_EQ(ov[i].size(), n + 1);
    EXPECT_DOUBLE_EQ(std::stod(ov[i][i]), 1.0);
    for (size_t j = 1; j <= n; ++j) EXPECT_DOUBLE_EQ(std::stod(ov[i][j]), std::stod(ov[j][i]));
  }
  EXPECT_LT(std::stod(ov[at["1"]][at["6"]]), 0.8);
  EXPECT_GT(std::stod(rows[at["6"]][16]), std::stod(rows[at["1"]][16]));
  for (const char* d : {"1", "const"}) {
    const auto b = read_csv(out + "/" + d + "/bite.csv");
    ASSERT_GT(b.size(), 10u) << d;
    EXPECT_EQ(b[0].size(), 6u);
    EXPECT_EQ(b[0][0], "time_s");
  }
  for (const char* f : {"fig/bite-force.png", "fig/activation.png", "fig/territory-1.png",
                        "fig/territory-6.png", "report.md", "table2.md", "summary.json"})
    EXPECT_TRUE(mumodel_test::exists(out + "/" + f)) << f;
  // Nothing re-runs when nothing changed.
  const std::string q = "make -q -C " + kPipe + " BIN=" + MUMODEL_BIN + " SMALL=1 OUT=" + out +
                        " MODEL=parametric" + extra + " all report";
  const auto again = mumodel_test::run(q);
  EXPECT_EQ(again.code, 0) << "make -q says something is out of date: "
                           << mumodel_test::run("make -n" + q.substr(7)).out;

  // Against the pins.
  std::string runs;
  for (const auto& d : dists) runs += d + " ";
  runs += "const max";
  const std::string pin = kPipe + "/pinned/summary-small.json";
  const std::string check = "python3 " + kPipe + "/scripts/pin.py check " + pin + " ";
  const auto c = mumodel_test::run(check + out + "/summary.json --runs '" + runs + "'");
  EXPECT_EQ(c.code, 0) << c.out << c.err;

  // A bite force moved by 1 N or an angle by 1 deg beyond the pins fails the check.
  std::ifstream sin(out + "/summary.json");
  const json summary = json::parse(sin);
  for (const char* qty : {"magnitude_N", "F_PA_N", "horizontal_angle_deg", "vertical_plane_angle_deg"}) {
    json moved = summary;
    moved["runs"]["1"][qty] = moved["runs"]["1"][qty].get<double>() + 1.0;
    std::ofstream(dir / "moved.json") << moved.dump();
    const auto m = mumodel_test::run(check + (dir / "moved.json") + " --runs '" + runs + "'");
    EXPECT_EQ(m.code, 1) << qty << ": " << m.out << m.err;
    EXPECT_NE(m.out.find(std::string("run 1 ") + qty), std::string::npos) << m.out;
  }
}

// The surface EMG of the reduced jaw study against its pins (pinned/jaw-emg-small.csv, a copy of
// a reviewed run's emg.csv; update it on purpose by copying out/emg.csv): each run's RMS-map centre
// within 0.05 mm and its largest channel RMS within 1 %. And the study's answer: the runs recruited
// round the anchor move the centre posterior of the status quo's by more than 1 mm on both sides.
static void expect_emg_matches_its_pins(const std::string& emg_csv, const std::string& pins_csv) {
  const auto got = read_csv(emg_csv), pin = read_csv(pins_csv);
  ASSERT_GE(got.size(), 2u);
  ASSERT_EQ(got[0], pin[0]) << "emg.csv columns differ from the pins'";
  std::map<std::string, std::vector<std::string>> pinned;
  for (size_t i = 1; i < pin.size(); ++i) pinned[pin[i][0]] = pin[i];
  const std::vector<size_t> centre = {5, 6, 9, 10}, rms = {4, 8};  // right/left dy, dz; right/left RMS max
  double dy_const[2] = {0, 0}, dy_far[2] = {0, 0}, dc_far = -1;
  for (size_t i = 1; i < got.size(); ++i) {
    const auto& g = got[i];
    ASSERT_TRUE(pinned.count(g[0])) << "no pinned EMG for run " << g[0];
    const auto& p = pinned[g[0]];
    for (size_t k : centre) EXPECT_NEAR(std::stod(g[k]), std::stod(p[k]), 0.05) << g[0] << " " << got[0][k];
    for (size_t k : rms)
      EXPECT_NEAR(std::stod(g[k]), std::stod(p[k]), 0.01 * std::stod(p[k])) << g[0] << " " << got[0][k];
    const double dc = std::stod(g[1]);
    if (g[0] == "const") {
      dy_const[0] = std::stod(g[5]);
      dy_const[1] = std::stod(g[9]);
    } else if (dc > dc_far) {
      dc_far = dc;
      dy_far[0] = std::stod(g[5]);
      dy_far[1] = std::stod(g[9]);
    }
  }
  for (int side = 0; side < 2; ++side)
    EXPECT_GT(dy_far[side] - dy_const[side], 1.0) << (side ? "left" : "right");
}

// The reduced study on the finite-element jaw (MODEL=jaw: 8 mm mesh, one horizontal section per
// masseter, one kappa, one solve per run) against its own pins (pinned/jaw-summary-small.json);
// the sanitized build runs distributions 1 and 6, the status quo and the maximal bite.
TEST(MasseterPipeline, JawSmallStudyMatchesItsPins) {
  mumodel_test::TempDir dir("masseter-jaw");
  std::vector<std::string> dists;
  const std::string extra = study_of_this_build(dir, dists, "config/jaw/study.json");
  const std::string out = dir / "out";
  // The surface EMG (emg.mk) rides along: it needs the study's innervations, no solve. Its scripts
  // read HDF5 with h5py, which Debian's interpreter has.
  const std::string py = std::filesystem::exists("/usr/bin/python3") ? " PYTHON=/usr/bin/python3" : "";
  const auto r = mumodel_test::run(make(out, "-j2 all emg rigid" + extra + py, "jaw"));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const auto rows = read_csv(out + "/summary.csv");
  const size_t n = dists.size();
  ASSERT_EQ(rows.size(), n + 3);  // header, the distributions, const, max
  const double f_max = std::stod(rows[n + 2][6]);
  for (size_t i = 1; i < rows.size(); ++i) {
    const double f = std::stod(rows[i][6]), cc = std::stod(rows[i][10]);
    EXPECT_TRUE(std::isfinite(f) && f > 0) << rows[i][0];
    EXPECT_GT(cc, 0.5 * f) << "bite force of " << rows[i][0] << " is not mostly cranial";
    if (i < n + 2) {
      EXPECT_GT(f_max, f) << rows[i][0];
    }
  }
  // The confined distribution 1 and the scattered 6 recruit different fibres of the section.
  const auto ov = read_csv(out + "/overlap.csv");
  ASSERT_EQ(ov.size(), n + 1);
  const size_t six = std::find(dists.begin(), dists.end(), "6") - dists.begin() + 1;
  EXPECT_LT(std::stod(ov[1][six]), 0.8);
  // The jaw's table was chosen so that no two distributions recruit the same fibres (with D 60 and
  // 300 mm, both beyond the section, 2 and 7 had recruited identical sets): a symmetric matrix with a
  // unit diagonal, every other pair below 0.8.
  for (size_t a = 1; a <= n; ++a)
    for (size_t b = 1; b <= n; ++b) {
      const double o = std::stod(ov[a][b]);
      EXPECT_DOUBLE_EQ(o, std::stod(ov[b][a]));
      if (a == b) {
        EXPECT_DOUBLE_EQ(o, 1.0);
      } else {
        EXPECT_LT(o, 0.8) << dists[a - 1] << " and " << dists[b - 1] << " recruit nearly the same fibres";
      }
    }
  std::string runs;
  for (const auto& d : dists) runs += d + " ";
  runs += "const max";
  const auto c =
      mumodel_test::run("python3 " + kPipe + "/scripts/pin.py check " + kPipe +
                        "/pinned/jaw-summary-small.json " + out + "/summary.json --runs '" + runs + "'");
  EXPECT_EQ(c.code, 0) << c.out << c.err;
  expect_emg_matches_its_pins(out + "/emg.csv", kPipe + "/pinned/jaw-emg-small.csv");
  // The rigid-mandible alternative (make rigid) carries the same muscle loads as the jaw: its molar
  // and condyle supports together balance both masseters' pull, as the jaw's molar and condyle
  // reactions do (each is minus the sum of the origin reactions), at the same time step.
  auto load = [](const std::string& path) {
    std::ifstream in(path);
    return json::parse(in);
  };
  for (const auto& d : dists) {
    const json fe = load(out + "/" + d + "/bite.json")["peak"];
    const json rigid = load(out + "/" + d + "/bite-rigid.json")["peak"];
    ASSERT_NEAR(fe["time_s"].get<double>(), rigid["time_s"].get<double>(), 1e-9) << d;
    for (int c = 0; c < 3; ++c) {
      double a = 0, b = 0, scale = 0;
      for (const char* s : {"right_occlusal", "left_condyle", "right_condyle"})
        a += fe["reactions_at_peak_N"][s][c].get<double>();
      for (const char* s : {"right_molar", "left_condyle", "right_condyle"}) {
        b += rigid["reactions_at_peak_N"][s][c].get<double>();
        scale = std::max(scale, std::abs(rigid["reactions_at_peak_N"][s][c].get<double>()));
      }
      EXPECT_NEAR(a, b, 1e-6 * scale) << "distribution " << d << ", component " << c;
    }
  }
}

// The two angles as the method records them ("the angles made by the bite force vector with the
// horizontal and vertical planes"; pipelines/masseter/scripts/bite_direction.py), on vectors whose angles are
// known by hand: (1, 1, sqrt 2) has |F| = 2, its horizontal part points 45 deg left of anterior and it leans
// asin(1/2) = 30 deg out of the midsagittal plane; (-sqrt 3, -1, 0) points 120 deg to the right of anterior
// (posterior-right) at asin(-sqrt 3 / 2) = -60 deg.
TEST(MasseterStudy, BiteAnglesOfHandComputedVectors) {
  struct Case {
    double lr, pa, cc, horizontal, vertical;
  };
  const double r2 = std::sqrt(2.0), r3 = std::sqrt(3.0);
  for (const Case& k :
       {Case{0, 1, 0, 0, 0}, Case{1, 0, 0, -90, 90}, Case{-1, 0, 0, 90, -90}, Case{0, -1, 0, -180, 0},
        Case{0, 0, 5, 0, 0}, Case{1, 1, r2, -45, 30}, Case{-r3, -1, 0, 120, -60}, Case{2, -2, 0, -135, 45}}) {
    std::ostringstream cmd;
    cmd.precision(17);
    cmd << "python3 " << kPipe << "/scripts/bite_direction.py angles " << k.lr << " " << k.pa << " " << k.cc;
    const auto r = mumodel_test::run(cmd.str());
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream got(r.out);
    double h = 0, v = 0;
    got >> h >> v;
    EXPECT_NEAR(h, k.horizontal, 1e-9) << cmd.str();
    EXPECT_NEAR(v, k.vertical, 1e-9) << cmd.str();
  }
}

// The behaviour over a run from its bite.csv: the sign of F_PA over the samples with |F| at least
// the fraction of the peak; a sign change below that fraction does not count.
TEST(MasseterStudy, BehaviourFromTheSignOfTheAnteriorPart) {
  mumodel_test::TempDir dir("masseter-behaviour");
  const std::string head = "time_s,F_LR_N,F_PA_N,F_CC_N,magnitude_N,angle_deg\n";
  auto write = [&](const std::string& name, const std::vector<std::array<double, 3>>& f) {
    std::ofstream o(dir / name);
    o << head;
    for (size_t i = 0; i < f.size(); ++i)
      o << 0.1 * i << "," << f[i][0] << "," << f[i][1] << "," << f[i][2] << ","
        << std::sqrt(f[i][0] * f[i][0] + f[i][1] * f[i][1] + f[i][2] * f[i][2]) << ",0\n";
    return dir / name;
  };
  auto behaviour = [&](const std::string& csv) {
    auto r = mumodel_test::run("python3 " + kPipe + "/scripts/bite_direction.py behaviour 0.1 " + csv);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.out.substr(0, r.out.find('\n'));
  };
  // Posterior wherever loaded; the anterior sample at 0.5 N lies below 10 % of the 20 N peak.
  EXPECT_EQ(behaviour(write("p.csv", {{0, 0, 0}, {0, 0.3, 0.3}, {1, -1, 10}, {1, -2, 20}})), "posterior");
  EXPECT_EQ(behaviour(write("a.csv", {{0, 0, 0}, {1, 1, 10}, {1, 2, 20}, {0, 1, 5}})), "anterior");
  EXPECT_EQ(behaviour(write("s.csv", {{0, 0, 0}, {1, -1, 10}, {1, 2, 20}, {0, 1, 5}})), "switching");
  EXPECT_EQ(behaviour(write("n.csv", {{0, 0, 0}, {0, 0, 0}})), "none");
}

// A distribution table without the method's Table 1 keys (or without the predicted behaviour) is
// refused before anything runs: one line, exit status 2, nothing written.
TEST(MasseterStudy, RefusesATableWithoutTheMethodsKeys) {
  mumodel_test::TempDir dir("masseter-bad-table");
  std::ifstream in(kPipe + "/config/study.json");
  const json study = json::parse(in);
  struct Bad {
    const char* what;
    std::function<void(json&)> edit;
  };
  const std::vector<Bad> bad = {
      {"delta_R", [](json& s) { s["distributions"][2].erase("delta_R"); }},
      {"'D'", [](json& s) { s["distributions"][0]["D"] = -0.01; }},
      {"predicted", [](json& s) { s["distributions"][4].erase("predicted"); }},
      {"predicted", [](json& s) { s["distributions"][1]["predicted"] = "sideways"; }},
      {"anchor", [](json& s) { s["distributions"][0]["anchor"] = "nowhere"; }},
      {"min_force_fraction", [](json& s) { s.erase("behaviour"); }},
      {"distributions", [](json& s) { s["distributions"] = json::array(); }},
  };
  for (const auto& b : bad) {
    json s = study;
    b.edit(s);
    std::ofstream(dir / "bad.json") << s.dump(1);
    const auto direct =
        mumodel_test::run("python3 " + kPipe + "/scripts/configs.py list " + (dir / "bad.json"));
    EXPECT_EQ(direct.code, 2) << b.what;
    EXPECT_EQ(direct.err_lines(), 1) << direct.err;
    EXPECT_EQ(direct.err.rfind("configs.py: error: " + (dir / "bad.json") + ": ", 0), 0u) << direct.err;
    EXPECT_NE(direct.err.find(b.what), std::string::npos) << direct.err;
    const std::string out = dir / "out";
    const auto viamake = mumodel_test::run(make(out, "STUDY=" + (dir / "bad.json")));
    const std::string said = viamake.out + viamake.err;
    EXPECT_EQ(viamake.code, 2) << b.what << said;
    EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1) << said;
    EXPECT_NE(said.find(b.what), std::string::npos) << said;
    EXPECT_FALSE(mumodel_test::exists(out)) << "make wrote " << out << " for a refused table";
  }
}

// MODEL=jaw needs the anatomical model's jaw.mk; without it make says so and does nothing.
TEST(MasseterStudy, UnknownOrMissingModelIsRefused) {
  mumodel_test::TempDir dir("masseter-model");
  const std::string out = dir / "out";
  const auto r = mumodel_test::run(make(out, "", "cylinder"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE((r.out + r.err).find("expected parametric or jaw"), std::string::npos) << r.out << r.err;
  if (!mumodel_test::exists(kPipe + "/jaw.mk")) {
    const auto j = mumodel_test::run(make(out, "", "jaw"));
    EXPECT_EQ(j.code, 2);
    EXPECT_NE((j.out + j.err).find("jaw.mk"), std::string::npos) << j.out << j.err;
  }
  EXPECT_FALSE(mumodel_test::exists(out));
}

// Expectation from the geometry, before running: the crossed superficial head's fibres make 60 deg
// with the occlusal plane (anterio-cranial), the deep head's 90-110 deg (posterio-cranial). The
// superficial head pulls the mandible up and forward, the deep one up and back, so a bite driven
// only by superficial units has a larger anterior share F_PA / |F| than one driven only by deep
// units.
TEST(MasseterPipeline, OneHeadMovesTheAngleTheWayItsFibresPoint) {
  mumodel_test::TempDir dir("masseter-heads");
  std::ifstream in(kPipe + "/config/study.json");
  json study = json::parse(in);
  study["distributions"] = json::array({{{"name", "sup"},
                                         {"R", 0.002},
                                         {"delta_R", 0.0005},
                                         {"D", 0.002},
                                         {"delta_D", 0.0005},
                                         {"anchor", "superficial"},
                                         {"predicted", "anterior"}},
                                        {{"name", "deep"},
                                         {"R", 0.002},
                                         {"delta_R", 0.0005},
                                         {"D", 0.002},
                                         {"delta_D", 0.0005},
                                         {"anchor", "anterior_deep"},
                                         {"predicted", "posterior"}}});
  std::ofstream(dir / "study.json") << study.dump(2);
  // A weak drive recruits the smallest units only (about 15 of 50): few enough for one head.
  std::ofstream(dir / "activity.json")
      << R"({"output": {"time_step": 0.01}, "threads": 1, "protocol": {"drive": [[0, 0], [0.25, 0.12], [0.35, 0.12], [0.6, 0]]}})";
  const std::string out = (dir / "out");
  const auto r = mumodel_test::run(make(out, "-j2 STUDY=" + (dir / "study.json") +
                                                 " ACTIVITY=" + (dir / "activity.json") + " " + out +
                                                 "/sup/bite.csv " + out + "/deep/bite.csv"));
  ASSERT_EQ(r.code, 0) << r.out << r.err;

  // Check the premise: every recruited unit's scaffolds start in the anchored head (both sides).
  const Activity act = read_activity(out + "/activity.h5");
  std::set<int> recruited;
  for (int u = 0; u < act.alpha.cols(); ++u)
    if (act.alpha.col(u).maxCoeff() > 1e-3) recruited.insert(u);
  ASSERT_FALSE(recruited.empty());
  ASSERT_LT(recruited.size(), 30u);
  for (const char* side : {"left", "right"}) {
    const Mesh m = read_mesh(out + "/mesh-" + side + ".h5");
    const geometry::PointLocator loc(m);
    std::vector<char> superficial(m.n_cells(), 0);
    for (auto c : m.cell_sets.at("superficial")) superficial[c] = 1;
    const Scaffolds sc = read_scaffolds(out + "/scaffolds-" + side + ".h5");
    for (const char* d : {"sup", "deep"}) {
      const Innervation inn = read_innervation(out + "/" + d + "/innervation-" + side + ".h5");
      for (std::int64_t k = 0; k < sc.size(); ++k) {
        if (!recruited.count(inn.unit[k])) continue;
        const auto l = loc.locate(sc.seeds.row(k).transpose());
        ASSERT_TRUE(l.has_value());
        EXPECT_EQ(bool(superficial[l->cell]), std::string(d) == "sup")
            << side << " " << d << " scaffold " << k;
      }
    }
  }

  auto s = peak(out + "/sup/bite.csv"), dp = peak(out + "/deep/bite.csv");
  EXPECT_GT(s["cc"], 0);
  EXPECT_GT(dp["cc"], 0);
  EXPECT_GT(s["pa"] / s["magnitude"], dp["pa"] / dp["magnitude"]);
}
