// SPDX-License-Identifier: GPL-3.0-or-later
// Strict JSON configuration (see config.hpp): typed, range-checked reads that name file and key.
#include "mumodel/config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "mumodel/errors.hpp"

namespace mumodel {

namespace {
std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string range_text(const Range& r) {
  bool lo = std::isfinite(r.min), hi = std::isfinite(r.max);
  if (lo && hi)
    return std::string("a number in ") + (r.min_open ? "(" : "[") + fmt(r.min) + ", " + fmt(r.max) +
           (r.max_open ? ")" : "]");
  if (lo) return std::string("a number ") + (r.min_open ? "> " : ">= ") + fmt(r.min);
  if (hi) return std::string("a number ") + (r.max_open ? "< " : "<= ") + fmt(r.max);
  return "a finite number";
}

// The range alone, for the schema's tables: "[0, 1)", ">= 2", "any finite".
std::string range_short(const Range& r) {
  const std::string t = range_text(r);
  return t == "a finite number" ? "any finite" : t.substr(t.find_first_of("[(<>"));
}

bool in_range(double v, const Range& r) {
  if (!std::isfinite(v)) return false;
  if (r.min_open ? !(v > r.min) : !(v >= r.min)) return false;
  if (r.max_open ? !(v < r.max) : !(v <= r.max)) return false;
  return true;
}

// The numbers of `j` in order when it has `shape` below `level` (0: any length), else false.
bool flatten(const json& j, const std::vector<size_t>& shape, size_t level, std::vector<double>& out) {
  if (level == shape.size()) {
    if (!j.is_number()) return false;
    out.push_back(j.get<double>());
    return true;
  }
  if (!j.is_array() || (shape[level] != 0 && j.size() != shape[level])) return false;
  for (const auto& e : j)
    if (!flatten(e, shape, level + 1, out)) return false;
  return true;
}

std::string found_text(const json& v) {
  std::string s = v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}
}  // namespace

Config::Config(json object, std::string source, std::string prefix)
    : node_(std::make_shared<Node>()), source_(std::move(source)), prefix_(std::move(prefix)) {
  if (!object.is_object()) {
    throw InputError(source_ + ": " + (prefix_.empty() ? "top level" : "key '" + prefix_ + "'") +
                     ": expected a JSON object, found " + found_text(object));
  }
  node_->in = std::move(object);
}

Config::Config(std::shared_ptr<Node> node, std::string source, std::string prefix)
    : node_(std::move(node)), source_(std::move(source)), prefix_(std::move(prefix)) {}

Config Config::from_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path + ": cannot open config file");
  std::stringstream ss;
  ss << f.rdbuf();
  json j;
  try {
    j = json::parse(ss.str());
  } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e400
    std::string what = e.what();
    auto pos = what.find("] ");
    throw InputError(path + ": malformed JSON: " + (pos == std::string::npos ? what : what.substr(pos + 2)));
  }
  return Config(std::move(j), path);
}

Config Config::empty(const std::string& source) { return Config(json::object(), source); }

std::string Config::where(const std::string& key) const {
  return source_ + ": key '" + (prefix_.empty() ? key : prefix_ + "." + key) + "'";
}

void Config::fail(const std::string& key, const std::string& expected) const {
  std::string found;
  auto it = node_->in.find(key);
  if (it != node_->in.end()) found = ", found " + found_text(*it);
  throw InputError(where(key) + ": expected " + expected + found);
}

const json* Config::lookup(const std::string& key) {
  node_->known.insert(key);
  auto it = node_->in.find(key);
  if (it == node_->in.end() || it->is_null()) return nullptr;
  return &*it;
}

void Config::declare(const std::string& key, const std::string& type, const std::string& unit,
                     const std::string& allowed, const std::string& doc, bool required) {
  ParamSpec p{key, type, json(), unit, allowed, doc, required, false, json()};
  for (auto& q : node_->specs)
    if (q.key == key) {
      if (q.type != "forms") q = std::move(p);  // a key of several forms keeps its declaration
      return;
    }
  node_->specs.push_back(std::move(p));
}

bool Config::has(const std::string& key) const {
  auto it = node_->in.find(key);
  return it != node_->in.end() && !it->is_null();
}

