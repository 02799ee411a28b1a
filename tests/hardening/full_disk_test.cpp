// SPDX-License-Identifier: GPL-3.0-or-later
// A full disk or a file-size limit while writing: the tool exits 1 with one line naming the
// output, and an earlier artefact of the same name stays byte for byte as it was (writes go to a
// temporary .<out>.tmp.XXXXXX, renamed only after a successful close), with no temporary left.
#include <gtest/gtest.h>

#include <filesystem>

#include "fixtures.hpp"
#include "run_tool.hpp"
#include "sandbox.hpp"

namespace fs = std::filesystem;
using mumodel_test::RunResult;
using mumodel_test::TempDir;
using namespace mumodel_hardening;

namespace {

std::string box(const std::string& cells, const std::string& out) {
  return mumodel_test::bin("mesh") + " box --quiet --cells " + cells + " -o " + out;
}

void expect_failed_write(const RunResult& r, const std::string& out, const std::string& before) {
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_EQ(r.err.rfind("mesh: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(out), std::string::npos) << "message does not name the output: " << r.err;
  EXPECT_EQ(read_bytes(out), before) << "the earlier artefact was changed";
  EXPECT_TRUE(mumodel_test::temporaries_of(out).empty()) << "temporary file left behind";
}

TEST(FullDisk, FileSizeLimitKeepsEarlierArtefact) {
  MUMODEL_NEEDS(mumodel_test::exists(mumodel_test::bin("mesh")), "mesh is not built");
  TempDir dir("full-disk");
  const std::string out = dir / "mesh.h5";
  auto first = mumodel_test::run(box("2 1 1", out));
  ASSERT_EQ(first.code, 0) << first.err;
  const std::string before = read_bytes(out);
  // The earlier artefact fits under the limit, the new one (16 x 16 x 16 cells) does not.
  const rlim_t limit = 64 * 1024;
  ASSERT_LT(before.size(), limit);
  TempDir io("full-disk-io");
  auto r = run_with_file_limit(box("16 16 16", out), limit, io);
  expect_failed_write(r, out, before);
  // Without the limit the same command succeeds: the failure above was the limit.
  auto ok = mumodel_test::run(box("16 16 16", out));
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_GT(fs::file_size(out), limit);
}

TEST(FullDisk, FullTmpfsKeepsEarlierArtefact) {
  MUMODEL_NEEDS(mumodel_test::exists(mumodel_test::bin("mesh")), "mesh is not built");
  TempDir dir("full-tmpfs");
  SmallTmpfs fs_small(dir / "disk", 256);
  if (!fs_small.available()) GTEST_SKIP() << "mounting a tmpfs needs root with mount permission";
  const std::string out = dir / "disk/mesh.h5";
  auto first = mumodel_test::run(box("2 1 1", out));
  ASSERT_EQ(first.code, 0) << first.err;
  const std::string before = read_bytes(out);
  // Fill the disk until a few KiB are left.
  {
    std::string block(4096, 'x');
    std::FILE* f = std::fopen((dir / "disk/filler").c_str(), "wb");
    ASSERT_NE(f, nullptr);
    while (fs::space(fs_small.path()).available > 8 * 1024 && std::fwrite(block.data(), 1, block.size(), f) == block.size())
      std::fflush(f);
    std::fclose(f);
  }
  auto r = mumodel_test::run(box("16 16 16", out));
  expect_failed_write(r, out, before);
}

}  // namespace
