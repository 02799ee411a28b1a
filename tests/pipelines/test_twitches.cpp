// SPDX-License-Identifier: GPL-3.0-or-later
// pipelines/twitches: the pool's twitch table and figure; unit 50's twitch force is 35 times
// unit 1's at Eq. 9's sizes with the calibrated amplitudes and about 16 times with uniform ones.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_tool.hpp"

TEST(TwitchesPipeline, TableAndFigure) {
  mumodel_test::TempDir dir("twitches");
  const std::string pipe = std::string(MUMODEL_SOURCE) + "/pipelines/twitches";
  const auto r = mumodel_test::run("make --no-print-directory -C " + pipe + " all OUT=" + (dir / "out") +
                                   " BIN=" + MUMODEL_BIN);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out/twitches.png"));
  std::ifstream in(dir / "out/summary.txt");
  std::string line;
  bool found = false;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    int unit = 0;
    double ttp_c, half_c, alpha_c, force_c, ttp_u, half_u, alpha_u, force_u;
    if (!(row >> unit >> ttp_c >> half_c >> alpha_c >> force_c >> ttp_u >> half_u >> alpha_u >> force_u))
      continue;
    if (unit == 1) {
      EXPECT_NEAR(ttp_c, 123.0, 1.0);
      EXPECT_NEAR(ttp_u, 123.0, 1.0);
    }
    if (unit != 50) continue;
    found = true;
    EXPECT_NEAR(ttp_c, 41.0, 1.0);  // 0.5 ms samples
    EXPECT_NEAR(force_c, 35.0, 0.1);
    EXPECT_NEAR(force_u, 16.2, 0.1);
  }
  EXPECT_TRUE(found) << r.out;
}
