// SPDX-License-Identifier: GPL-3.0-or-later
// Config's reads of keys of several forms, of arrays of number arrays, of names, and the
// declaration of keys an optional element must have.
#include <gtest/gtest.h>

#include <sstream>

#include "mumodel/config.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/print_defaults.hpp"

using namespace mumodel;

namespace {

const char* const kForms = "3 numbers, \"middle\" or {\"between\": [a, b]}";

// A reader of one key of three forms, as fibre-track reads `centre`.
std::string read_centre(Config& c) {
  switch (c.form("centre", kForms, "m", "where the plane passes")) {
    case Config::Form::absent:
      return "absent";
    case Config::Form::string:
      return c.string("centre", "middle", {"middle"}, "a rule");
    case Config::Form::object:
      return "between " + c.child("centre").strings_optional("between", "two names", "the sets")->at(1);
    default:
      return "point " + std::to_string(c.numbers_optional("centre", 3, Range::any(), "m", "a point")->at(2));
  }
}

std::string message(const json& j, void (*read)(Config&)) {
  Config c(j, "f.json");
  try {
    read(c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

ParamSpec row(const Config& c, const std::string& key) {
  for (const ParamSpec& p : c.schema())
    if (p.key == key) return p;
  ADD_FAILURE() << "no row " << key;
  return {};
}

}  // namespace

TEST(ConfigForms, EachFormIsReadWithItsReadAndTheKeyKeepsItsForms) {
  const std::vector<std::pair<json, std::string>> cases = {
      {json::object(), "absent"},
      {{{"centre", "middle"}}, "middle"},
      {{{"centre", {1, 2, 3.5}}}, "point 3.500000"},
      {{{"centre", {{"between", {"lower", "upper"}}}}}, "between upper"}};
  for (const auto& [j, want] : cases) {
    Config c(j, "f.json");
    EXPECT_EQ(read_centre(c), want) << j.dump();
    c.finish();
    const ParamSpec p = row(c, "centre");
    EXPECT_EQ(p.type, "forms");
    EXPECT_EQ(p.allowed, kForms);
    EXPECT_EQ(p.doc, "where the plane passes");
    EXPECT_EQ(p.unit, "m");
    // The recorded value is the file's, in every form.
    EXPECT_EQ(c.effective().value("centre", json()), j.value("centre", json())) << j.dump();
    EXPECT_EQ(p.value, j.value("centre", json())) << j.dump();
  }
  // A form's read refuses as it does alone.
  EXPECT_NE(message({{"centre", "top"}}, [](Config& c) { read_centre(c); })
                .find("key 'centre': expected one of \"middle\""),
            std::string::npos);
  EXPECT_NE(message({{"centre", {1, 2}}}, [](Config& c) { read_centre(c); })
                .find("key 'centre': expected an array of 3"),
            std::string::npos);
  EXPECT_NE(message({{"centre", true}}, [](Config& c) { read_centre(c); }).find("key 'centre'"),
            std::string::npos);
}

TEST(ConfigForms, NumberArraysFlattenEachEntryOfTheShape) {
  Config c(json{{"points", {{0, 1, 2}, {3, 4, 5}}},
                {"segments", {{{0, 0, 0}, {1, 1, 1}}}},
                {"lists", {{1.5}, json::array(), {2, 3}}}},
           "f.json");
  const auto pts = c.number_arrays("points", {3}, "m", "[x, y, z] points", "the points");
  ASSERT_TRUE(pts);
  EXPECT_EQ(*pts, (std::vector<std::vector<double>>{{0, 1, 2}, {3, 4, 5}}));
  const auto seg = c.number_arrays("segments", {2, 3}, "m", "[[x,y,z], [x,y,z]] segments", "the wires");
  ASSERT_TRUE(seg);
  EXPECT_EQ(*seg, (std::vector<std::vector<double>>{{0, 0, 0, 1, 1, 1}}));
  const auto lists = c.number_arrays("lists", {0}, "s", "lists of times", "per unit");
  ASSERT_TRUE(lists);
  EXPECT_EQ(*lists, (std::vector<std::vector<double>>{{1.5}, {}, {2, 3}}));
  EXPECT_FALSE(c.number_arrays("absent", {3}, "m", "points", "none"));
  c.finish();
  EXPECT_EQ(c.effective()["segments"], json({{{0, 0, 0}, {1, 1, 1}}}));
  EXPECT_FALSE(c.effective().contains("absent"));
  EXPECT_EQ(row(c, "points").type, "arrays");
  EXPECT_EQ(row(c, "points").allowed, "[x, y, z] points");
  // The entry that is not of the shape is named.
  auto refused = [](const json& v, const std::vector<size_t>& shape) {
    Config k(json{{"p", v}}, "f.json");
    try {
      k.number_arrays("p", shape, "m", "[x, y, z] points", "");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refused({{0, 1, 2}, {0, 1}}, {3})
                .find("f.json: key 'p': expected [x, y, z] points; entry 2 is not one"),
            std::string::npos);
  EXPECT_NE(refused({{0, 1, "2"}}, {3}).find("entry 1 is not one"), std::string::npos);
  EXPECT_NE(refused({{{0, 0, 0}, {1, 1}}}, {2, 3}).find("entry 1 is not one"), std::string::npos);
  EXPECT_NE(refused(3, {3}).find("key 'p': expected [x, y, z] points, found 3"), std::string::npos);
}

TEST(ConfigForms, StringOptionalAndRequiredKeysOfOptionalElements) {
  Config c(json{{"name", "xmin"}, {"bad", 3}}, "f.json");
  EXPECT_EQ(c.string_optional("name", "a set name", "the set"), "xmin");
  EXPECT_FALSE(c.string_optional("none", "a set name", "the set"));
  try {
    c.string_optional("bad", "a set name", "the set");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'bad': expected a set name, found 3"), std::string::npos);
  }
  Config s = Config::empty();
  s.children("parts", json(), "the parts");
  s.required_in("parts[].name", "string", "", "a name", "each part's name");
  s.optional("parts[].size", "number", "m", "> 0", "its size", 1.0);
  std::ostringstream table;
  print_defaults(table, s, DefaultsFormat::table);
  EXPECT_NE(table.str().find("parts[].name = (required)  (a name)\n    each part's name\n"),
            std::string::npos)
      << table.str();
  EXPECT_NE(table.str().find("parts[].size = (optional; absent: 1.0) [m]"), std::string::npos) << table.str();
  EXPECT_EQ(s.effective(), json({{"parts", json::array()}}));
}