void Config::optional(const std::string& key, const std::string& type, const std::string& unit,
                      const std::string& allowed, const std::string& doc, const json& absent) {
  for (const auto& q : node_->specs)
    if (q.key == key) return;  // read (or declared) already
  ParamSpec p{key, type, json(), unit, allowed, doc, false, true, absent};
  node_->specs.push_back(std::move(p));
}

void Config::required_in(const std::string& key, const std::string& type, const std::string& unit,
                         const std::string& allowed, const std::string& doc) {
  for (const auto& q : node_->specs)
    if (q.key == key) return;
  ParamSpec p{key, type, json(), unit, allowed, doc, true, true, json()};
  node_->specs.push_back(std::move(p));
}

Config::Form Config::form(const std::string& key, const std::string& forms, const std::string& unit,
                          const std::string& doc) {
  declare(key, "forms", unit, forms, doc);
  const json* v = lookup(key);
  if (!v) return Form::absent;
  if (v->is_number()) return Form::number;
  if (v->is_string()) return Form::string;
  if (v->is_array()) return Form::array;
  if (v->is_object()) return Form::object;
  return Form::other;
}

double Config::number(const std::string& key, double def, Range range, const std::string& unit,
                      const std::string& doc) {
  auto v = number_optional(key, range, unit, doc);
  double x = v ? *v : def;
  node_->out[key] = x;
  declare(key, "number", unit, range_short(range), doc);
  return x;
}

double Config::number_required(const std::string& key, Range range, const std::string& unit,
                               const std::string& doc) {
  auto v = number_optional(key, range, unit, doc);
  declare(key, "number", unit, range_short(range), doc, true);
  if (!v)
    fail(key, range_text(range) + (unit.empty() || unit == "1" ? "" : " [" + unit + "]") +
                  " (required: " + doc + ")");
  node_->out[key] = *v;
  return *v;
}

std::optional<double> Config::number_optional(const std::string& key, Range range, const std::string& unit,
                                              const std::string& doc) {
  declare(key, "number", unit, range_short(range), doc);
  const json* v = lookup(key);
  if (!v) return std::nullopt;
  std::string u = unit.empty() || unit == "1" ? "" : " [" + unit + "]";
  if (!v->is_number()) fail(key, range_text(range) + u);
  double x = v->get<double>();
  if (!in_range(x, range)) fail(key, range_text(range) + u);
  node_->out[key] = x;
  return x;
}

long long Config::integer(const std::string& key, long long def, long long min, long long max,
                          const std::string& doc) {
  const json* v = lookup(key);
  long long x = def;
  const std::string expected = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  declare(key, "integer", "", expected.substr(expected.find('[')), doc);
  if (v) {
    if (v->is_number_integer() || v->is_number_unsigned()) {
      x = v->get<long long>();
    } else if (v->is_number_float() && std::isfinite(v->get<double>()) &&
               std::floor(v->get<double>()) == v->get<double>() && std::fabs(v->get<double>()) < 9e15) {
      x = static_cast<long long>(v->get<double>());
    } else {
      fail(key, expected);
    }
    if (x < min || x > max) fail(key, expected);
  }
  node_->out[key] = x;
  return x;
}

bool Config::boolean(const std::string& key, bool def, const std::string& doc) {
  const json* v = lookup(key);
  bool x = def;
  declare(key, "boolean", "", "true or false", doc);
  if (v) {
    if (!v->is_boolean()) fail(key, "true or false");
    x = v->get<bool>();
  }
  node_->out[key] = x;
  return x;
}

std::string Config::string(const std::string& key, const std::string& def,
                           const std::vector<std::string>& allowed, const std::string& doc) {
  const json* v = lookup(key);
  std::string x = def;
  std::string expected = "a string";
  if (!allowed.empty()) {
    expected = "one of";
    for (size_t i = 0; i < allowed.size(); ++i) expected += (i ? ", \"" : " \"") + allowed[i] + "\"";
  }
  declare(key, "string", "", allowed.empty() ? "any string" : expected.substr(7), doc);
  if (v) {
    if (!v->is_string()) fail(key, expected);
    x = v->get<std::string>();
    if (!allowed.empty()) {
      bool ok = false;
      for (const auto& a : allowed) ok = ok || a == x;
      if (!ok) fail(key, expected);
    }
  }
  node_->out[key] = x;
  return x;
}

