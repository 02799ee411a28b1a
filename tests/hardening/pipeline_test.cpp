// SPDX-License-Identifier: GPL-3.0-or-later
// Make pipelines under failure (pipelines/_failure-test): with `make -k` the healthy branches
// finish, every failed branch is reported, and a failed rule leaves no target behind, neither
// from the tool (atomic writes) nor from a shell redirect (.DELETE_ON_ERROR).
#include <gtest/gtest.h>

#include <filesystem>

#include "run_tool.hpp"

namespace fs = std::filesystem;
using mumodel_test::run;
using mumodel_test::TempDir;

namespace {

const std::string kStudy = std::string(MUMODEL_SOURCE) + "/pipelines/_failure-test";

bool tools_built() {
  for (const char* t : {"mesh", "fibre-track", "innervate", "homogenise", "inspect"})
    if (!mumodel_test::exists(mumodel_test::bin(t))) return false;
  return true;
}

std::string make(const std::string& out, const std::string& args) {
  return "make --no-print-directory -C " + kStudy + " BIN=" + MUMODEL_BIN + " OUT=" + out + " " + args;
}

TEST(Pipeline, KeepGoingFinishesHealthyBranchesAndLeavesNoFailedTarget) {
  MUMODEL_NEEDS(tools_built(), "the study's tools are not all built");
  TempDir dir("pipeline");
  const std::string out = dir / "out";
  auto r = run(make(out, "-k -j2"));
  EXPECT_NE(r.code, 0) << "make must report the failures:\n" << r.err;
  for (const char* b : {"a", "b"})
    for (const char* f : {"innervation.h5", "kappa.h5", "report.txt"})
      EXPECT_TRUE(fs::exists(fs::path(out) / b / f)) << b << "/" << f << " missing:\n" << r.out << r.err;
  // broken: innervate refused its config; nothing of the branch exists.
  for (const char* f : {"innervation.h5", "kappa.h5", "report.txt"})
    EXPECT_FALSE(fs::exists(fs::path(out) / "broken" / f)) << "broken/" << f;
  EXPECT_NE(r.err.find("innervate: error: innervate-broken.json: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("broken/innervation.h5] Error 2"), std::string::npos) << r.err;
  // late: the redirect created report.txt before inspect failed; make deleted it.
  EXPECT_TRUE(fs::exists(fs::path(out) / "late" / "kappa.h5"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "late" / "report.txt"));
  EXPECT_NE(r.err.find("late/report.txt] Error 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Deleting file '" + out + "/late/report.txt'"), std::string::npos) << r.err;
  EXPECT_TRUE(mumodel_test::temporaries_below(out).empty()) << mumodel_test::temporaries_below(out).front();

  // The healthy branches are up to date: asking for them again runs nothing.
  auto q = run(make(out, "-q " + out + "/a/report.txt " + out + "/b/report.txt"));
  EXPECT_EQ(q.code, 0) << q.out << q.err;
}

}  // namespace
