// SPDX-License-Identifier: GPL-3.0-or-later
// Strict JSON configuration: every parameter declared once with default, unit, range and doc;
// unknown keys, wrong types, missing required keys and out-of-range values name file and key.
#pragma once
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace mumodel {

using json = nlohmann::json;

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // true: value must be > min (not >=)
  bool max_open = false;
  static Range at_least(double m) { return {m, std::numeric_limits<double>::infinity(), false, false}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range any() { return {}; }
};

// One declared parameter, as the reads below declare it: what `--print-defaults=table` and the
// option tables of docs/tools show. Parsing the empty config declares every parameter a tool has
// (the schema); parsing a file fills the same declarations with its values.
struct ParamSpec {
  std::string key;      // dotted path from the file's top level: "muscle.c1", "materials[].law"
  std::string type;     // number, integer, boolean, string, numbers, strings, json, objects, derived
  json value;           // the effective value (null: required or optional and absent)
  std::string unit;     // SI unit; "1" dimensionless; empty where no unit applies
  std::string allowed;  // range or choices, in the words of the error messages
  std::string doc;
  bool required = false;
  // Declared by Config::optional and not read: the key is read only when present, and the
  // effective config (and so the recorded parameters) leaves it out.
  bool optional = false;
  json absent;  // optional: what holds when the key is absent (null: nothing, no default)
};

// A view of one JSON object of a config file. Reading a key marks it as known; finish()
// refuses any key that was never read. effective() is the object with defaults filled in,
// which tools record in the artefact's `parameters` and print for --print-defaults.
class Config {
 public:
  Config(json object, std::string source, std::string prefix = "");
  // Parses a file; a missing file, malformed JSON or a non-object top level is an InputError.
  static Config from_file(const std::string& path);
  // An empty config (all defaults) standing for `source` in messages.
  static Config empty(const std::string& source = "<defaults>");

  double number(const std::string& key, double def, Range range, const std::string& unit,
                const std::string& doc);
  double number_required(const std::string& key, Range range, const std::string& unit,
                         const std::string& doc);
  long long integer(const std::string& key, long long def, long long min, long long max,
                    const std::string& doc);
  bool boolean(const std::string& key, bool def, const std::string& doc);
  std::string string(const std::string& key, const std::string& def, const std::vector<std::string>& allowed,
                     const std::string& doc);
  // A fixed-size (size > 0) or any-size (size == 0) array of numbers, each in range.
  std::vector<double> numbers(const std::string& key, const std::vector<double>& def, size_t size,
                              Range range, const std::string& unit, const std::string& doc);
  std::optional<std::vector<double>> numbers_optional(const std::string& key, size_t size, Range range,
                                                      const std::string& unit, const std::string& doc);
  // An array of strings (absent: nothing); anything else fails with `expected`, the caller's
  // words for the whole value, which its own checks (non-empty, names known) use too.
  std::optional<std::vector<std::string>> strings_optional(const std::string& key,
                                                           const std::string& expected,
                                                           const std::string& doc);
  std::optional<double> number_optional(const std::string& key, Range range, const std::string& unit,
                                        const std::string& doc);
  // An array of number arrays of one shape (absent: nothing), each entry flattened: shape {3}
  // reads points [[x, y, z], ...], {2, 3} segments [[[x, y, z], [x, y, z]], ...], {0} lists of any
  // length. Anything else fails with `expected` (the caller's words), naming the entry.
  std::optional<std::vector<std::vector<double>>> number_arrays(const std::string& key,
                                                                const std::vector<size_t>& shape,
                                                                const std::string& unit,
                                                                const std::string& expected,
                                                                const std::string& doc);
  // A string (absent: nothing); anything else fails with `expected` (the caller's words, which
  // its own checks use too).
  std::optional<std::string> string_optional(const std::string& key, const std::string& expected,
                                             const std::string& doc);
  bool has(const std::string& key) const;
  // Declares a key a reader reads only when present (so that the parameters recorded without it
  // stay as they were): the schema shows it, with what holds when it is absent (`absent`, or
  // null: no default), until a read of it declares it with its value. `key` may be a path below
  // this object: an element key of an array of objects ("parts[].name") or a key of an object
  // read only when present ("layout.axis"); a row of an element or object the file has read is
  // shown once, as read.
  void optional(const std::string& key, const std::string& type, const std::string& unit,
                const std::string& allowed, const std::string& doc, const json& absent = json());
  // As optional, for a key that an object read only when present (an array's element, an
  // optional object) must have: the schema shows it as required.
  void required_in(const std::string& key, const std::string& type, const std::string& unit,
                   const std::string& allowed, const std::string& doc);
  // A key of several forms (a point, a rule's name or an object): which one the file gives, for
  // the reader to read it with that form's read. The key is declared with `forms` (the forms in
  // the words of the error messages) and `doc`, which the form's read does not replace.
  enum class Form { absent, number, string, array, object, other };
  Form form(const std::string& key, const std::string& forms, const std::string& unit,
            const std::string& doc);
  // A nested object (created empty when absent). Call finish() on it too.
  Config child(const std::string& key);
  // Array of objects under key (empty when absent).
  std::vector<Config> children(const std::string& key);
  // Array of objects under key, `def` (an array of objects) when absent: the default elements are
  // read as if the file held them, so their keys enter the schema with unit and doc.
  std::vector<Config> children(const std::string& key, const json& def, const std::string& doc);
  // A fixed set of choices read as an enum: `names` pairs each accepted string with its value.
  template <class E>
  E choice(const std::string& key, E def, const std::vector<std::pair<std::string, E>>& names,
           const std::string& doc);
  // Records a value into effective() without reading it from the file (derived values).
  void record(const std::string& key, const json& value);

  void finish();  // throws on unknown keys, in this object and every child taken from it
  json effective() const;
  // Every parameter read so far, in reading order (an object's keys where it was taken).
  std::vector<ParamSpec> schema() const;
  const std::string& source() const { return source_; }
  std::string where(const std::string& key) const;  // "file: key 'a.b'"
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;

 private:
  struct Node {
    json in;
    json out = json::object();
    std::set<std::string> known;
    std::vector<ParamSpec> specs;  // keys local to this object, first declaration's position
    std::vector<std::pair<std::string, std::shared_ptr<Node>>> kids;                // objects
    std::vector<std::pair<std::string, std::vector<std::shared_ptr<Node>>>> lists;  // arrays of objects
  };
  Config(std::shared_ptr<Node> node, std::string source, std::string prefix);
  static json effective_of(const Node& n);
  static void schema_of(const Node& n, const std::string& prefix, std::vector<ParamSpec>& out);
  void declare(const std::string& key, const std::string& type, const std::string& unit,
               const std::string& allowed, const std::string& doc, bool required = false);
  void finish_node(const Node& n, const std::string& prefix) const;
  const json* lookup(const std::string& key);
  std::shared_ptr<Node> node_;
  std::string source_;
  std::string prefix_;
};

// The name of an enum value in a choice table (the inverse of Config::choice).
template <class E>
const std::string& name_of(E value, const std::vector<std::pair<std::string, E>>& names) {
  for (const auto& [n, v] : names)
    if (v == value) return n;
  static const std::string none = "?";
  return none;
}

template <class E>
E Config::choice(const std::string& key, E def, const std::vector<std::pair<std::string, E>>& names,
                 const std::string& doc) {
  std::vector<std::string> allowed;
  for (const auto& [n, v] : names) allowed.push_back(n);
  const std::string s = string(key, name_of(def, names), allowed, doc);
  for (const auto& [n, v] : names)
    if (n == s) return v;
  return def;  // not reached: string() refused any other name
}

}  // namespace mumodel