std::optional<std::vector<double>> Config::numbers_optional(const std::string& key, size_t size, Range range,
                                                            const std::string& unit, const std::string& doc) {
  const json* v = lookup(key);
  std::string expected = (size ? "an array of " + std::to_string(size) + " numbers"
                               : std::string("a non-empty array of numbers"));
  expected += ", each " + range_text(range).substr(2);
  declare(
      key, "numbers", unit,
      (size ? std::to_string(size) + " numbers" : std::string("numbers")) + ", each " + range_short(range),
      doc);
  if (!unit.empty() && unit != "1") expected += " [" + unit + "]";
  if (!v) return std::nullopt;
  if (!v->is_array() || (size && v->size() != size) || v->empty()) fail(key, expected);
  std::vector<double> x;
  for (const auto& e : *v) {
    if (!e.is_number() || !in_range(e.get<double>(), range)) fail(key, expected);
    x.push_back(e.get<double>());
  }
  node_->out[key] = x;
  return x;
}

std::optional<std::vector<std::string>> Config::strings_optional(const std::string& key,
                                                                 const std::string& expected,
                                                                 const std::string& doc) {
  declare(key, "strings", "", expected, doc);
  const json* v = lookup(key);
  if (!v) return std::nullopt;
  if (!v->is_array()) fail(key, expected);
  std::vector<std::string> x;
  for (const auto& e : *v) {
    if (!e.is_string()) fail(key, expected);
    x.push_back(e.get<std::string>());
  }
  node_->out[key] = x;
  return x;
}

std::optional<std::vector<std::vector<double>>> Config::number_arrays(const std::string& key,
                                                                      const std::vector<size_t>& shape,
                                                                      const std::string& unit,
                                                                      const std::string& expected,
                                                                      const std::string& doc) {
  declare(key, "arrays", unit, expected, doc);
  const json* v = lookup(key);
  if (!v) return std::nullopt;
  if (!v->is_array()) fail(key, expected);
  std::vector<std::vector<double>> x;
  for (size_t i = 0; i < v->size(); ++i) {
    std::vector<double> e;
    if (!flatten((*v)[i], shape, 0, e))
      fail(key, expected + "; entry " + std::to_string(i + 1) + " is not one");
    x.push_back(std::move(e));
  }
  node_->out[key] = *v;
  return x;
}

std::optional<std::string> Config::string_optional(const std::string& key, const std::string& expected,
                                                   const std::string& doc) {
  declare(key, "string", "", expected, doc);
  const json* v = lookup(key);
  if (!v) return std::nullopt;
  if (!v->is_string()) fail(key, expected);
  node_->out[key] = *v;
  return v->get<std::string>();
}

std::vector<double> Config::numbers(const std::string& key, const std::vector<double>& def, size_t size,
                                    Range range, const std::string& unit, const std::string& doc) {
  auto v = numbers_optional(key, size, range, unit, doc);
  std::vector<double> x = v ? *v : def;
  node_->out[key] = x;
  return x;
}

Config Config::child(const std::string& key) {
  const json* v = lookup(key);
  std::string pre = prefix_.empty() ? key : prefix_ + "." + key;
  auto kid = std::make_shared<Node>();
  if (v) {
    if (!v->is_object()) fail(key, "a JSON object");
    kid->in = *v;
  } else {
    kid->in = json::object();
  }
  node_->kids.emplace_back(key, kid);
  bool declared = false;
  for (const auto& q : node_->specs) declared = declared || q.key == key;
  if (!declared) declare(key, "object", "", "", "");  // where its keys go in the schema
  return Config(kid, source_, pre);
}

std::vector<Config> Config::children(const std::string& key) { return children(key, json(), ""); }

