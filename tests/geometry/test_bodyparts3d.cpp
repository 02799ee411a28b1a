// SPDX-License-Identifier: GPL-3.0-or-later
// mesh from-surface on the BodyParts3D surfaces in MUMODEL_DATA_DIR/bodyparts3d (skipped without
// them: not distributed with mumodel): every surface meshes alone (repaired where it intersects itself), and
// the masseter parts with the mandible mesh together with conforming muscle-bone interfaces.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "mumodel/geometry/surface_mesh.hpp"
#include "run_tool.hpp"

using namespace mumodel;

namespace {

std::string data_dir() { return std::string(MUMODEL_DATA_DIR) + "/bodyparts3d"; }

// The file, and the volume its README gives (check_stl.py, mm^3).
struct SurfaceFile {
  const char* file;
  double volume_mm3;
};
const std::vector<SurfaceFile> kParts = {
    {"FMA49001", 3981},  {"FMA49004", 4658}, {"FMA49002", 3983}, {"FMA49005", 4654},  {"FMA52748", 44578},
    {"FMA55705", 1086},  {"FMA55704", 1086}, {"FMA55706", 980},  {"FMA55703", 980},   {"FMA55695", 518},
    {"FMA55692", 518},   {"FMA55694", 597},  {"FMA55693", 597},  {"FMA55686", 518},   {"FMA55687", 518},
    {"FMA57140", 362},   {"FMA57141", 362},  {"FMA57142", 331},  {"FMA57143", 331},   {"FMA55698", 1201},
    {"FMA55699", 1202},  {"FMA52892", 4939}, {"FMA52893", 4848}, {"FMA52738", 31334}, {"FMA52739", 31326},
    {"FMA53649", 19073}, {"FMA53650", 20385}};

bool have_data() { return mumodel_test::exists(data_dir() + "/FMA52748.stl"); }

}  // namespace

// Coarse (5 mm, the teeth 2.5 mm, surface error 0.5 mm) so that all 27 run in seconds; the
// sanitizer build meshes the two that need a repair or a seeded start. The volume against the README's is a
// check that the mesh is the part (thin sheets and small teeth lose most at this size).
TEST(BodyParts3D, EverySurfaceMeshesAlone) {
  if (!have_data())
    GTEST_SKIP() << "no " << data_dir()
                 << " (not distributed with mumodel: configure with -DMUMODEL_DATA_DIR=FOLDER)";
  mumodel_test::TempDir dir("bp3d");
  for (const SurfaceFile& p : kParts) {
    const std::string name = p.file;
    if (mumodel_test::kSanitized && name != "FMA49001" && name != "FMA52748") continue;
    const bool small = p.volume_mm3 < 2000;
    std::ofstream(dir / "cfg.json") << "{\"scale\": 0.001, \"facet_distance\": 0.0005, \"size\": "
                                    << (small ? 0.0025 : 0.005) << "}";
    const auto r = mumodel_test::run(mumodel_test::bin("mesh") + " from-surface " + data_dir() + "/" + name +
                                     ".stl --config " + (dir / "cfg.json") + " -o " + (dir / "m.h5"));
    ASSERT_EQ(r.code, 0) << name << ": " << r.err;
    std::printf("[ bp3d     ] %s", r.err.c_str());
    const Mesh m = read_mesh(dir / "m.h5");
    EXPECT_GT(m.n_cells(), 0) << name;
    const double v = geometry::mesh_volume(m), expected = p.volume_mm3 * 1e-9;
    // The incisors (about 0.35 cm^3, 5 mm wide) lose 17-21 % at 2.5 mm with a 0.5 mm surface
    // error; the other parts stay within 15 %.
    EXPECT_NEAR(v, expected, (p.volume_mm3 < 500 ? 0.25 : 0.15) * expected) << name;
  }
}

// The left masseter (each part a cell set; the file labels are swapped against anatomy) and the
// mandible, which keeps the overlaps: one conforming mesh with an interface between the mandible
// and each muscle part, and attachment sets by proximity (5 mm, surface error 0.3 mm; the
// sanitizer build meshes the deep part and the mandible at 8 mm). Both masseters at 3 and 1.5 mm
// are in bench/bench_geometry.cpp.
TEST(BodyParts3D, MassetersWithTheMandible) {
  if (!have_data())
    GTEST_SKIP() << "no " << data_dir()
                 << " (not distributed with mumodel: configure with -DMUMODEL_DATA_DIR=FOLDER)";
  mumodel_test::TempDir dir("bp3d-jaw");
  const std::string d = data_dir() + "/";
  const bool full = !mumodel_test::kSanitized;
  std::string surfaces = "{\"file\": \"" + d + "FMA52748.stl\", \"set\": \"mandible\", \"priority\": 3}, " +
                         "{\"file\": \"" + d + "FMA49002.stl\", \"set\": \"left_deep\", \"priority\": 1}";
  if (full)
    surfaces += ", {\"file\": \"" + d + "FMA49005.stl\", \"set\": \"left_superficial\", \"priority\": 2}";
  std::ofstream(dir / "cfg.json") << "{\"scale\": 0.001, \"size\": " << (full ? 0.005 : 0.008)
                                  << ", \"facet_distance\": 0.0003, \"surfaces\": [" << surfaces
                                  << "], \"node_sets\": [{\"name\": \"left_origin\", \"of\": \"left_deep\", "
                                     "\"near\": \""
                                  << d
                                  << "FMA52739.stl\", \"within\": 0.0015}, {\"name\": \"left_insertion\", "
                                  << "\"of\": \"left_deep\", \"near_set\": \"mandible\", \"within\": 0}]}";
  const auto r = mumodel_test::run(mumodel_test::bin("mesh") + " from-surface --config " +
                                   (dir / "cfg.json") + " -o " + (dir / "jaw.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  std::printf("[ bp3d     ] %s\n", r.err.c_str());
  const Mesh m = read_mesh(dir / "jaw.h5");
  std::vector<std::string> muscles = {"left_deep"};
  if (full) muscles.push_back("left_superficial");
  EXPECT_GT(m.cell_sets.at("mandible").size(), 0u);
  for (const auto& s : muscles) {
    EXPECT_GT(m.cell_sets.count(s) ? m.cell_sets.at(s).size() : 0u, 0u) << s;
    EXPECT_TRUE(m.node_sets.count("interface:" + s + ":mandible")) << s;
  }
  // The insertion by proximity (distance 0 to the mandible) holds the interface's nodes (and the
  // few where the part's outer surface meets the bone along an edge).
  const auto& ins = m.node_sets.at("left_insertion");
  const auto& shared = m.node_sets.at("interface:left_deep:mandible");
  EXPECT_TRUE(std::includes(ins.begin(), ins.end(), shared.begin(), shared.end()));
  EXPECT_LT(ins.size(), shared.size() * 12 / 10);
  // The deep part arises from the temporal bone, above the mandible's condyle (z > 1490 mm).
  ASSERT_GT(m.node_sets.at("left_origin").size(), 0u);
  for (auto n : m.node_sets.at("left_origin")) EXPECT_GT(m.nodes(n, 2), 1.48) << "node " << n;
}
