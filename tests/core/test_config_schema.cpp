// SPDX-License-Identifier: GPL-3.0-or-later
// The parameter schema a config's reads declare: each key once with type, value, unit, allowed
// values and doc; enum choices; and the table and Markdown forms of --print-defaults.
#include <gtest/gtest.h>

#include <sstream>

#include "input_error_of.hpp"
#include "mumodel/config.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/print_defaults.hpp"

using namespace mumodel;

namespace {

enum class Shape { box, ball };
const std::vector<std::pair<std::string, Shape>> kShapes = {{"box", Shape::box}, {"ball", Shape::ball}};

// The reads of a small tool: one of each kind, a nested object and an array of objects.
void read_all(Config& c, bool part_sizes = false) {
  c.number("R", 0.5, Range::positive(), "m", "radius");
  c.integer("n", 4, 1, 10, "count");
  c.boolean("on", true, "switch");
  c.choice("shape", Shape::ball, kShapes, "the body");
  c.numbers("origin", {0.0, 0.0, 0.0}, 3, Range::any(), "m", "where");
  c.number_optional("t_end", Range::at_least(0), "s", "last time");
  Config s = c.child("solver");
  s.number("rtol", 1e-8, Range{0.0, 1.0, true, true}, "1", "tolerance | relative");
  for (Config e : c.children("parts")) {
    e.string("name", "", {}, "part name");
    if (part_sizes && e.has("size")) e.number("size", 1.0, Range::positive(), "m", "size of a part");
  }
}

const ParamSpec& spec(const std::vector<ParamSpec>& all, const std::string& key) {
  for (const auto& p : all)
    if (p.key == key) return p;
  throw std::runtime_error("no key " + key);
}

using mumodel_test::message_of;

}  // namespace

TEST(ConfigSchema, EveryReadDeclaresItsKeyOnce) {
  Config c = Config::empty();
  read_all(c);
  c.number("R", 0.5, Range::positive(), "m", "radius");  // read twice, declared once
  const auto all = c.schema();
  ASSERT_EQ(all.size(), 8u);
  EXPECT_EQ(all[0].key, "R");
  EXPECT_EQ(all[6].key, "solver.rtol");  // an object's keys where it was read
  EXPECT_EQ(all.back().key, "parts");
  const ParamSpec& r = spec(all, "R");
  EXPECT_EQ(r.type, "number");
  EXPECT_EQ(r.value, json(0.5));
  EXPECT_EQ(r.unit, "m");
  EXPECT_EQ(r.allowed, "> 0");
  EXPECT_EQ(r.doc, "radius");
  EXPECT_EQ(spec(all, "n").allowed, "[1, 10]");
  EXPECT_EQ(spec(all, "n").value, json(4));
  EXPECT_EQ(spec(all, "on").allowed, "true or false");
  EXPECT_EQ(spec(all, "shape").allowed, "\"box\", \"ball\"");
  EXPECT_EQ(spec(all, "shape").value, json("ball"));
  EXPECT_EQ(spec(all, "origin").allowed, "3 numbers, each any finite");
  EXPECT_TRUE(spec(all, "t_end").value.is_null());
  EXPECT_FALSE(spec(all, "t_end").required);
  EXPECT_EQ(spec(all, "solver.rtol").allowed, "(0, 1)");
  EXPECT_EQ(spec(all, "parts").type, "objects");
}

TEST(ConfigSchema, ValuesOfAFileAndTheKeysOfItsArrayElements) {
  Config c(json::parse(R"({"R": 2, "shape": "box", "parts": [{"name": "a"}, {"name": "b"}]})"), "f.json");
  read_all(c);
  c.finish();
  const auto all = c.schema();
  EXPECT_EQ(spec(all, "R").value, json(2.0));
  EXPECT_EQ(spec(all, "shape").value, json("box"));
  // The two elements share one declaration, with the first element's value.
  int names = 0;
  for (const auto& p : all) names += p.key == "parts[].name";
  EXPECT_EQ(names, 1);
  EXPECT_EQ(spec(all, "parts[].name").value, json("a"));
}

TEST(ConfigSchema, ChoiceGivesTheEnumAndRefusesOtherNames) {
  Config ok(json::parse(R"({"shape": "box"})"), "f.json");
  EXPECT_EQ(ok.choice("shape", Shape::ball, kShapes, "the body"), Shape::box);
  EXPECT_EQ(name_of(Shape::box, kShapes), "box");
  Config bad(json::parse(R"({"shape": "cone"})"), "f.json");
  const std::string m = message_of([&] { bad.choice("shape", Shape::ball, kShapes, "the body"); });
  EXPECT_EQ(m, "f.json: key 'shape': expected one of \"box\", \"ball\", found \"cone\"");
}

TEST(ConfigSchema, RequiredNumbersAreMarked) {
  Config c(json::parse(R"({"L": 1})"), "f.json");
  c.number_required("L", Range::positive(), "m", "length");
  EXPECT_TRUE(spec(c.schema(), "L").required);
}

