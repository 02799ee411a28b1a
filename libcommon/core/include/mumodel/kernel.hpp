// SPDX-License-Identifier: GPL-3.0-or-later
// The tool kernel: what every tool and subcommand is. A Kernel declares its options and inputs,
// reads its config section (the parameters' schema) and runs; the framework around it does the
// rest once for all (docs/writing-a-tool.md): the config file, --print-defaults, the -o check,
// the one error path, and a RunContext that owns progress, the stop flag, the checkpoint's
// fingerprint and the provenance of the outputs. A tool's main() is an explicit table of kernels.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "mumodel/artefact.hpp"
#include "mumodel/cli.hpp"
#include "mumodel/config.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/print_defaults.hpp"
#include "mumodel/stop_signal.hpp"

namespace mumodel {

// What one run of a kernel has: the common options, the config (read and finished), the inputs
// its outputs record, progress, the stop flag and the checkpoint's fingerprint.
class RunContext {
 public:
  RunContext(std::string label, const CommonOptions& options, Config& config);
  ~RunContext();

  const CommonOptions& options() const { return options_; }
  const std::string& output() const { return options_.output; }
  std::uint64_t seed() const { return options_.seed; }
  bool quiet() const { return options_.quiet; }
  Config& config() { return config_; }
  const Config& config() const { return config_; }
  const std::string& label() const { return label_; }  // "innervate", "box": messages' prefix

  // Progress lines on stderr prefixed with `what` (the label by default); silent with --quiet.
  Progress progress(double total = 0.0, const std::string& what = "") const;
  void message(const std::string& line) const;  // one line unless --quiet

  // An input of the outputs, recorded with its SHA-256 (hashed now).
  void add_input(const std::string& path);
  const json& inputs() const { return inputs_.inputs; }
  // The provenance of this run's outputs: the effective config (with what was recorded into it)
  // or the given parameters, and the inputs added so far.
  Provenance provenance() const;
  Provenance provenance(const json& parameters) const;

  // An output besides -o (a CSV, a plot): refused now, before any work, when it cannot be written.
  void check_output(const std::string& path) const;

  // The stop flag: from the first call on, SIGINT and SIGTERM set it (to the signal's number)
  // instead of ending the process, until the run ends. The kernel looks at it between steps.
  const std::atomic<int>& stop();
  // The fingerprint of this run for its checkpoint (checkpoint.hpp): the parameters, the inputs
  // added so far and, when the result depends on it, the seed.
  std::string fingerprint(const json& parameters, bool with_seed) const;
  // -o without its ".h5": the name the outputs beside it start with (result.h5 -> result).
  std::string output_stem() const;
  // Where the checkpoint goes: `given` (a config key or option), or by default the output stem +
  // ".checkpoint.h5" (result.h5 -> result.checkpoint.h5): one name in every tool.
  std::string checkpoint_path(const std::string& given) const;

 private:
  std::string label_;
  const CommonOptions& options_;
  Config& config_;
  Provenance inputs_;
  std::unique_ptr<StopOnSignal> stop_;
};

class Kernel {
 public:
  virtual ~Kernel() = default;
  // The common options this kernel takes (cli.hpp) and whether it writes the artefact -o names.
  virtual unsigned common_options() const { return kAllCommon; }
  virtual bool writes_output() const { return true; }
  // Its own options and inputs, on the app or subcommand it runs as.
  virtual void declare(CLI::App& app) = 0;
  // Reads every parameter from the config (also for --print-defaults, where the run ends after
  // this): the place to take command-line overrides into the settings and record them.
  virtual void configure(Config& config, const CommonOptions& options) {
    (void)config;
    (void)options;
  }
  // What --print-defaults prints; a kernel reading several config files says so here.
  virtual void print_defaults(std::ostream& os, const Config& config, DefaultsFormat format) const;
  // The command line's own checks (an input given, options that exclude each other), before -o is
  // checked: a tool names a missing input first.
  virtual void check_usage(const RunContext& ctx) const { (void)ctx; }
  // The work, after the config is finished and -o checked: read inputs, call the library, write.
  virtual void run(RunContext& ctx) = 0;
};

using KernelFactory = std::function<std::unique_ptr<Kernel>()>;

// One row of a tool's command table (samtools' bamtk.c).
struct KernelEntry {
  std::string name;
  std::string doc;
  KernelFactory make;
};

// A tool that is one kernel.
int run_kernel(const std::string& tool, const std::string& doc, std::unique_ptr<Kernel> kernel, int argc,
               char** argv);
// A tool made of subcommands, exactly one of which is given.
int run_kernels(const std::string& tool, const std::string& doc, const std::vector<KernelEntry>& table,
                int argc, char** argv);
// A tool whose command without a subcommand is `main_kernel`, beside the subcommands of `table`.
int run_kernels(const std::string& tool, const std::string& doc, std::unique_ptr<Kernel> main_kernel,
                const std::vector<KernelEntry>& table, int argc, char** argv);
// Declares `kernel` on `app` and returns the action that runs it there: for tools that combine
// kernels with their own command-line structure (a default command beside subcommands).
std::function<void()> attach_kernel(CLI::App& app, const std::string& label, std::shared_ptr<Kernel> kernel);

}  // namespace mumodel
