// SPDX-License-Identifier: GPL-3.0-or-later
// The bad-input sweep: every row of the table in docs/bad-input.md runs the real executable on
// a bad input and must give the row's exit status, one line "<tool>: error: ..." containing the
// row's message (which names the file, key or dataset), and no output file.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "bad_input_table.hpp"
#include "fixtures.hpp"
#include "mumodel/mesh.hpp"
#include "run_tool.hpp"
#include "sandbox.hpp"

namespace fs = std::filesystem;
using namespace mumodel_hardening;
using mumodel_test::TempDir;

namespace {

const std::string kTable = std::string(MUMODEL_SOURCE) + "/docs/bad-input.md";

// Valid artefacts and their bad variants, made once per test process.
const std::string& fixture_dir() {
  static TempDir dir("bad-input-fixtures");
  static const bool made = [] {
    write_valid(dir.path.string());
    write_bad_variants(dir.path.string());
    const std::string msh = tiny_gmsh();
    write_text(dir / "mesh.msh", msh);
    write_text(dir / "mesh.truncated.msh", msh.substr(0, msh.size() / 2));
    std::string badnode = msh;
    badnode.replace(badnode.rfind("1 2 3 4 5 6 7 8"), 15, "1 2 3 4 5 6 7 99");
    write_text(dir / "mesh.badnode.msh", badnode);
    std::string nan = msh;
    nan.replace(nan.find("1 1 1\n"), 6, "1 nan 1\n");
    write_text(dir / "mesh.nan.msh", nan);
    write_text(dir / "surface.off", "OFF\n3 1 0\n0 0 0\n1 0\n");
    // Closed tetrahedra (outward faces), the second overlapping the first; the first open.
    const std::string tet_v = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
    const std::string tet_f = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    write_text(dir / "tet.off", "OFF\n4 4 0\n" + tet_v + tet_f);
    write_text(dir / "tet2.off", "OFF\n4 4 0\n0.2 0.2 0.2\n1.2 0.2 0.2\n0.2 1.2 0.2\n0.2 0.2 1.2\n" + tet_f);
    write_text(dir / "twice.off", "OFF\n8 8 0\n" + tet_v +
                                      "0.2 0.2 0.2\n1.2 0.2 0.2\n0.2 1.2 0.2\n0.2 0.2 1.2\n" + tet_f +
                                      "3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n");
    // A second tetrahedron through the first one's vertices: CGAL's repair cannot remove that.
    write_text(dir / "unrepairable.off", "OFF\n8 8 0\n" + tet_v + "1 1 0\n0 1 0\n1 0 0\n1 1 1\n" + tet_f +
                                             "3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n");
    write_text(dir / "open.off", "OFF\n4 3 0\n" + tet_v + "3 0 2 1\n3 0 1 3\n3 0 3 2\n");
    hid_t f = H5Fcreate((dir / "plain.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Fclose(f);
    // The same mesh moved by 1 mm: kappa.h5's points no longer lie at its quadrature points.
    mumodel::Mesh moved = tiny_mesh();
    moved.nodes.col(0).array() += 1e-3;
    mumodel::Provenance p;
    p.producer = "hardening-fixtures";
    mumodel::write_mesh(dir / "mesh.moved.h5", moved, p);

    return true;
  }();
  (void)made;
  static const std::string p = dir.path.string();
  return p;
}

// A real fe-solve result (when fe-solve is built) for the readers of results; made only by the
// rows that use one, since ctest runs every row in a process of its own.
void make_result_fixture() {
  const std::string dir = fixture_dir();
  if (mumodel_test::exists(dir + "/result.h5") || !mumodel_test::exists(mumodel_test::bin("fe-solve")))
    return;
  auto r = mumodel_test::run(mumodel_test::bin("fe-solve") + " --mesh " + dir + "/mesh.h5 --kappa " + dir +
                             "/kappa.h5 --activity " + dir + "/activity.h5 --bc " + MUMODEL_TESTDATA +
                             "/fe-solve/bar.isometric.bc.json --quiet -o " + dir + "/result.h5");
  if (r.code != 0) return;
  write_bytes(dir + "/result.truncated.h5", read_bytes(dir + "/result.h5").substr(0, 3000));
  // Each unit's kappa per cell, one row short of the mesh's cells (a field of another mesh).
  const std::string bad = dir + "/result.unit-fraction-shape.h5";
  write_bytes(bad, read_bytes(dir + "/result.h5"));
  const hid_t f = H5Fopen(bad.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, "fields/unit_fraction", H5P_DEFAULT);
  if (d < 0) {  // fe-solve wrote none: the row then fails on the valid field, saying so
    H5Fclose(f);
    return;
  }
  const hid_t space = H5Dget_space(d);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  H5Sclose(space), H5Dclose(d);
  H5Ldelete(f, "fields/unit_fraction", H5P_DEFAULT);
  dims[0] -= 1;
  const std::vector<double> zeros(dims[0] * dims[1], 0.0);
  const hid_t s2 = H5Screate_simple(2, dims, nullptr);
  const hid_t d2 =
      H5Dcreate2(f, "fields/unit_fraction", H5T_IEEE_F64LE, s2, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d2, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data());
  H5Dclose(d2), H5Sclose(s2), H5Fclose(f);
}

struct Expanded {
  std::string command;
  bool needs_read_only = false;
  std::vector<std::string> fixtures;  // @fx/ names used
};

// Replaces the placeholders of docs/bad-input.md ("Placeholders") in a row's command.
Expanded expand(const BadInputRow& row, const TempDir& scratch) {
  Expanded e;
  const std::string& c = row.command;
  auto space = c.find(' ');
  std::string out = mumodel_test::bin(c.substr(0, space));
  int n_cfg = 0;
  for (size_t i = space == std::string::npos ? c.size() : space; i < c.size();) {
    auto starts = [&](const char* p) { return c.compare(i, std::char_traits<char>::length(p), p) == 0; };
    if (starts("@fx/")) {
      out += fixture_dir() + "/";
      i += 4;
      auto end = c.find(' ', i);
      e.fixtures.push_back(c.substr(i, end == std::string::npos ? std::string::npos : end - i));
    } else if (starts("@td/")) {
      out += std::string(MUMODEL_TESTDATA) + "/";
      i += 4;
    } else if (starts("@out/")) {
      out += scratch / "out/";
      i += 5;
    } else if (starts("@missing/")) {
      out += scratch / "no-such-folder/";
      i += 9;
    } else if (starts("@ro/")) {
      out += scratch / "read-only/";
      e.needs_read_only = true;
      i += 4;
    } else if (starts("@nofile")) {
      out += scratch / "does-not-exist.h5";
      i += 7;
    } else if (starts("@cfg{")) {
      // The JSON object runs to its matching brace (braces inside strings do not count).
      size_t j = i + 4;
      int depth = 0;
      bool str = false;
      for (; j < c.size(); ++j) {
        char ch = c[j];
        if (str) {
          if (ch == '\\')
            ++j;
          else if (ch == '"')
            str = false;
        } else if (ch == '"') {
          str = true;
        } else if (ch == '{') {
          ++depth;
        } else if (ch == '}' && --depth == 0) {
          break;
        }
      }
      std::string path = scratch / ("config-" + std::to_string(n_cfg++) + ".json");
      // Fixtures named inside the JSON (surface files of `mesh from-surface`) are expanded too.
      std::string json = c.substr(i + 4, j + 1 - (i + 4));
      for (size_t at = json.find("@fx/"); at != std::string::npos; at = json.find("@fx/", at))
        json.replace(at, 4, fixture_dir() + "/");
      write_text(path, json + "\n");
      out += path;
      i = j + 1;
    } else if (starts("@raw{")) {
      // Raw bytes for malformed JSON: the text up to the next "}@".
      auto j = c.find("}@", i);
      std::string path = scratch / ("config-" + std::to_string(n_cfg++) + ".json");
      write_text(path, c.substr(i + 5, j - (i + 5)));
      out += path;
      i = j + 2;
    } else {
      out += c[i++];
    }
  }
  e.command = out;
  return e;
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> v;
  std::error_code ec;
  if (fs::is_directory(dir, ec))
    for (const auto& x : fs::recursive_directory_iterator(dir)) v.push_back(x.path().string());
  return v;
}

class BadInput : public ::testing::TestWithParam<BadInputRow> {};

TEST_P(BadInput, RefusedWithMessageAndNoOutput) {
  const BadInputRow& row = GetParam();
  const std::string tool_bin = mumodel_test::bin(row.tool);
  MUMODEL_NEEDS(mumodel_test::exists(tool_bin), row.tool << " is not built");
  TempDir scratch("bad-input");
  fs::create_directories(scratch / "out");
  Expanded e = expand(row, scratch);
  for (const auto& f : e.fixtures)
    if (f.rfind("result", 0) == 0) make_result_fixture();
  for (const auto& f : e.fixtures)
    if (!mumodel_test::exists(fixture_dir() + "/" + f)) {
      // Results come from running fe-solve (a failure of that run is a failure here, not a skip);
      // every other fixture must exist.
      MUMODEL_NEEDS(f.rfind("result", 0) != 0 || mumodel_test::exists(mumodel_test::bin("fe-solve")),
                    "no fe-solve result fixture: fe-solve is not built");
      if (f.rfind("result", 0) == 0) FAIL() << "fe-solve did not make the result fixture @fx/" << f;
      FAIL() << "docs/bad-input.md:" << row.line << ": unknown fixture @fx/" << f;
    }
  std::unique_ptr<ReadOnlyDir> ro;
  if (e.needs_read_only) {
    ro = std::make_unique<ReadOnlyDir>(scratch / "read-only");
    if (!ro->available()) GTEST_SKIP() << "no read-only folder: " << ro->why();
  }
  SCOPED_TRACE("docs/bad-input.md:" + std::to_string(row.line) + ": " + e.command);
  const auto r = mumodel_test::run(e.command);
  EXPECT_EQ(r.code, row.exit_code) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << "expected exactly one line on stderr, got:\n" << r.err;
  const std::string prefix = row.tool + ": error: ";
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << "stderr does not start with '" << prefix << "': " << r.err;
  EXPECT_NE(r.err.find(row.message), std::string::npos) << "message lacks '" << row.message << "': " << r.err;
  EXPECT_TRUE(entries(scratch / "out").empty()) << "output written: " << entries(scratch / "out").front();
  EXPECT_FALSE(mumodel_test::exists(scratch / "no-such-folder")) << "the missing output folder was created";
  if (ro) {
    EXPECT_TRUE(entries(ro->path()).empty());
  }
}

std::vector<BadInputRow> rows() {
  try {
    return read_bad_input_table(kTable);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
    return {};
  }
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(rows()),
                         [](const ::testing::TestParamInfo<BadInputRow>& i) { return row_name(i.param); });

// The table itself: every tool of tools/ has rows, each row's kind is one of the agreed kinds.
TEST(BadInputTable, CoversEveryToolAndNamesKnownKinds) {
  const auto all = read_bad_input_table(kTable);
  ASSERT_FALSE(all.empty());
  std::set<std::string> tools;
  for (const auto& r : all) tools.insert(r.tool);
  for (const auto& d : fs::directory_iterator(fs::path(MUMODEL_SOURCE) / "tools")) {
    if (!fs::exists(d.path() / "main.cpp")) continue;
    EXPECT_TRUE(tools.count(d.path().filename().string()))
        << "no bad-input rows for tool " << d.path().filename();
  }
  for (const auto& r : all) {
    EXPECT_TRUE(r.exit_code == 1 || r.exit_code == 2) << "docs/bad-input.md:" << r.line;
    EXPECT_FALSE(r.message.empty()) << "docs/bad-input.md:" << r.line;
  }
}

}  // namespace
