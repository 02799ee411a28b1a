// SPDX-License-Identifier: GPL-3.0-or-later
// mesh fibres' tendon bands: the cells of a set whose centroid lies within `within` of an
// attachment's nodes become tendon (gamma 0), counted here by brute force over the nodes; an
// unknown set is refused with one line and exit 2, nothing written.
#include <gtest/gtest.h>

#include <fstream>

#include "mumodel/artefact.hpp"
#include "mumodel/geometry/box.hpp"
#include "mumodel/mesh.hpp"
#include "run_tool.hpp"

using namespace mumodel;

TEST(TendonBands, CellsNearTheAttachmentsBecomeTendon) {
  mumodel_test::TempDir dir("tendon");
  geometry::BoxSpec b;
  b.cell_type = CellType::tet4;
  b.size = Vec3(0.04, 0.01, 0.01);
  b.cells = {8, 2, 2};
  Mesh m = geometry::make_box(b);
  for (std::int64_t c = 0; c < m.n_cells(); ++c) m.cell_sets["belly"].push_back(c);
  write_mesh(dir / "box.h5", m, Provenance::current());
  std::ofstream(dir / "f.json") << R"({"from": "xmin", "to": "xmax",
    "tendon": [{"of": "belly", "near": ["xmin", "xmax"], "within": 0.006}]})";
  auto r = mumodel_test::run(mumodel_test::bin("mesh") + " fibres --laplace " + (dir / "box.h5") + " -c " +
                             (dir / "f.json") + " -o " + (dir / "f.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  const Mesh t = read_mesh(dir / "f.h5");
  std::int64_t expected = 0;
  for (std::int64_t c = 0; c < m.n_cells(); ++c) {
    double d = 1e300;
    for (const char* set : {"xmin", "xmax"})
      for (std::int64_t n : m.node_sets.at(set))
        d = std::min(d, (m.centroid(c) - m.nodes.row(n).transpose()).norm());
    const bool tendon = d < 0.006;
    expected += tendon;
    EXPECT_EQ(t.gamma[c], tendon ? 0.0 : 1.0) << "cell " << c << " at " << d << " m";
  }
  EXPECT_GT(expected, 0);
  EXPECT_LT(expected, m.n_cells());
  EXPECT_NE(r.err.find("tendon (gamma 0): " + std::to_string(expected) + " cells of 'belly'"),
            std::string::npos)
      << r.err;

  std::ofstream(dir / "bad.json") << R"({"from": "xmin", "to": "xmax",
    "tendon": [{"of": "belly", "near": ["origin"], "within": 0.006}]})";
  r = mumodel_test::run(mumodel_test::bin("mesh") + " fibres --laplace " + (dir / "box.h5") + " -c " +
                        (dir / "bad.json") + " -o " + (dir / "g.h5"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("tendon: no node set 'origin'"), std::string::npos) << r.err;
  EXPECT_FALSE(mumodel_test::exists(dir / "g.h5"));
}
