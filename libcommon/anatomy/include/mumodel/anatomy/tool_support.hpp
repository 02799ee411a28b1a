// SPDX-License-Identifier: GPL-3.0-or-later
// Small helpers the anatomy tools share: config loading, --print-defaults, required -o.
#pragma once
#include <iostream>
#include <string>

#include "mumodel/cli.hpp"
#include "mumodel/config.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/print_defaults.hpp"

namespace mumodel::anatomy {

inline Config load_config(const CommonOptions& o) {
  return o.config.empty() ? Config::empty() : Config::from_file(o.config);
}

// After reading every key: refuse unknown ones; with --print-defaults print the effective
// config and return true (the caller stops); otherwise require -o and check its folder.
inline bool finish_config(Config& cfg, const CommonOptions& o, bool needs_output = true) {
  cfg.finish();
  if (print_defaults_if_asked(cfg, o)) return true;
  if (needs_output) {
    require_input(!o.output.empty(), "-o OUT is required");
    check_output_path(o.output);
  }
  return false;
}

// Rethrows an input error of a computation with the file it concerns in front.
template <class F>
auto with_file(const std::string& path, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace mumodel::anatomy
