// SPDX-License-Identifier: GPL-3.0-or-later
// Interrupted runs: SIGKILL mid-run then --resume gives the bytes of an uninterrupted
// run; SIGTERM stops cleanly, keeps the checkpoint and leaves no partial artefact.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>

#include "helpers.hpp"

using mumodel::json;
using mumodel_test::exists;
using mumodel_test::slurp;
using mumodel_test::spawn;
using mumodel_test::wait_exit;
using mumodel_test::wait_for_file;

namespace {
// Long enough that a checkpoint is written well before the end (60 units over 1.2 s of drive).
json long_config() {
  return {
      {"pool", {{"units", 60}}},
      {"protocol",
       {{"drive", json::array({json::array({0.0, 0.0}), json::array({0.6, 0.6}), json::array({1.2, 0.0})})}}},
      {"checkpoint", {{"every_units", 3}}}};
}
}  // namespace

TEST(ActivityCheckpoint, ResumeAfterSigkillGivesIdenticalBytes) {
  mumodel_test::TempDir dir("act-kill");
  const std::string cfg = activity_test::write_json(dir, "c.json", long_config());
  const std::string ref = dir / "ref.h5", out = dir / "out.h5", ckpt = dir / "out.checkpoint.h5";
  // The output path is part of the recorded command, so the reference is made under the same name.
  auto r = mumodel_test::run(activity_test::tool() + " -q --threads 1 --config " + cfg + " -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  std::rename(out.c_str(), ref.c_str());

  const pid_t pid = spawn({activity_test::tool(), "-q", "--threads", "1", "--config", cfg, "-o", out});
  const bool appeared = wait_for_file(pid, ckpt);
  kill(pid, SIGKILL);
  const int code = wait_exit(pid);
  ASSERT_TRUE(appeared) << "the run ended before its first checkpoint";
  ASSERT_EQ(code, 128 + SIGKILL);
  EXPECT_FALSE(exists(out));

  r = mumodel_test::run(activity_test::tool() + " --resume --threads 2 --config " + cfg + " -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("from the checkpoint"), std::string::npos) << r.err;
  EXPECT_TRUE(slurp(out) == slurp(ref)) << "resumed run differs from the uninterrupted one";
  EXPECT_FALSE(exists(ckpt));  // removed once the artefact is written
}

TEST(ActivityCheckpoint, SigtermStopsCleanlyAndKeepsTheCheckpoint) {
  mumodel_test::TempDir dir("act-term");
  const std::string cfg = activity_test::write_json(dir, "c.json", long_config());
  const std::string out = dir / "out.h5", ckpt = dir / "out.checkpoint.h5";
  const pid_t pid = spawn({activity_test::tool(), "-q", "--threads", "1", "--config", cfg, "-o", out});
  const bool appeared = wait_for_file(pid, ckpt);
  kill(pid, SIGTERM);
  const int code = wait_exit(pid);
  ASSERT_TRUE(appeared) << "the run ended before its first checkpoint";
  EXPECT_EQ(code, 1);
  EXPECT_FALSE(exists(out));
  EXPECT_TRUE(mumodel_test::temporaries_of(out).empty());
  EXPECT_TRUE(exists(ckpt));

  // A checkpoint of another configuration is refused rather than mixed in.
  json other = long_config();
  other["recruitment"] = {{"min_rate", 8.0}};
  auto r = activity_test::run_config(activity_test::write_json(dir, "o.json", other), out, "--resume");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(exists(out));

  r = activity_test::run_config(cfg, out, "--resume");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string resumed = dir / "resumed.h5";
  std::rename(out.c_str(), resumed.c_str());
  ASSERT_EQ(activity_test::run_config(cfg, out).code, 0);
  EXPECT_TRUE(slurp(resumed) == slurp(out)) << "resumed run differs from the uninterrupted one";
}