std::vector<Config> Config::children(const std::string& key, const json& def, const std::string& doc) {
  const json* v = lookup(key);
  if (!v && !def.is_null()) v = &def;
  declare(key, "objects", "", "an array of JSON objects", doc);
  std::vector<Config> out;
  std::vector<std::shared_ptr<Node>> nodes;
  if (v) {
    if (!v->is_array()) fail(key, "an array of JSON objects");
    for (size_t i = 0; i < v->size(); ++i) {
      std::string pre = (prefix_.empty() ? key : prefix_ + "." + key) + "[" + std::to_string(i) + "]";
      if (!(*v)[i].is_object()) throw InputError(source_ + ": key '" + pre + "': expected a JSON object");
      auto kid = std::make_shared<Node>();
      kid->in = (*v)[i];
      nodes.push_back(kid);
      out.push_back(Config(kid, source_, pre));
    }
  }
  node_->lists.emplace_back(key, nodes);
  return out;
}

void Config::record(const std::string& key, const json& value) {
  bool declared = false;
  for (const auto& q : node_->specs) declared = declared || q.key == key;
  if (!declared) declare(key, "derived", "", "derived from the other values", "");
  node_->known.insert(key);
  node_->out[key] = value;
}

void Config::finish_node(const Node& n, const std::string& prefix) const {
  for (auto it = n.in.begin(); it != n.in.end(); ++it) {
    if (!n.known.count(it.key())) {
      std::string allowed;
      for (const auto& k : n.known) allowed += (allowed.empty() ? "" : ", ") + k;
      throw InputError(source_ + ": unknown key '" + (prefix.empty() ? it.key() : prefix + "." + it.key()) +
                       "' (known keys: " + (allowed.empty() ? "none" : allowed) + ")");
    }
  }
  for (const auto& [k, kid] : n.kids) finish_node(*kid, prefix.empty() ? k : prefix + "." + k);
  for (const auto& [k, list] : n.lists)
    for (size_t i = 0; i < list.size(); ++i)
      finish_node(*list[i], (prefix.empty() ? k : prefix + "." + k) + "[" + std::to_string(i) + "]");
}

void Config::finish() { finish_node(*node_, prefix_); }

json Config::effective_of(const Node& n) {
  json out = n.out;
  for (const auto& [k, kid] : n.kids) out[k] = effective_of(*kid);
  for (const auto& [k, list] : n.lists) {
    json arr = json::array();
    for (const auto& kid : list) arr.push_back(effective_of(*kid));
    out[k] = arr;
  }
  return out;
}

json Config::effective() const { return effective_of(*node_); }

// In reading order: an object's keys where it was taken (the "object" placeholders child()
// declares), the keys of an array's elements right after the array, each key once, as the first
// element that has it declares it.
void Config::schema_of(const Node& n, const std::string& prefix, std::vector<ParamSpec>& out) {
  for (ParamSpec p : n.specs) {
    if (p.type == "object") {
      bool read = false;
      for (const auto& [k, kid] : n.kids)
        if (k == p.key) schema_of(*kid, prefix + k + ".", out), read = true;
      if (read || !p.optional) continue;  // an optional object not read is a row of its own
    }
    auto v = n.out.find(p.key);
    if (v != n.out.end()) p.value = *v;
    if (p.type == "forms")  // given as an object: its value is the object as read
      for (const auto& [k, kid] : n.kids)
        if (k == p.key) p.value = effective_of(*kid);
    std::vector<ParamSpec> elems;
    for (const auto& [k, list] : n.lists) {
      if (k != p.key || p.type != "objects") continue;
      p.value = json::array();
      for (const auto& kid : list) {
        p.value.push_back(effective_of(*kid));
        std::vector<ParamSpec> one;
        schema_of(*kid, prefix + k + "[].", one);
        for (auto& e : one) {
          bool seen = false;
          for (const auto& q : elems) seen = seen || q.key == e.key;
          if (!seen) elems.push_back(std::move(e));
        }
      }
    }
    p.key = prefix + p.key;
    out.push_back(std::move(p));
    for (auto& e : elems) out.push_back(std::move(e));
  }
}

std::vector<ParamSpec> Config::schema() const {
  std::vector<ParamSpec> all, out;
  schema_of(*node_, prefix_.empty() ? "" : prefix_ + ".", all);
  // An optional declaration gives way to a read of the same key (in an element or an object the
  // file has), wherever the read stands.
  std::set<std::string> read;
  for (const auto& p : all)
    if (!p.optional) read.insert(p.key);
  for (auto& p : all)
    if (!p.optional || read.insert(p.key).second) out.push_back(std::move(p));
  return out;
}

}  // namespace mumodel
