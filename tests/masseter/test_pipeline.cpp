// SPDX-License-Identifier: GPL-3.0-or-later
// pipelines/masseter at reduced size (SMALL=1): the study runs end to end, the table has a row
// per distribution, bite forces are finite and cranial; recruiting only one head's units turns
// the horizontal bite-force angle the way that head's fibres point.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "mumodel/activity.hpp"
#include "mumodel/geometry/point_locator.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/mesh.hpp"
#include "mumodel/scaffolds.hpp"
#include "run_tool.hpp"

using namespace mumodel;

namespace {

const std::string kPipe = std::string(MUMODEL_SOURCE) + "/pipelines/masseter";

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

std::string make(const std::string& out, const std::string& extra) {
  return "make -s -C " + kPipe + " BIN=" + MUMODEL_BIN + " SMALL=1 OUT=" + out + " " + extra + " 2>&1";
}

// Peak bite force of a run: the bite.csv row with the largest magnitude.
std::map<std::string, double> peak(const std::string& bite_csv) {
  const auto rows = read_csv(bite_csv);
  std::map<std::string, double> best;
  for (size_t i = 1; i < rows.size(); ++i) {
    const double mag = std::stod(rows[i][4]);
    if (best.empty() || mag > best["magnitude"])
      best = {{"lr", std::stod(rows[i][1])}, {"pa", std::stod(rows[i][2])}, {"cc", std::stod(rows[i][3])},
              {"magnitude", mag}, {"angle", std::stod(rows[i][5])}};
  }
  return best;
}

}  // namespace

TEST(MasseterPipeline, SmallStudyRunsEndToEnd) {
  mumodel_test::TempDir dir("masseter-study");
  const auto r = mumodel_test::run(make(dir.path.string(), "-j2 all report"));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const auto rows = read_csv(dir / "summary.csv");
  ASSERT_EQ(rows.size(), 10u);  // header, 1..7, const, max
  ASSERT_EQ(rows[0].size(), 19u);
  EXPECT_EQ(rows[0][0], "distribution");
  EXPECT_EQ(rows[0][6], "peak_force_N");
  EXPECT_EQ(rows[0][10], "F_CC_N");
  EXPECT_EQ(rows[0][14], "dc_m");
  EXPECT_EQ(rows[0][16], "superficial_share");
  for (int i = 1; i <= 7; ++i) EXPECT_EQ(rows[i][0], std::to_string(i));
  EXPECT_EQ(rows[8][0], "const");
  EXPECT_EQ(rows[9][0], "max");
  const double f_max = std::stod(rows[9][6]);
  for (size_t i = 1; i < rows.size(); ++i) {
    const double f = std::stod(rows[i][6]), cc = std::stod(rows[i][10]);
    EXPECT_TRUE(std::isfinite(f) && f > 0) << rows[i][0];
    EXPECT_GT(cc, 0.0) << "bite force of " << rows[i][0] << " is not cranial";
    EXPECT_GT(cc, 0.5 * f) << rows[i][0];
    // Every unit tetanic everywhere (alpha = 1) bites harder than any submaximal activity.
    if (i < 9) {
      EXPECT_GT(f_max, f) << rows[i][0];
    }
  }
  // The distributions recruit different fibres: the overlap matrix is symmetric with a unit
  // diagonal, and the scattered distribution 6 (D = 300 mm) shares less than 80 % of its
  // recruited fibres with the confined distribution 1 and puts more of them in the superficial head.
  const auto ov = read_csv(dir / "overlap.csv");
  ASSERT_EQ(ov.size(), 8u);
  for (int i = 1; i <= 7; ++i) {
    ASSERT_EQ(ov[i].size(), 8u);
    EXPECT_DOUBLE_EQ(std::stod(ov[i][i]), 1.0);
    for (int j = 1; j <= 7; ++j) EXPECT_DOUBLE_EQ(std::stod(ov[i][j]), std::stod(ov[j][i]));
  }
  EXPECT_LT(std::stod(ov[1][6]), 0.8);
  EXPECT_GT(std::stod(rows[6][16]), std::stod(rows[1][16]));
  for (const char* d : {"1", "4", "const"}) {
    const auto b = read_csv(dir / (std::string(d) + "/bite.csv"));
    ASSERT_GT(b.size(), 10u) << d;
    EXPECT_EQ(b[0].size(), 6u);
    EXPECT_EQ(b[0][0], "time_s");
  }
  for (const char* f : {"fig/bite-force.png", "fig/activation.png", "fig/territory-1.png", "fig/territory-7.png", "report.md"})
    EXPECT_TRUE(mumodel_test::exists(dir / f)) << f;
  // Nothing re-runs when nothing changed.
  const auto again = mumodel_test::run("make -q -C " + kPipe + " BIN=" + MUMODEL_BIN + " SMALL=1 OUT=" + dir.path.string() + " all report");
  EXPECT_EQ(again.code, 0) << "make -q says something is out of date: "
                           << mumodel_test::run("make -n -C " + kPipe + " BIN=" + MUMODEL_BIN + " SMALL=1 OUT=" +
                                                dir.path.string() + " all report").out;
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
  study["distributions"] = json::array(
      {{{"name", "sup"}, {"R", 0.002}, {"delta_R", 0.0005}, {"D", 0.002}, {"delta_D", 0.0005}, {"anchor", "superficial"}},
       {{"name", "deep"}, {"R", 0.002}, {"delta_R", 0.0005}, {"D", 0.002}, {"delta_D", 0.0005}, {"anchor", "anterior_deep"}}});
  std::ofstream(dir / "study.json") << study.dump(2);
  // A weak drive recruits the smallest units only (about 15 of 50): few enough for one head.
  std::ofstream(dir / "activity.json")
      << R"({"output": {"time_step": 0.01}, "threads": 1, "protocol": {"drive": [[0, 0], [0.25, 0.12], [0.35, 0.12], [0.6, 0]]}})";
  const std::string out = (dir / "out");
  const auto r = mumodel_test::run(make(out, "-j2 STUDY=" + (dir / "study.json") + " ACTIVITY=" + (dir / "activity.json") + " " +
                                                 out + "/sup/bite.csv " + out + "/deep/bite.csv"));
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
        EXPECT_EQ(bool(superficial[l->cell]), std::string(d) == "sup") << side << " " << d << " scaffold " << k;
      }
    }
  }

  auto s = peak(out + "/sup/bite.csv"), dp = peak(out + "/deep/bite.csv");
  EXPECT_GT(s["cc"], 0);
  EXPECT_GT(dp["cc"], 0);
  EXPECT_GT(s["pa"] / s["magnitude"], dp["pa"] / dp["magnitude"]);
}
