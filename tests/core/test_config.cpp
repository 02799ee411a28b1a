// SPDX-License-Identifier: GPL-3.0-or-later
// Strict configs: defaults, ranges, unknown keys and types give messages naming file and key.
#include <gtest/gtest.h>

#include <fstream>

#include "input_error_of.hpp"
#include "mumodel/cli.hpp"
#include "mumodel/config.hpp"
#include "mumodel/errors.hpp"
#include "run_tool.hpp"

using namespace mumodel;

using mumodel_test::message_of;

TEST(Config, DefaultsAreFilledInAndRecorded) {
  Config c = Config::empty("x.json");
  EXPECT_DOUBLE_EQ(c.number("R", 0.5, Range::positive(), "m", "radius"), 0.5);
  auto sub = c.child("solver");
  EXPECT_EQ(sub.integer("max_iterations", 20, 1, 100, "Newton iterations"), 20);
  c.finish();
  EXPECT_DOUBLE_EQ(c.effective()["R"].get<double>(), 0.5);
  EXPECT_EQ(c.effective()["solver"]["max_iterations"].get<int>(), 20);
}

TEST(Config, OutOfRangeNamesFileAndKey) {
  Config c(json::parse(R"({"a": {"R": -1}})"), "cfg.json");
  auto a = c.child("a");
  std::string m = message_of([&] { a.number("R", 1, Range::positive(), "m", "radius"); });
  EXPECT_NE(m.find("cfg.json"), std::string::npos) << m;
  EXPECT_NE(m.find("'a.R'"), std::string::npos) << m;
  EXPECT_NE(m.find("> 0"), std::string::npos) << m;
}

TEST(Config, UnknownKeyIsRefused) {
  Config c(json::parse(R"({"R": 1, "Rr": 2, "sub": {"x": 1}})"), "cfg.json");
  c.number("R", 1, Range::positive(), "m", "radius");
  c.child("sub");
  std::string m = message_of([&] { c.finish(); });
  EXPECT_NE(m.find("unknown key 'Rr'"), std::string::npos) << m;
  Config d(json::parse(R"({"sub": {"x": 1}})"), "cfg.json");
  d.child("sub");
  m = message_of([&] { d.finish(); });
  EXPECT_NE(m.find("unknown key 'sub.x'"), std::string::npos) << m;
}

TEST(Config, WrongTypesAndMissingRequired) {
  Config c(json::parse(R"({"n": 1.5, "s": 3, "b": "yes", "v": [1, 2]})"), "cfg.json");
  EXPECT_NE(message_of([&] { c.integer("n", 1, 0, 10, ""); }).find("integer"), std::string::npos);
  EXPECT_NE(message_of([&] { c.string("s", "a", {"a", "b"}, ""); }).find("one of"), std::string::npos);
  EXPECT_NE(message_of([&] { c.boolean("b", false, ""); }).find("true or false"), std::string::npos);
  EXPECT_NE(message_of([&] { c.numbers("v", {}, 3, Range::any(), "m", ""); }).find("3 numbers"),
            std::string::npos);
  EXPECT_NE(message_of([&] { c.number_required("missing", Range::any(), "m", "a length"); }).find("required"),
            std::string::npos);
}

TEST(Config, MalformedFileNamesFile) {
  mumodel_test::TempDir d("config");
  std::ofstream(d / "bad.json") << "{\"a\": 1,";
  std::string m = message_of([&] { Config::from_file(d / "bad.json"); });
  EXPECT_NE(m.find("bad.json: malformed JSON"), std::string::npos) << m;
  std::ofstream(d / "arr.json") << "[1, 2]";
  m = message_of([&] { Config::from_file(d / "arr.json"); });
  EXPECT_NE(m.find("expected a JSON object"), std::string::npos) << m;
  m = message_of([&] { Config::from_file(d / "none.json"); });
  EXPECT_NE(m.find("cannot open"), std::string::npos) << m;
}

TEST(Cli, PositiveFiniteRefusesNanZeroNegativeAndJunk) {
  CLI::Validator v = positive_finite();
  for (std::string bad : {"nan", "inf", "0", "-1", "1x", ""}) EXPECT_FALSE(v(bad).empty()) << bad;
  std::string good = "2.5e-3";
  EXPECT_TRUE(v(good).empty());
}
