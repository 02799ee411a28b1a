// SPDX-License-Identifier: GPL-3.0-or-later
// Tool tests through the real executables: mesh box, mesh import, mesh sets, fibre-track. Bad
// input exits 2 with one line naming the file or key and leaves no output; same --seed gives the
// same bytes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mumodel/mesh.hpp"
#include "mumodel/scaffolds.hpp"
#include "run_tool.hpp"

using mumodel_test::bin;
using mumodel_test::run;
using mumodel_test::TempDir;

namespace {

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string data(const std::string& name) { return std::string(MUMODEL_TESTDATA) + "/" + name; }

// Runs cmd, expects exit 2, exactly one stderr line starting with the tool name and containing
// `needle`, and neither `out` nor a temporary of it afterwards.
void expect_bad(const std::string& tool, const std::string& cmd, const std::string& out,
                const std::string& needle) {
  const auto r = run(cmd);
  EXPECT_EQ(r.code, 2) << cmd << "\n" << r.err;
  EXPECT_EQ(r.err_lines(), 1) << cmd << "\n" << r.err;
  EXPECT_EQ(r.err.rfind(tool + ": error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "wanted '" << needle << "' in: " << r.err;
  EXPECT_FALSE(mumodel_test::exists(out)) << cmd;
  EXPECT_TRUE(mumodel_test::temporaries_of(out).empty()) << cmd;
}

}  // namespace

TEST(MeshBoxTool, WritesTheMesh) {
  TempDir d("geom-tool");
  write(d / "box.json", R"({"cell_type": "tet4", "size": [0.04, 0.01, 0.01], "cells": [4, 1, 1],
    "regions": [{"name": "tendon", "max": [0.01, 1, 1], "gamma": 0}]})");
  const auto r = run(bin("mesh") + " box -c " + d / "box.json" + " --cells 4 2 2 -o " + d / "mesh.h5");
  ASSERT_EQ(r.code, 0) << r.err;
  const mumodel::Mesh m = mumodel::read_mesh(d / "mesh.h5");
  EXPECT_EQ(m.cell_type, mumodel::CellType::tet4);
  EXPECT_EQ(m.n_cells(), 6 * 4 * 2 * 2);  // --cells overrides the config
  EXPECT_EQ(m.cell_sets.at("tendon").size(), 6u * 4u);
  EXPECT_EQ(m.gamma.sum(), 3.0 * 4 * 6);
}

TEST(MeshBoxTool, PrintDefaultsIsAValidConfig) {
  TempDir d("geom-tool");
  const auto r = run(bin("mesh") + " box --print-defaults");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = mumodel::json::parse(r.out);
  EXPECT_EQ(j.at("cell_type"), "hex8");
  EXPECT_EQ(j.at("cells").size(), 3u);
  write(d / "defaults.json", r.out);
  EXPECT_EQ(run(bin("mesh") + " box -q -c " + d / "defaults.json" + " -o " + d / "m.h5").code, 0);
}

TEST(MeshBoxTool, BadInput) {
  TempDir d("geom-tool");
  const std::string out = d / "mesh.h5", mesh = bin("mesh") + " box -o " + out;
  expect_bad("mesh", mesh + " -c " + data("mesh/bad-truncated.json"), out, "bad-truncated.json");
  expect_bad("mesh", mesh + " -c " + data("mesh/bad-unknown-key.json"), out, "sise");
  expect_bad("mesh", mesh + " -c " + data("mesh/bad-negative-size.json"), out, "'size'");
  expect_bad("mesh", mesh + " -c " + data("mesh/bad-region-gamma.json"), out, "regions[0].gamma");
  write(d / "nan.json", R"({"gamma": NaN})");  // JSON has no NaN: a parse error naming the file
  expect_bad("mesh", mesh + " -c " + d / "nan.json", out, "nan.json");
  expect_bad("mesh", mesh + " --size 1 -1 1", out, "--size");
  expect_bad("mesh", mesh + " --size nan 1 1", out, "--size");
  expect_bad("mesh", mesh + " --cells 0 1 1", out, "--cells");
  expect_bad("mesh", mesh + " -c " + d / "missing.json", out, "missing.json");
  expect_bad("mesh", bin("mesh") + " box -o " + d / "no/such/dir/mesh.h5", d / "no/such/dir/mesh.h5", "no/such/dir");
}

// Cell sets by box on a 8 x 2 x 4 box of 40 x 10 x 20 mm: the slab z <= 5 mm holds the cells
// of the first layer (8 x 2 hexes, 6 tets each), "muscle" the rest by 'exclude'; a node set
// on the new set's surface ('of') sees it, and the two sets share the 9 x 3 nodes of z = 5 mm.
TEST(MeshSetsTool, CellSetsByBoxCountedByHand) {
  TempDir d("geom-tool");
  for (const std::string type : {"hex8", "tet4"}) {
    const int per_hex = type == "hex8" ? 1 : 6;
    write(d / "box.json",
          R"({"cell_type": ")" + type + R"(", "size": [0.04, 0.01, 0.02], "cells": [8, 2, 4]})");
    ASSERT_EQ(run(bin("mesh") + " box -q -c " + d / "box.json" + " -o " + d / "box.h5").code, 0);
    write(d / "sets.json", R"({"interfaces": true, "cell_sets": [
      {"name": "bone", "min": [-1, -1, -1], "max": [1, 1, 0.005]},
      {"name": "muscle", "min": [-1, -1, -1], "max": [1, 1, 1], "exclude": ["bone"]}],
      "node_sets": [{"name": "bone_top", "of": "bone", "min": [-1, -1, 0.004], "max": [1, 1, 1]}]})");
    const auto r =
        run(bin("mesh") + " sets " + d / "box.h5" + " -c " + d / "sets.json" + " -o " + d / "sets.h5");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("'bone' " + std::to_string(16 * per_hex) + " cells"), std::string::npos) << r.err;
    const mumodel::Mesh m = mumodel::read_mesh(d / "sets.h5");
    ASSERT_EQ(m.cell_sets.at("bone").size(), 16u * per_hex);
    EXPECT_EQ(m.cell_sets.at("muscle").size(), 48u * per_hex);
    for (auto c : m.cell_sets.at("bone")) EXPECT_LT(m.centroid(c)[2], 0.005);
    for (auto c : m.cell_sets.at("muscle")) EXPECT_GT(m.centroid(c)[2], 0.005);
    EXPECT_EQ(m.node_sets.at("bone_top").size(), 27u);
    EXPECT_EQ(m.node_sets.at("interface:bone:muscle"), m.node_sets.at("bone_top"));
  }
}

