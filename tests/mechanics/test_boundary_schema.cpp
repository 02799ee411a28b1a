// SPDX-License-Identifier: GPL-3.0-or-later
// The BC file's schema: the rows fe-solve --print-defaults shows for a file without entries are
// those its reads declare for a file with every key, and what they say holds when a key is
// absent is what an entry without the key reads.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "mech_support.hpp"
#include "mumodel/mechanics/boundary.hpp"
#include "run_tool.hpp"

using namespace mech_test;

namespace {

std::map<std::string, ParamSpec> by_key(const std::vector<ParamSpec>& specs) {
  std::map<std::string, ParamSpec> out;
  for (const ParamSpec& p : specs) EXPECT_TRUE(out.emplace(p.key, p).second) << "twice: " << p.key;
  return out;
}

// A 2 x 2 x 2 box with the node set "centre", its middle node (on no face, so it can be held
// while the faces slide).
Mesh cube() {
  Mesh m = box(CellType::hex8, Vec3(0.01, 0.01, 0.01), {2, 2, 2});
  m.node_sets["centre"] = {1 + 3 * (1 + 3 * 1)};
  return m;
}

// Every key the reader knows, in one file (a surface in `dir`, the plane z = 0 in mm).
json every_key(const std::string& dir) {
  std::ofstream off(dir + "/plane.off");
  off << "OFF\n4 2 0\n-100 -100 0\n100 -100 0\n100 100 0\n-100 100 0\n3 0 1 2\n3 0 2 3\n";
  return json{
      {"fixed", {{{"set", "centre"}, {"components", {"x", "y"}}}}},
      {"prescribed", {{{"set", "centre"}, {"components", {"z"}}, {"time", {0, 1}}, {"value", {0, 1e-4}}}}},
      {"traction", {{{"set", "ymax"}, {"vector", {0, 10, 0}}, {"time", {0, 1}}, {"scale", {0, 1}}}}},
      {"reactions", {{{"set", "xmin"}, {"point", {0, 0, 0}}}}},
      {"sliding",
       {{{"set", "ymin"}, {"tolerance", 1e-9}, {"plane", {{"point", {0, 0, 0}}, {"normal", {0, 1, 0}}}}},
        {{"set", "zmin"}, {"tolerance", 1e-9}, {"surface", "plane.off"}, {"scale", 1e-3}}}}};
}

}  // namespace

TEST(BoundarySchema, DeclaresForTheEmptyFileWhatItReads) {
  mumodel_test::TempDir dir("bc-schema");
  const Mesh mesh = cube();
  Config full(every_key(dir.path.string()), (dir.path / "bc.json").string());
  read_boundary(full, mesh);
  Config empty = Config::empty();
  read_boundary(empty, Mesh{});
  const auto read = by_key(full.schema()), declared = by_key(empty.schema());
  for (const auto& [key, d] : declared) {
    if (d.type == "object") EXPECT_TRUE(read.count(key + ".point")) << key;  // and its keys
    const auto r = read.find(key);
    ASSERT_NE(r, read.end()) << key << " is declared and not read";
    EXPECT_EQ(d.type, r->second.type) << key;
    EXPECT_EQ(d.unit, r->second.unit) << key;
    EXPECT_EQ(d.allowed, r->second.allowed) << key;
    EXPECT_EQ(d.doc, r->second.doc) << key;
    EXPECT_FALSE(d.doc.empty()) << key;
  }
  EXPECT_EQ(read.size(), declared.size());
  for (const auto& [key, r] : read) EXPECT_TRUE(declared.count(key)) << key << " is read and not declared";
  // The sections are arrays of entries; their keys are rows of their own.
  for (const char* s : {"fixed", "prescribed", "traction", "reactions", "sliding"})
    EXPECT_EQ(declared.at(s).value, json::array()) << s;
  for (const char* k :
       {"fixed[].set", "traction[].vector", "sliding[].plane.point", "sliding[].plane.normal"})
    EXPECT_TRUE(declared.at(k).required) << k;
}

