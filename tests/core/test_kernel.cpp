// SPDX-License-Identifier: GPL-3.0-or-later
// The tool kernel in one process: the order of a run (config, print-defaults, usage, -o, run),
// the exit codes of the one error path, the command table, the stop flag and the checkpoint's
// format and fingerprint.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "mumodel/checkpoint.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/kernel.hpp"

using namespace mumodel;

namespace {

// What a kernel saw of its run.
struct Seen {
  int configured = 0, ran = 0;
  double radius = 0;
  std::string output, label;
};

class Probe : public Kernel {
 public:
  explicit Probe(Seen& seen, std::string fail = "") : seen_(seen), fail_(std::move(fail)) {}
  void declare(CLI::App& app) override { app.add_option("--fail", fail_, "input or runtime"); }
  void configure(Config& cfg, const CommonOptions&) override {
    ++seen_.configured;
    seen_.radius = cfg.number("radius", 0.5, Range::positive(), "m", "radius");
  }
  void run(RunContext& ctx) override {
    ++seen_.ran;
    seen_.output = ctx.output();
    seen_.label = ctx.label();
    if (fail_ == "input") throw InputError("bad input");
    if (fail_ == "runtime") throw RuntimeError("no convergence");
  }

 private:
  Seen& seen_;
  std::string fail_;
};

int run(std::vector<std::string> args, std::unique_ptr<Kernel> k) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return run_kernel("probe", "a probe", std::move(k), static_cast<int>(argv.size()), argv.data());
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("mumodel_kernel_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST(Kernel, RunsAfterConfigAndOutputChecks) {
  Seen seen;
  const std::string out = scratch("out.txt").string();
  EXPECT_EQ(run({"probe", "-o", out}, std::make_unique<Probe>(seen)), 0);
  EXPECT_EQ(seen.configured, 1);
  EXPECT_EQ(seen.ran, 1);
  EXPECT_EQ(seen.output, out);
  EXPECT_EQ(seen.label, "probe");
  EXPECT_DOUBLE_EQ(seen.radius, 0.5);  // the declared default
}

TEST(Kernel, MissingOutputIsBadInputBeforeAnyWork) {
  Seen seen;
  EXPECT_EQ(run({"probe"}, std::make_unique<Probe>(seen)), 2);
  EXPECT_EQ(seen.configured, 1);
  EXPECT_EQ(seen.ran, 0);
}

TEST(Kernel, PrintDefaultsNeedsNoOutputAndDoesNotRun) {
  Seen seen;
  testing::internal::CaptureStdout();
  EXPECT_EQ(run({"probe", "--print-defaults"}, std::make_unique<Probe>(seen)), 0);
  const std::string printed = testing::internal::GetCapturedStdout();
  EXPECT_EQ(seen.ran, 0);
  EXPECT_EQ(json::parse(printed), json({{"radius", 0.5}}));
}

TEST(Kernel, UnknownConfigKeyAndBadValueAreRefused) {
  const auto cfg = scratch("c.json");
  for (const std::string text : {R"({"radius": 1, "radisu": 2})", R"({"radius": -1})"}) {
    std::ofstream(cfg) << text;
    Seen seen;
    EXPECT_EQ(run({"probe", "-c", cfg.string(), "-o", scratch("o").string()}, std::make_unique<Probe>(seen)),
              2)
        << text;
    EXPECT_EQ(seen.ran, 0) << text;
  }
  std::ofstream(cfg) << R"({"radius": 2})";
  Seen seen;
  EXPECT_EQ(run({"probe", "-c", cfg.string(), "-o", scratch("o").string()}, std::make_unique<Probe>(seen)),
            0);
  EXPECT_DOUBLE_EQ(seen.radius, 2.0);
}

TEST(Kernel, ErrorsMapToExitCodes) {
  Seen a, b;
  EXPECT_EQ(run({"probe", "-o", scratch("o").string(), "--fail", "input"}, std::make_unique<Probe>(a)), 2);
  EXPECT_EQ(run({"probe", "-o", scratch("o").string(), "--fail", "runtime"}, std::make_unique<Probe>(b)), 1);
  Seen c;
  EXPECT_EQ(run({"probe", "--no-such-option"}, std::make_unique<Probe>(c)), 2);
  EXPECT_EQ(c.configured, 0);
}

TEST(Kernel, CommandTableRunsTheGivenSubcommandOnly) {
  Seen one, two;
  const std::vector<KernelEntry> table = {{"one", "first", [&] { return std::make_unique<Probe>(one); }},
                                          {"two", "second", [&] { return std::make_unique<Probe>(two); }}};
  std::vector<std::string> args = {"tool", "two", "-o", scratch("o").string()};
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  EXPECT_EQ(run_kernels("tool", "doc", table, static_cast<int>(argv.size()), argv.data()), 0);
  EXPECT_EQ(one.ran, 0);
  EXPECT_EQ(two.ran, 1);
  EXPECT_EQ(two.label, "two");
  // Exactly one subcommand is required.
  char* bare[] = {args[0].data()};
  EXPECT_EQ(run_kernels("tool", "doc", table, 1, bare), 2);
}

TEST(Kernel, StopFlagTakesTheSignalInsteadOfEndingTheProcess) {
  CommonOptions o;
  Config cfg = Config::empty();
  {
    RunContext ctx("probe", o, cfg);
    const std::atomic<int>& stop = ctx.stop();
    EXPECT_EQ(stop.load(), 0);
    std::raise(SIGTERM);  // would end the test process without the kernel's handler
    EXPECT_EQ(stop.load(), SIGTERM);
  }
  // The context's end restored the default handler; a fresh guard starts at 0.
  StopOnSignal again;
  EXPECT_EQ(StopOnSignal::flag().load(), 0);
}

// One checkpoint name in every tool: the one given, or -o's ".h5" replaced by ".checkpoint.h5".
TEST(Kernel, CheckpointPathIsGivenOrBesideTheOutput) {
  Config cfg = Config::empty();
  for (const auto& [output, given, expected] :
       std::vector<std::array<std::string, 3>>{{"out/result.h5", "", "out/result.checkpoint.h5"},
                                               {"activity.h5", "", "activity.checkpoint.h5"},
                                               {"run.out", "", "run.out.checkpoint.h5"},
                                               {"result.h5", "keep/state.h5", "keep/state.h5"}}) {
    CommonOptions o;
    o.output = output;
    const RunContext ctx("probe", o, cfg);
    EXPECT_EQ(ctx.checkpoint_path(given), expected) << output;
  }
}

TEST(Checkpoint, FingerprintNamesParametersInputHashesAndSeed) {
  const json in1 = json::array({{{"path", "a.h5"}, {"sha256", "11"}}});
  const json moved = json::array({{{"path", "b/a.h5"}, {"sha256", "11"}}});
  const json changed = json::array({{{"path", "a.h5"}, {"sha256", "22"}}});
  const json p{{"k", 1}};
  EXPECT_EQ(run_fingerprint(p, in1), run_fingerprint(p, moved));  // a moved input is the same run
  EXPECT_NE(run_fingerprint(p, in1), run_fingerprint(p, changed));
  EXPECT_NE(run_fingerprint(p, in1), run_fingerprint(json{{"k", 2}}, in1));
  EXPECT_NE(run_fingerprint(p, in1, 1), run_fingerprint(p, in1, 2));
  EXPECT_EQ(run_fingerprint(p, in1), R"({"inputs":["11"],"parameters":{"k":1}})");
}

TEST(Checkpoint, OpensOnlyItsOwnRunAndState) {
  const std::string path = scratch("state.ckpt").string();
  std::filesystem::remove(path);
  const CheckpointState state{"probe", 2};
  EXPECT_EQ(open_checkpoint(path, "fp", state), nullptr);  // none yet
  {
    ArtefactWriter w(path, kCheckpointFormat, kCheckpointVersion, Provenance::current());
    stamp_checkpoint(w, "fp", state);
    w.write("done", std::vector<std::int64_t>{1, 0}, {2});
    w.commit();
  }
  const auto r = open_checkpoint(path, "fp", state);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->integers("done", {2}), (std::vector<std::int64_t>{1, 0}));
  auto refusal = [&](const std::string& fp, const CheckpointState& s) {
    try {
      open_checkpoint(path, fp, s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal("other", state).find("checkpoint belongs to a run"), std::string::npos);
  EXPECT_NE(refusal("fp", {"probe", 3}).find("state version 2"), std::string::npos);
  EXPECT_NE(refusal("fp", {"other-tool", 2}).find("a checkpoint of probe"), std::string::npos);
}
