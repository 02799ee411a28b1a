// SPDX-License-Identifier: GPL-3.0-or-later
// The scaffolds artefact (Eq. 8 output): seeds, CSR points, seed positions.
#include <cmath>

#include "mumodel/errors.hpp"
#include "mumodel/scaffolds.hpp"

namespace mumodel {
namespace {

// An optional per-scaffold index into a list of names stored as a comma-separated attribute.
void check_labels(const std::vector<std::int64_t>& index, const std::vector<std::string>& names,
                  std::int64_t n, const std::string& source, const std::string& dataset,
                  const std::string& attr, const std::string& what) {
  if (index.empty() && names.empty()) return;
  if (static_cast<std::int64_t>(index.size()) != n)
    throw InputError(source + ": dataset '" + dataset + "': expected " + std::to_string(n) + " entries");
  for (std::int64_t k = 0; k < n; ++k)
    if (index[k] < 0 || index[k] >= static_cast<std::int64_t>(names.size()))
      throw InputError(source + ": dataset '" + dataset + "': entry " + std::to_string(k) +
                       " is not one of the " + std::to_string(names.size()) + " " + what + " of attribute '" +
                       attr + "'");
  for (const auto& name : names)
    if (name.empty() || name.find(',') != std::string::npos)
      throw InputError(source + ": attribute '" + attr + "': names must be non-empty and free of commas");
}

}  // namespace

void validate_scaffolds(const Scaffolds& s, const std::string& source) {
  const std::int64_t n = s.size();
  if (n == 0) throw InputError(source + ": no scaffolds");
  if (s.dim != 2 && s.dim != 3) throw InputError(source + ": attribute 'dim' must be 2 or 3");
  if (static_cast<std::int64_t>(s.offsets.size()) != n + 1)
    throw InputError(source + ": dataset 'offsets': " + std::to_string(s.offsets.size()) +
                     " entries, expected " + std::to_string(n + 1));
  if (s.offsets[0] != 0 || s.offsets[n] != s.points.rows())
    throw InputError(source + ": dataset 'offsets': must start at 0 and end at the number of points");
  for (std::int64_t k = 0; k < n; ++k)
    if (s.offsets[k + 1] <= s.offsets[k])
      throw InputError(source + ": dataset 'offsets': scaffold " + std::to_string(k) + " has no points");
  if (static_cast<std::int64_t>(s.seed_index.size()) != n)
    throw InputError(source + ": dataset 'seed_index': expected " + std::to_string(n) + " entries");
  for (std::int64_t k = 0; k < n; ++k)
    if (s.seed_index[k] < 0 || s.seed_index[k] >= s.offsets[k + 1] - s.offsets[k])
      throw InputError(source + ": dataset 'seed_index': entry " + std::to_string(k) + " out of range");
  if (!s.seeds.allFinite())
    throw InputError(source + ": dataset 'seeds': non-finite coordinates (NaN or infinity)");
  if (!s.points.allFinite())
    throw InputError(source + ": dataset 'points': non-finite coordinates (NaN or infinity)");
  check_labels(s.seed_plane, s.seed_plane_names, n, source, "seed_plane", "seed_planes", "planes");
  check_labels(s.seed_set, s.seed_set_names, n, source, "seed_set", "seed_sets", "cell sets");
}

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t a = 0;
  for (std::size_t b; (b = s.find(',', a)) != std::string::npos; a = b + 1) out.push_back(s.substr(a, b - a));
  out.push_back(s.substr(a));
  return out;
}

}  // namespace

void write_scaffolds(const std::string& path, const Scaffolds& s, const Provenance& prov) {
  validate_scaffolds(s, path);
  ArtefactWriter w(path, kScaffoldsFormat, kScaffoldsVersion, prov);
  w.attribute("/", "dim", static_cast<std::int64_t>(s.dim));
  w.write("seeds", s.seeds.data(), {static_cast<std::uint64_t>(s.seeds.rows()), 3}, "m");
  w.write("offsets", s.offsets, {s.offsets.size()});
  w.write("points", s.points.data(), {static_cast<std::uint64_t>(s.points.rows()), 3}, "m");
  w.write("seed_index", s.seed_index, {s.seed_index.size()});
  if (!s.seed_plane.empty()) {
    w.write("seed_plane", s.seed_plane, {s.seed_plane.size()});
    w.attribute("/", "seed_planes", join(s.seed_plane_names));
  }
  if (!s.seed_set.empty()) {
    w.write("seed_set", s.seed_set, {s.seed_set.size()});
    w.attribute("/", "seed_sets", join(s.seed_set_names));
  }
  w.commit();
}

Scaffolds read_scaffolds(const std::string& path) {
  ArtefactReader r(path, kScaffoldsFormat, kScaffoldsVersion);
  Scaffolds s;
  s.dim = static_cast<int>(r.attr_int("/", "dim"));
  auto seeds = r.doubles("seeds", {-1, 3});
  s.seeds = Eigen::Map<MatX3>(seeds.data(), static_cast<Eigen::Index>(seeds.size() / 3), 3);
  s.offsets = r.integers("offsets", {static_cast<long long>(s.seeds.rows()) + 1});
  auto pts = r.doubles("points", {-1, 3});
  s.points = Eigen::Map<MatX3>(pts.data(), static_cast<Eigen::Index>(pts.size() / 3), 3);
  s.seed_index = r.integers("seed_index", {static_cast<long long>(s.seeds.rows())});
  if (r.has("seed_plane")) {
    s.seed_plane = r.integers("seed_plane", {static_cast<long long>(s.seeds.rows())});
    if (!r.has_attr("/", "seed_planes"))
      r.fail("seed_plane", "needs the attribute 'seed_planes' naming the planes");
    s.seed_plane_names = split(r.attr_string("/", "seed_planes"));
  }
  if (r.has("seed_set")) {
    s.seed_set = r.integers("seed_set", {static_cast<long long>(s.seeds.rows())});
    if (!r.has_attr("/", "seed_sets"))
      r.fail("seed_set", "needs the attribute 'seed_sets' naming the cell sets");
    s.seed_set_names = split(r.attr_string("/", "seed_sets"));
  }
  validate_scaffolds(s, path);
  return s;
}

}  // namespace mumodel