TEST(BoundarySchema, AbsentKeysReadAsTheSchemaSays) {
  const Mesh mesh = cube();
  Config empty = Config::empty();
  read_boundary(empty, Mesh{});
  const auto declared = by_key(empty.schema());
  // Entries with nothing but their required keys.
  Config bare(
      json{{"fixed", {{{"set", "centre"}}}},
           {"prescribed", {{{"set", "ymax"}}}},
           {"traction", {{{"set", "ymax"}, {"vector", {0, 10, 0}}}}},
           {"reactions", {{{"set", "xmin"}}}},
           {"sliding", {{{"set", "ymin"}, {"plane", {{"point", {0, 0, 0}}, {"normal", {0, 2, 0}}}}}}}},
      "<bare>");
  const Boundary bc = read_boundary(bare, mesh);
  // fixed and prescribed: all three components, prescribed with the constant 0 m.
  ASSERT_EQ(bc.dirichlet.size(), 6u);
  EXPECT_EQ(declared.at("fixed[].components").absent, json({"x", "y", "z"}));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(bc.dirichlet[static_cast<size_t>(k)].component, k);
    EXPECT_EQ(bc.dirichlet[static_cast<size_t>(3 + k)].component, k);
  }
  const TimeTable& u = bc.dirichlet[3].value;
  EXPECT_EQ(json(u.time), declared.at("prescribed[].time").absent);
  EXPECT_EQ(json(u.value), declared.at("prescribed[].value").absent);
  EXPECT_EQ(u.at(-1.0), 0.0);
  EXPECT_EQ(u.at(5.0), 0.0);
  // traction: in full at every time.
  const TimeTable& s = bc.traction[0].scale;
  EXPECT_EQ(json(s.time), declared.at("traction[].time").absent);
  EXPECT_EQ(json(s.value), declared.at("traction[].scale").absent);
  EXPECT_EQ(s.at(0.0), 1.0);
  EXPECT_EQ(s.at(3.0), 1.0);
  // reactions about the origin; sliding within 1e-6 m, in metres.
  const Vec3 p = bc.reactions[0].point;
  EXPECT_EQ(json({p[0], p[1], p[2]}), declared.at("reactions[].point").absent);
  EXPECT_EQ(p, Vec3::Zero());
  EXPECT_EQ(json(bc.sliding[0].tolerance), declared.at("sliding[].tolerance").absent);
  EXPECT_EQ(bc.sliding[0].tolerance, 1e-6);
  EXPECT_EQ(declared.at("sliding[].scale").absent, json(1.0));
  EXPECT_EQ(bc.sliding[0].normal[0], Vec3::UnitY());
  // The recorded parameters keep what the reader had recorded: tolerance always, scale only
  // with a surface, the tables and components only when given.
  const json e = bare.effective();
  EXPECT_EQ(e["sliding"][0]["tolerance"], 1e-6);
  EXPECT_FALSE(e["sliding"][0].contains("scale"));
  EXPECT_FALSE(e["prescribed"][0].contains("time"));
  EXPECT_FALSE(e["fixed"][0].contains("components"));
  EXPECT_EQ(e["reactions"][0]["point"], json({0.0, 0.0, 0.0}));
}

TEST(BoundarySchema, RequiredKeysAreRefusedByName) {
  const Mesh mesh = box(CellType::hex8, Vec3(0.01, 0.01, 0.01), {1, 1, 1});
  auto refused = [&](const json& j, const std::string& what) {
    Config c(j, "bc.json");
    try {
      read_boundary(c, mesh);
      ADD_FAILURE() << "accepted " << j.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused({{"traction", {{{"set", "xmax"}}}}},
          "bc.json: key 'traction[0].vector': expected an array of 3 numbers [Pa]");
  refused({{"sliding", {{{"set", "xmin"}, {"plane", {{"normal", {1, 0, 0}}}}}}}},
          "key 'sliding[0].plane.point'");
  refused({{"sliding", {{{"set", "xmin"}, {"plane", {{"point", {0, 0, 0}}}}}}}},
          "key 'sliding[0].plane.normal'");
  refused({{"fixed", {{{"set", ""}}}}}, "key 'fixed[0].set': expected the name of a node or side set");
  refused({{"reactions", {{{"point", {0, 0, 0}}}}}}, "key 'reactions[0].set'");
}