TEST(MeshImportTool, GmshMeshWithFields) {
  MUMODEL_NEEDS(std::filesystem::exists("/usr/bin/gmsh"), "gmsh not installed (make deps installs it)");
  TempDir d("geom-tool");
  const auto g = run("/usr/bin/gmsh -3 " + std::string(MUMODEL_TESTDATA) + "/mesh/two_volumes_tet.geo -format msh41 -o " +
                     d / "two.msh");
  ASSERT_EQ(g.code, 0) << g.err;
  const auto r = run(bin("mesh") + " import " + d / "two.msh" + " -c " + data("mesh/import-tendon-set.json") +
                     " -o " + d / "mesh.h5");
  ASSERT_EQ(r.code, 0) << r.err;
  const mumodel::Mesh m = mumodel::read_mesh(d / "mesh.h5");
  EXPECT_LE(m.nodes.col(0).maxCoeff(), 0.002 + 1e-15);
  for (auto c : m.cell_sets.at("tendon")) {
    EXPECT_EQ(m.gamma[c], 0.0);
    EXPECT_EQ(m.fibre_direction(c, 0), 1.0);
  }
  for (auto c : m.cell_sets.at("muscle")) EXPECT_EQ(m.fibre_direction(c, 2), 1.0);
  EXPECT_EQ(m.side_sets.count("xmin"), 1u);

  const std::string out = d / "bad.h5";
  expect_bad("mesh", bin("mesh") + " import " + d / "two.msh" + " -c " + data("mesh/bad-unknown-cell-set.json") +
             " -o " + out, out, "tendom");
  expect_bad("mesh", bin("mesh") + " import " + d / "nothere.msh -o " + out, out, "nothere.msh");
  write(d / "junk.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 2\n3 1 0 2\n1\n2\n0 0 0\n");
  expect_bad("mesh", bin("mesh") + " import " + d / "junk.msh -o " + out, out, "junk.msh");
  expect_bad("mesh", bin("mesh") + " import " + d / "two.msh --scale -1 -o " + out, out, "--scale");
}

