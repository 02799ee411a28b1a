// SPDX-License-Identifier: GPL-3.0-or-later
// What `--print-defaults[=FORMAT]` prints: the effective config as JSON (the template to edit,
// as artefacts record it), or the schema beside it, one parameter a line with unit, allowed
// values and doc (table), or the Markdown option tables of docs/tools (markdown).
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "mumodel/cli.hpp"
#include "mumodel/config.hpp"

namespace mumodel {

enum class DefaultsFormat { json, table, markdown };
inline const std::vector<std::pair<std::string, DefaultsFormat>> kDefaultsFormats = {
    {"json", DefaultsFormat::json}, {"table", DefaultsFormat::table}, {"markdown", DefaultsFormat::markdown}};

// One config file of a tool, under the label its JSON carries when a tool reads several.
struct ConfigFile {
  std::string label;
  const Config* config;
};

// One file: JSON is its effective object. Several: JSON is {label: effective object, ...}, and
// the table and Markdown forms have one section per file.
void print_defaults(std::ostream& os, const std::vector<ConfigFile>& files, DefaultsFormat format);
void print_defaults(std::ostream& os, const Config& cfg, DefaultsFormat format);

// The format --print-defaults was given (json without a value), by name or from the options.
DefaultsFormat defaults_format(const std::string& name);
DefaultsFormat defaults_format(const CommonOptions& o);

}  // namespace mumodel
