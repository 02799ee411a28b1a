// SPDX-License-Identifier: GPL-3.0-or-later
// Several runs of a real tool writing the same -o at once: every run exits 0 and the
// output is exactly one run's bytes; a run killed while writing leaves a temporary by its
// documented name, which the next run neither reads nor trips over.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

#include "fixtures.hpp"
#include "run_tool.hpp"
#include "sandbox.hpp"

namespace fs = std::filesystem;
using mumodel_test::TempDir;

namespace {

// The issue's case: homogenise on one mesh with other innervations (the 16 scaffolds split
// between the two units after 5, 6, 7 or 8 of them), so the runs take the same time and overlap,
// and any mix of two runs' bytes is no run's file.
const std::vector<int> kSplits = {5, 6, 7, 8};

struct Inputs {
  TempDir dir{"concurrent-inputs"};
  Inputs() {
    mumodel::Provenance p;
    p.producer = "test 0";
    p.command = "test";
    mumodel::write_mesh(dir / "mesh.h5", mumodel_hardening::tiny_mesh(), p);
    mumodel::write_scaffolds(dir / "scaffolds.h5", mumodel_hardening::tiny_scaffolds(), p);
    for (int s : kSplits) {
      mumodel::Innervation v = mumodel_hardening::tiny_innervation();
      for (int k = 0; k < 16; ++k) v.unit[static_cast<size_t>(k)] = k < s ? 0 : 1;
      v.ratio = v.ratio_target = {s, 16 - s};
      v.reference_seed = {0, s};
      mumodel::write_innervation(innervation(s), v, p);
    }
  }
  std::string innervation(int split) const { return dir / ("innervation." + std::to_string(split) + ".h5"); }
  std::vector<std::string> args(int split, const std::string& out) const {
    return {mumodel_test::bin("homogenise"), dir / "mesh.h5", dir / "scaffolds.h5", innervation(split), "--quiet",
            "-o", out};
  }
};

std::string command(const std::vector<std::string>& args) {
  std::string c;
  for (const auto& a : args) c += (c.empty() ? "" : " ") + a;
  return c;
}

// Each run's bytes when it runs alone, at the same path (the path is part of the recorded
// command); bytes -> split.
std::map<std::string, int> solo_bytes(const Inputs& in, const std::string& out) {
  std::map<std::string, int> by_bytes;
  for (int s : kSplits) {
    const auto r = mumodel_test::run(command(in.args(s, out)));
    EXPECT_EQ(r.code, 0) << r.err;
    by_bytes[mumodel_test::slurp(out)] = s;
  }
  EXPECT_EQ(by_bytes.size(), kSplits.size()) << "the runs must differ in their bytes";
  return by_bytes;
}

}  // namespace

TEST(ConcurrentWrites, RunsOnOneOutputAllSucceedAndLeaveOneRunsBytes) {
  MUMODEL_NEEDS(mumodel_test::exists(mumodel_test::bin("homogenise")), "homogenise is not built");
  const Inputs in;
  TempDir dir("concurrent");
  const std::string out = dir / "kappa.h5";
  const auto solo = solo_bytes(in, out);
  // With the one shared <out>.tmp of earlier versions, 19 of 20 rounds had runs that failed
  // ("cannot rename temporary file", exit 1): 34 of 80 runs; 6 rounds miss that only by chance.
  constexpr int kRounds = 6;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<pid_t> pids;
    for (int s : kSplits) pids.push_back(mumodel_test::spawn(in.args(s, out)));
    for (size_t i = 0; i < pids.size(); ++i)
      EXPECT_EQ(mumodel_test::wait_exit(pids[i]), 0) << "round " << round << ": the run of split " << kSplits[i] << " failed";
    const std::string got = mumodel_test::slurp(out);
    EXPECT_EQ(solo.count(got), 1u) << "round " << round << ": " << got.size() << " bytes, not one run's file";
    EXPECT_TRUE(mumodel_test::temporaries_of(out).empty()) << "round " << round;
    if (testing::Test::HasFailure()) break;
  }
}

TEST(ConcurrentWrites, TemporaryOfARunKilledWhileWritingDoesNotDisturbTheNextRun) {
  MUMODEL_NEEDS(mumodel_test::exists(mumodel_test::bin("homogenise")), "homogenise is not built");
  const Inputs in;
  TempDir dir("killed-write");
  const std::string out = dir / "kappa.h5";
  const auto solo = solo_bytes(in, out);
  const std::string& expected = solo.rbegin()->first;
  const int split = solo.rbegin()->second;
  // The kernel kills the run (SIGXFSZ) halfway through writing its file.
  const rlim_t limit = expected.size() / 2;
  TempDir io("killed-write-io");
  const auto killed = mumodel_hardening::run_with_file_limit(command(in.args(split, out)), limit, io, true);
  ASSERT_EQ(killed.code, 128 + SIGXFSZ) << killed.err;
  const auto left = mumodel_test::temporaries_of(out);
  ASSERT_EQ(left.size(), 1u) << "the killed run should leave its temporary";
  EXPECT_TRUE(std::regex_match(fs::path(left[0]).filename().string(), std::regex(R"(\.kappa\.h5\.tmp\.[A-Za-z0-9]{6})")))
      << left[0];
  EXPECT_EQ(fs::file_size(left[0]), limit);
  EXPECT_EQ(solo.count(mumodel_test::slurp(out)), 1u) << "the earlier output was changed";
  const std::string half = mumodel_test::slurp(left[0]);

  const auto next = mumodel_test::run(command(in.args(split, out)));
  EXPECT_EQ(next.code, 0) << next.err;
  EXPECT_EQ(mumodel_test::slurp(out), expected);
  // Not removed: by its name alone it could be a live run's file.
  EXPECT_EQ(mumodel_test::slurp(left[0]), half);
}
