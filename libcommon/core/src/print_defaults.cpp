// SPDX-License-Identifier: GPL-3.0-or-later
// The three forms of --print-defaults (see print_defaults.hpp) from a parsed config's schema.
#include "mumodel/print_defaults.hpp"

#include <ostream>

namespace mumodel {

namespace {

std::string value_text(const ParamSpec& p) {
  if (p.optional && p.required) return "(required)";
  if (p.optional)
    return p.absent.is_null() ? "(optional, no default)" : "(optional; absent: " + p.absent.dump() + ")";
  if (p.value.is_null()) return p.required ? "(required)" : "(none)";
  std::string s = p.value.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string unit_text(const ParamSpec& p) { return p.unit.empty() || p.unit == "1" ? "" : p.unit; }

std::string cell(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

void table(std::ostream& os, const Config& cfg) {
  for (const ParamSpec& p : cfg.schema()) {
    const std::string u = unit_text(p);
    os << p.key << " = " << value_text(p) << (u.empty() ? "" : " [" + u + "]") << "  (" << p.allowed << ")\n";
    if (!p.doc.empty()) os << "    " << p.doc << "\n";
  }
}

void markdown(std::ostream& os, const Config& cfg) {
  os << "| key | default | unit | allowed | meaning |\n|---|---|---|---|---|\n";
  for (const ParamSpec& p : cfg.schema())
    os << "| `" << p.key << "` | " << cell(value_text(p)) << " | " << unit_text(p) << " | " << cell(p.allowed)
       << " | " << cell(p.doc) << " |\n";
}

}  // namespace

void print_defaults(std::ostream& os, const std::vector<ConfigFile>& files, DefaultsFormat format) {
  if (format == DefaultsFormat::json) {
    json all = json::object();
    for (const auto& f : files) all[f.label] = f.config->effective();
    os << all.dump(2) << "\n";
    return;
  }
  for (size_t i = 0; i < files.size(); ++i) {
    if (format == DefaultsFormat::table) {
      os << (i ? "\n" : "") << "# " << files[i].label << "\n";
      table(os, *files[i].config);
    } else {
      os << (i ? "\n" : "") << "**" << files[i].label << "**\n\n";
      markdown(os, *files[i].config);
    }
  }
}

void print_defaults(std::ostream& os, const Config& cfg, DefaultsFormat format) {
  if (format == DefaultsFormat::json) os << cfg.effective().dump(2) << "\n";
  if (format == DefaultsFormat::table) table(os, cfg);
  if (format == DefaultsFormat::markdown) markdown(os, cfg);
}

DefaultsFormat defaults_format(const std::string& name) {
  for (const auto& [n, f] : kDefaultsFormats)
    if (n == name) return f;
  return DefaultsFormat::json;  // CLI11 admits only the names above
}

DefaultsFormat defaults_format(const CommonOptions& o) { return defaults_format(o.print_format); }

}  // namespace mumodel
