// SPDX-License-Identifier: GPL-3.0-or-later
// The tool kernel's framework: one order of steps for every tool (config, schema, print-defaults,
// output check, run) and the run context the kernels share.
#include "mumodel/kernel.hpp"

#include <iostream>

#include "mumodel/checkpoint.hpp"
#include "mumodel/errors.hpp"

namespace mumodel {

RunContext::RunContext(std::string label, const CommonOptions& options, Config& config)
    : label_(std::move(label)), options_(options), config_(config) {}

RunContext::~RunContext() = default;

Progress RunContext::progress(double total, const std::string& what) const {
  return Progress(options_.quiet, what.empty() ? label_ : what, total);
}

void RunContext::message(const std::string& line) const { Progress(options_.quiet, label_).message(line); }

void RunContext::add_input(const std::string& path) { inputs_.add_input(path); }

Provenance RunContext::provenance() const { return provenance(config_.effective()); }

Provenance RunContext::provenance(const json& parameters) const {
  Provenance p = Provenance::current(parameters);
  p.inputs = inputs_.inputs;
  return p;
}

void RunContext::check_output(const std::string& path) const {
  if (!path.empty()) check_output_path(path);
}

const std::atomic<int>& RunContext::stop() {
  if (!stop_) stop_ = std::make_unique<StopOnSignal>();
  return StopOnSignal::flag();
}

std::string RunContext::fingerprint(const json& parameters, bool with_seed) const {
  return run_fingerprint(parameters, inputs_.inputs,
                         with_seed ? std::optional<std::uint64_t>(options_.seed) : std::nullopt);
}

std::string RunContext::output_stem() const {
  const std::string& out = options_.output;
  const std::string ext = ".h5";
  const bool h5 = out.size() > ext.size() && out.compare(out.size() - ext.size(), ext.size(), ext) == 0;
  return h5 ? out.substr(0, out.size() - ext.size()) : out;
}

std::string RunContext::checkpoint_path(const std::string& given) const {
  return given.empty() ? output_stem() + ".checkpoint.h5" : given;
}

void Kernel::print_defaults(std::ostream& os, const Config& config, DefaultsFormat format) const {
  mumodel::print_defaults(os, config, format);
}

std::function<void()> attach_kernel(CLI::App& app, const std::string& label, std::shared_ptr<Kernel> kernel) {
  auto options = std::make_shared<CommonOptions>();
  add_common(app, *options, kernel->common_options(), false);
  kernel->declare(app);
  return [kernel, options, label]() {
    Config config = options->config.empty() ? Config::empty() : Config::from_file(options->config);
    kernel->configure(config, *options);
    config.finish();
    if (options->print_defaults) {
      kernel->print_defaults(std::cout, config, defaults_format(*options));
      return;
    }
    RunContext ctx(label, *options, config);
    kernel->check_usage(ctx);
    if (kernel->writes_output())
      check_output_path(options->output);  // "no output path given (-o)" when empty
    kernel->run(ctx);
  };
}

int run_kernel(const std::string& tool, const std::string& doc, std::unique_ptr<Kernel> kernel, int argc,
               char** argv) {
  std::shared_ptr<Kernel> k(std::move(kernel));
  return run_tool(tool, doc, argc, argv, [&](CLI::App& app) { return attach_kernel(app, tool, k); });
}

namespace {

// The table's subcommands on `app`, and the action that runs the one given (or `main_action`).
std::function<void()> attach_table(CLI::App& app, const std::vector<KernelEntry>& table,
                                   std::function<void()> main_action) {
  std::vector<std::pair<CLI::App*, std::function<void()>>> actions;
  for (const KernelEntry& e : table) {
    CLI::App* sub = app.add_subcommand(e.name, e.doc);
    actions.emplace_back(sub, attach_kernel(*sub, e.name, e.make()));
  }
  app.require_subcommand(main_action ? 0 : 1, 1);
  return [actions, main_action]() {
    for (const auto& [sub, action] : actions)
      if (sub->parsed()) return action();
    if (main_action) main_action();
  };
}

}  // namespace

int run_kernels(const std::string& tool, const std::string& doc, const std::vector<KernelEntry>& table,
                int argc, char** argv) {
  return run_tool(tool, doc, argc, argv, [&](CLI::App& app) { return attach_table(app, table, nullptr); });
}

int run_kernels(const std::string& tool, const std::string& doc, std::unique_ptr<Kernel> main_kernel,
                const std::vector<KernelEntry>& table, int argc, char** argv) {
  std::shared_ptr<Kernel> k(std::move(main_kernel));
  return run_tool(tool, doc, argc, argv, [&](CLI::App& app) {
    std::function<void()> main_action = attach_kernel(app, tool, k);
    return attach_table(app, table, main_action);
  });
}

}  // namespace mumodel