TEST(PrintDefaults, TableShowsUnitAllowedAndDoc) {
  Config c = Config::empty();
  read_all(c);
  std::ostringstream os;
  print_defaults(os, c, DefaultsFormat::table);
  const std::string t = os.str();
  EXPECT_NE(t.find("R = 0.5 [m]  (> 0)\n    radius\n"), std::string::npos) << t;
  EXPECT_NE(t.find("t_end = (none) [s]  (>= 0)\n"), std::string::npos) << t;
  EXPECT_NE(t.find("n = 4  ([1, 10])\n    count\n"), std::string::npos) << t;
}

TEST(PrintDefaults, MarkdownIsOneRowPerKeyWithPipesEscaped) {
  Config c = Config::empty();
  read_all(c);
  std::ostringstream os;
  print_defaults(os, c, DefaultsFormat::markdown);
  const std::string t = os.str();
  EXPECT_EQ(t.rfind("| key | default | unit | allowed | meaning |\n|---|---|---|---|---|\n", 0), 0u) << t;
  EXPECT_NE(t.find("| `solver.rtol` | 1e-08 |  | (0, 1) | tolerance \\| relative |\n"), std::string::npos)
      << t;
  size_t rows = 0;
  for (char ch : t) rows += ch == '\n';
  EXPECT_EQ(rows, 2 + c.schema().size());
}

TEST(PrintDefaults, JsonOfSeveralFilesIsOneObjectByLabel) {
  Config a = Config::empty(), b = Config::empty();
  a.number("x", 1, Range::any(), "m", "x");
  b.boolean("y", false, "y");
  std::ostringstream os;
  print_defaults(os, {{"config", &a}, {"material", &b}}, DefaultsFormat::json);
  EXPECT_EQ(json::parse(os.str()), json::parse(R"({"config": {"x": 1.0}, "material": {"y": false}})"));
  std::ostringstream md;
  print_defaults(md, {{"config", &a}, {"material", &b}}, DefaultsFormat::markdown);
  EXPECT_NE(md.str().find("**material**\n\n| key |"), std::string::npos) << md.str();
}

namespace {

// A reader with keys read only when present: a boolean, an object and an element key, each
// declared as optional first (as the tools' readers do).
void read_with_optional(Config& c) {
  read_all(c, true);
  c.optional("repair", "boolean", "", "true or false", "repair the surface", true);
  if (c.has("repair")) c.boolean("repair", true, "repair the surface");
  c.optional("layout", "object", "", "", "a section read when present");
  c.optional("layout.axis", "numbers", "1", "3 numbers, each any finite", "its normal");
  if (c.has("layout")) c.child("layout").numbers_optional("axis", 3, Range::any(), "1", "its normal");
  c.optional("parts[].size", "number", "m", "> 0", "size of a part");
}

size_t rows_named(const std::vector<ParamSpec>& all, const std::string& key) {
  size_t n = 0;
  for (const auto& p : all) n += p.key == key;
  return n;
}

}  // namespace

TEST(ConfigSchema, OptionalKeysAreShownButNeverRecorded) {
  Config plain = Config::empty(), c = Config::empty();
  read_all(plain);
  read_with_optional(c);
  // The effective config (what --print-defaults prints as JSON and artefacts record) is the
  // same bytes as without the declarations.
  EXPECT_EQ(c.effective().dump(2), plain.effective().dump(2));
  const auto all = c.schema();
  EXPECT_EQ(all.size(), plain.schema().size() + 4);
  for (const std::string k : {"repair", "layout", "layout.axis", "parts[].size"}) {
    ASSERT_EQ(rows_named(all, k), 1u) << k;
    EXPECT_TRUE(spec(all, k).optional) << k;
    EXPECT_TRUE(spec(all, k).value.is_null()) << k;
  }
  EXPECT_EQ(spec(all, "parts[].size").unit, "m");
  std::ostringstream table, md;
  print_defaults(table, c, DefaultsFormat::table);
  print_defaults(md, c, DefaultsFormat::markdown);
  EXPECT_NE(
      table.str().find("\nrepair = (optional; absent: true)  (true or false)\n    repair the surface\n"),
      std::string::npos)
      << table.str();
  EXPECT_NE(table.str().find("\nparts[].size = (optional, no default) [m]  (> 0)\n    size of a part\n"),
            std::string::npos)
      << table.str();
  EXPECT_NE(md.str().find(
                "| `layout.axis` | (optional, no default) |  | 3 numbers, each any finite | its normal |\n"),
            std::string::npos)
      << md.str();
}

TEST(ConfigSchema, AReadReplacesItsOptionalDeclaration) {
  Config c(json::parse(R"({"repair": true, "layout": {"axis": [0, 0, 1]},
                           "parts": [{"name": "a", "size": 2}, {"name": "b"}]})"),
           "f.json");
  read_with_optional(c);
  c.finish();
  const auto all = c.schema();
  for (const std::string k : {"repair", "layout.axis", "parts[].size"}) {
    ASSERT_EQ(rows_named(all, k), 1u) << k;
    EXPECT_FALSE(spec(all, k).optional) << k;
  }
  EXPECT_EQ(rows_named(all, "layout"), 0u);  // an object read shows its keys, not itself
  EXPECT_EQ(spec(all, "repair").value, json(true));
  EXPECT_EQ(spec(all, "layout.axis").value, json::parse("[0.0, 0.0, 1.0]"));
  EXPECT_EQ(spec(all, "parts[].size").value, json(2.0));
  EXPECT_EQ(c.effective()["repair"], json(true));
}
