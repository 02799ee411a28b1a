// SPDX-License-Identifier: GPL-3.0-or-later
// The option tables of docs/tools are the tools' schema: each table between
// "<!-- options: COMMAND -->" and "<!-- end options -->" is what COMMAND prints now
// (`make docs-options` rewrites them, scripts/option_tables.py).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "run_tool.hpp"

using namespace mumodel_test;

namespace {

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  while (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

struct Table {
  std::string file, label, command;
  size_t first_line = 0;  // 1-based line of the table's first row in the file
  std::vector<std::string> rows;
};

std::vector<Table> tables_in(const std::string& path) {
  static const std::regex begin("^<!-- options(?:\\[([^\\]]+)\\])?: (.+) -->$");
  std::vector<Table> out;
  const auto lines = lines_of(slurp(path));
  for (size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (!std::regex_match(lines[i], m, begin)) continue;
    Table t{path, m[1].str(), m[2].str(), i + 2, {}};
    size_t j = i + 1;
    for (; j < lines.size() && lines[j] != "<!-- end options -->"; ++j) t.rows.push_back(lines[j]);
    EXPECT_LT(j, lines.size()) << path << ":" << i + 1 << ": no '<!-- end options -->' after the table";
    out.push_back(t);
    i = j;
  }
  return out;
}

// The rows under the line **label** of a tool that prints one table per config file (all rows
// when the marker names no label).
std::vector<std::string> section(const std::vector<std::string>& rows, const std::string& label) {
  if (label.empty()) return rows;
  const auto head = std::find(rows.begin(), rows.end(), "**" + label + "**");
  if (head == rows.end() || head + 1 == rows.end()) return {};
  auto end = head + 2;
  while (end != rows.end() && !end->empty()) ++end;
  return std::vector<std::string>(head + 2, end);
}

}  // namespace

TEST(OptionTables, DocsMatchTheSchema) {
  const std::string docs = std::string(MUMODEL_SOURCE) + "/docs/tools";
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(docs))
    if (e.path().extension() == ".md") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  size_t n = 0;
  for (const auto& f : files)
    for (const Table& t : tables_in(f)) {
      ++n;
      const RunResult r = run(bin(t.command));
      ASSERT_EQ(r.code, 0) << t.command << ": " << r.err;
      const auto want = section(lines_of(r.out), t.label);
      EXPECT_FALSE(want.empty()) << f << ": `" << t.command << "` prints no table " << t.label;
      size_t k = 0;
      while (k < want.size() && k < t.rows.size() && want[k] == t.rows[k]) ++k;
      if (k < want.size() || k < t.rows.size())
        ADD_FAILURE() << f << ":" << t.first_line + k << ": the table differs from `" << t.command
                      << "` (run `make docs-options`):\n  docs:   "
                      << (k < t.rows.size() ? t.rows[k] : "(end of table)")
                      << "\n  schema: " << (k < want.size() ? want[k] : "(end of table)");
    }
  // fe-solve, the mesh, fibre, innervation, homogenisation and activity tools at least.
  EXPECT_GE(n, 7u);
}

namespace {

// The dotted paths of a config's values (arrays are values).
void leaves(const nlohmann::json& j, const std::string& prefix, std::vector<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix + it.key();
    if (it->is_object() && !it->empty())
      leaves(*it, key + ".", out);
    else
      out.push_back(key);
  }
}

}  // namespace

// Every value --print-defaults prints as JSON has its line in the table form (`key = value`):
// nothing a tool reads escapes the schema.
TEST(OptionTables, TableFormShowsEveryValue) {
  for (const std::string tool : {"mesh box", "mesh import", "fibre-track", "innervate", "homogenise",
                                 "mu-activity", "mu-activity fibres", "emg", "metrics bite"}) {
    const RunResult js = run(bin(tool) + " --print-defaults");
    const RunResult named = run(bin(tool) + " --print-defaults=json");
    const RunResult table = run(bin(tool) + " --print-defaults=table");
    ASSERT_EQ(js.code, 0) << tool << ": " << js.err;
    ASSERT_EQ(table.code, 0) << tool << ": " << table.err;
    EXPECT_EQ(js.out, named.out) << tool;
    std::vector<std::string> keys;
    leaves(nlohmann::json::parse(js.out), "", keys);
    ASSERT_FALSE(keys.empty()) << tool;
    for (const auto& k : keys)
      EXPECT_TRUE(table.out.rfind(k + " = ", 0) == 0 || table.out.find("\n" + k + " = ") != std::string::npos)
          << tool << ": no line for '" << k << "' in\n"
          << table.out;
  }
}