TEST(FibreTrackTool, BoxPipelineAndBadInput) {
  TempDir d("geom-tool");
  ASSERT_EQ(run(bin("mesh") + " box -q --size 0.04 0.01 0.01 --cells 8 2 2 -o " + d / "mesh.h5").code, 0);
  const auto r = run(bin("fibre-track") + " " + d / "mesh.h5" + " -c " + data("fibre-track/euler-lattice.json") +
                     " -o " + d / "sc.h5");
  ASSERT_EQ(r.code, 0) << r.err;
  const mumodel::Scaffolds s = mumodel::read_scaffolds(d / "sc.h5");
  ASSERT_EQ(s.size(), 16);
  EXPECT_EQ(s.offsets[1], 41);  // 20 steps of 1 mm each way plus the seed
  EXPECT_EQ(s.seed_index[0], 20);
  EXPECT_NEAR(s.points.col(0).minCoeff(), 0.0, 1e-15);
  EXPECT_NEAR(s.points.col(0).maxCoeff(), 0.04, 1e-15);

  const std::string out = d / "out.h5", ft = bin("fibre-track") + " ";
  expect_bad("fibre-track", ft + d / "nomesh.h5 -o " + out, out, "nomesh.h5");
  write(d / "text.h5", "not an HDF5 file\n");
  expect_bad("fibre-track", ft + d / "text.h5 -o " + out, out, "text.h5");
  expect_bad("fibre-track", ft + d / "sc.h5 -o " + out, out, "sc.h5");  // a scaffolds file, not a mesh
  const std::string m = d / "mesh.h5";
  expect_bad("fibre-track", ft + m + " -c " + data("fibre-track/bad-unknown-key.json") + " -o " + out, out, "stepsize");
  expect_bad("fibre-track", ft + m + " -c " + data("fibre-track/bad-negative-step.json") + " -o " + out, out, "'step'");
  expect_bad("fibre-track", ft + m + " -c " + data("fibre-track/bad-truncated.json") + " -o " + out, out,
             "bad-truncated.json");
  expect_bad("fibre-track", ft + m + " -c " + data("fibre-track/bad-stop-without-muscle-only.json") + " -o " + out,
             out, "stop_outside_muscle");
  expect_bad("fibre-track", ft + d / "mesh.h5 --step nan -o " + out, out, "--step");
  expect_bad("fibre-track", ft + d / "mesh.h5 --spacing 1 -o " + out, out, "spacing");
  expect_bad("fibre-track", ft + d / "mesh.h5 -o " + d / "missing/out.h5", d / "missing/out.h5", "missing");
}

TEST(FibreTrackTool, SameSeedSameBytes) {
  // Two runs from identical relative command lines in two folders (the command is provenance).
  TempDir a("geom-det-a"), b("geom-det-b");
  for (const TempDir* d : {&a, &b}) {
    const std::string cd = "cd " + d->path.string() + " && ";
    ASSERT_EQ(run(cd + bin("mesh") + " box -q --cell-type tet4 --cells 6 3 3 -o mesh.h5").code, 0);
    const std::string ft = cd + bin("fibre-track") + " mesh.h5 -q -c " + data("fibre-track/random.json");
    ASSERT_EQ(run(ft + " --seed 7 -o sc7.h5").code, 0);
    ASSERT_EQ(run(ft + " --seed 8 -o sc8.h5").code, 0);
  }
  EXPECT_EQ(run("cmp " + a / "mesh.h5 " + b / "mesh.h5").code, 0);
  EXPECT_EQ(run("cmp " + a / "sc7.h5 " + b / "sc7.h5").code, 0);
  EXPECT_NE(mumodel::read_scaffolds(a / "sc7.h5").seeds, mumodel::read_scaffolds(a / "sc8.h5").seeds);
}
