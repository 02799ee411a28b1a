// SPDX-License-Identifier: GPL-3.0-or-later
// The kappa artefact (Eq. 13 output): sparse motor-unit volume fractions at evaluation points.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mumodel/errors.hpp"
#include "mumodel/kappa.hpp"

namespace mumodel {

double Kappa::activation(std::int64_t e, const double* alpha) const {
  double a = 0;
  for (auto j = offsets[static_cast<size_t>(e)]; j < offsets[static_cast<size_t>(e) + 1]; ++j)
    a += fraction[static_cast<size_t>(j)] * alpha[unit[static_cast<size_t>(j)]];
  return a;
}

namespace {

// The offsets of points [first, first + n) of a kappa with nnz fractions (offsets[0] where the
// block's fractions start): non-decreasing and within the fractions.
void check_offsets(const std::vector<std::int64_t>& offsets, std::int64_t first, std::int64_t nnz,
                   const std::string& source) {
  for (size_t e = 0; e + 1 < offsets.size(); ++e)
    if (offsets[e + 1] < offsets[e] || offsets[e + 1] > nnz)
      throw InputError(source + ": dataset 'offsets': entry " +
                       std::to_string(first + static_cast<std::int64_t>(e) + 1) +
                       " is decreasing or past the number of fractions");
}

// The checks of every point of a block starting at point `first`, whose offsets are the whole
// kappa's (unit, fraction and arc_distance hold the block's fractions only).
void validate_rows(const Kappa& k, std::int64_t first, std::int64_t nnz, const std::string& source) {
  if (!k.points.allFinite()) throw InputError(source + ": dataset 'points': non-finite coordinates");
  check_offsets(k.offsets, first, nnz, source);
  const std::int64_t base = k.offsets.front();
  for (std::int64_t e = 0; e < k.size(); ++e) {
    double sum = 0;
    for (auto j = k.offsets[e]; j < k.offsets[e + 1]; ++j) {
      auto u = k.unit[static_cast<size_t>(j - base)];
      double f = k.fraction[static_cast<size_t>(j - base)];
      if (u < 0 || u >= k.n_units) throw InputError(source + ": dataset 'unit': entry out of range");
      if (!(f >= 0 && f <= 1)) throw InputError(source + ": dataset 'fraction': value outside [0, 1]");
      sum += f;
    }
    if (k.offsets[e + 1] > k.offsets[e] && std::fabs(sum - 1) > 1e-9)
      throw InputError(source + ": dataset 'fraction': point " + std::to_string(first + e) + " sums to " +
                       std::to_string(sum) + ", expected 1");
  }
  for (double d : k.arc_distance)
    if (!(d >= 0) || !std::isfinite(d))
      throw InputError(source + ": dataset 'arc_distance': negative or non-finite");
}

// Appends point e of `from` (whose offsets may start anywhere: a block's are the file's) to `to`,
// all but its coordinates.
void append_point(Kappa& to, const Kappa& from, Eigen::Index e) {
  to.count.push_back(from.count[static_cast<size_t>(e)]);
  const auto lo = static_cast<size_t>(from.offsets[e] - from.offsets.front());
  const auto hi = static_cast<size_t>(from.offsets[e + 1] - from.offsets.front());
  to.unit.insert(to.unit.end(), from.unit.begin() + lo, from.unit.begin() + hi);
  to.fraction.insert(to.fraction.end(), from.fraction.begin() + lo, from.fraction.begin() + hi);
  if (!from.arc_distance.empty())
    to.arc_distance.insert(to.arc_distance.end(), from.arc_distance.begin() + lo,
                           from.arc_distance.begin() + hi);
  to.offsets.push_back(static_cast<std::int64_t>(to.unit.size()));
}

// What a kappa of n points must satisfy before its points are looked at.
void validate_header(const Kappa& k, std::int64_t n, const std::string& source) {
  if (k.n_units <= 0) throw InputError(source + ": attribute 'n_units' must be > 0");
  if (n == 0) throw InputError(source + ": no evaluation points");
  if (k.points_per_cell <= 0 || n % k.points_per_cell != 0)
    throw InputError(source + ": attribute 'points_per_cell' does not divide the number of points");
}

}  // namespace

void validate_kappa(const Kappa& k, const std::string& source) {
  const std::int64_t n = k.size();
  validate_header(k, n, source);
  if (static_cast<std::int64_t>(k.offsets.size()) != n + 1 || k.offsets[0] != 0 ||
      k.offsets[n] != static_cast<std::int64_t>(k.unit.size()))
    throw InputError(source + ": dataset 'offsets': expected " + std::to_string(n + 1) +
                     " non-decreasing entries from 0 to the number of fractions");
  if (k.fraction.size() != k.unit.size())
    throw InputError(source + ": datasets 'unit' and 'fraction' differ in length");
  if (static_cast<std::int64_t>(k.count.size()) != n)
    throw InputError(source + ": dataset 'count': expected " + std::to_string(n) + " entries");
  if (!k.arc_distance.empty() && k.arc_distance.size() != k.unit.size())
    throw InputError(source + ": dataset 'arc_distance': expected one entry per fraction");
  validate_rows(k, 0, static_cast<std::int64_t>(k.unit.size()), source);
}

void write_kappa(const std::string& path, const Kappa& k, const Provenance& prov) {
  validate_kappa(k, path);
  ArtefactWriter w(path, kKappaFormat, kKappaVersion, prov);
  w.attribute("/", "n_units", static_cast<std::int64_t>(k.n_units));
  w.attribute("/", "rule", k.rule);
  w.attribute("/", "points_per_cell", k.points_per_cell);
  w.write("points", k.points.data(), {static_cast<std::uint64_t>(k.points.rows()), 3}, "m");
  w.write("offsets", k.offsets, {k.offsets.size()});
  w.write("unit", k.unit, {k.unit.size()});
  w.write("fraction", k.fraction, {k.fraction.size()}, "1");
  w.write("count", k.count, {k.count.size()});
  if (!k.arc_distance.empty()) w.write("arc_distance", k.arc_distance, {k.arc_distance.size()}, "m");
  w.commit();
}

Kappa read_kappa(const std::string& path) { return KappaReader(path).read(nullptr); }

KappaReader::KappaReader(const std::string& path) : r_(path, kKappaFormat, kKappaVersion) {
  head_.n_units = static_cast<int>(r_.attr_int("/", "n_units"));
  head_.rule = r_.attr_string("/", "rule");
  head_.points_per_cell = r_.attr_int("/", "points_per_cell");
  // Each dataset's shape and type, in the order read_kappa always checked them.
  r_.doubles_rows("points", {-1, 3}, 0, 0);
  n_ = static_cast<std::int64_t>(r_.shape("points")[0]);
  const auto n = static_cast<long long>(n_);
  r_.integers_rows("offsets", {n + 1}, 0, 0);
  r_.integers_rows("unit", {-1}, 0, 0);
  nnz_ = static_cast<std::int64_t>(r_.shape("unit")[0]);
  r_.doubles_rows("fraction", {static_cast<long long>(nnz_)}, 0, 0);
  r_.integers_rows("count", {n}, 0, 0);
  arc_ = r_.has("arc_distance");
  if (arc_) r_.doubles_rows("arc_distance", {static_cast<long long>(nnz_)}, 0, 0);
  validate_header(head_, n_, path);
  if (r_.integers_rows("offsets", {n + 1}, 0, 1)[0] != 0 ||
      r_.integers_rows("offsets", {n + 1}, n_, 1)[0] != nnz_)
    throw InputError(path + ": dataset 'offsets': expected " + std::to_string(n + 1) +
                     " non-decreasing entries from 0 to the number of fractions");
}

Kappa KappaReader::read(const std::vector<std::int64_t>* cells, const Block& each) const {
  const std::string& path = r_.path();
  const std::int64_t ppc = head_.points_per_cell, n_cells = n_ / ppc;
  // The wanted cells by increasing index, with where each goes.
  std::vector<std::pair<std::int64_t, size_t>> want;
  if (cells)
    for (size_t i = 0; i < cells->size(); ++i) {
      if ((*cells)[i] < 0 || (*cells)[i] >= n_cells)
        throw std::logic_error(path + ": a cell beyond the kappa's");
      want.emplace_back((*cells)[i], i);
    }
  std::sort(want.begin(), want.end());
  Kappa kept = head_;
  kept.offsets = {0};
  std::vector<double> pts;
  size_t next = 0;
  // Blocks of whole cells, of about 2^16 points: a few MiB whatever the file's size.
  const std::int64_t block = ppc * std::max<std::int64_t>(1, (std::int64_t{1} << 16) / ppc);
  const long long n = static_cast<long long>(n_), nnz = static_cast<long long>(nnz_);
  for (std::int64_t b = 0; b < n_; b += block) {
    const auto nb = static_cast<std::uint64_t>(std::min(block, n_ - b));
    const auto first = static_cast<std::uint64_t>(b);
    Kappa k = head_;
    auto p = r_.doubles_rows("points", {n, 3}, first, nb);
    k.points = Eigen::Map<MatX3>(p.data(), static_cast<Eigen::Index>(nb), 3);
    k.offsets = r_.integers_rows("offsets", {n + 1}, first, nb + 1);
    check_offsets(k.offsets, b, nnz_, path);  // before the fractions they point at are read
    const auto j0 = static_cast<std::uint64_t>(k.offsets.front()),
               nj = static_cast<std::uint64_t>(k.offsets.back()) - j0;
    for (auto u : r_.integers_rows("unit", {nnz}, j0, nj)) k.unit.push_back(static_cast<std::int32_t>(u));
    k.fraction = r_.doubles_rows("fraction", {nnz}, j0, nj);
    k.count = r_.integers_rows("count", {n}, first, nb);
    if (arc_) k.arc_distance = r_.doubles_rows("arc_distance", {nnz}, j0, nj);
    validate_rows(k, b, nnz_, path);
    if (each) each(k, b);
    // This block's wanted cells (all of them without a list).
    const std::int64_t c0 = b / ppc, c1 = (b + static_cast<std::int64_t>(nb)) / ppc;
    for (std::int64_t c = c0; c < c1; ++c) {
      if (cells) {
        if (next == want.size() || want[next].first != c) continue;
        ++next;
      }
      for (std::int64_t e = (c - c0) * ppc; e < (c - c0 + 1) * ppc; ++e) {
        for (int a = 0; a < 3; ++a) pts.push_back(k.points(e, a));
        append_point(kept, k, e);
      }
    }
  }
  kept.points = Eigen::Map<MatX3>(pts.data(), static_cast<Eigen::Index>(pts.size() / 3), 3);
  bool in_order = true;
  for (size_t i = 0; i < want.size() && in_order; ++i) in_order = want[i].second == i;
  if (in_order) return kept;
  // The cells in the order asked for.
  Kappa out = head_;
  out.points.resize(kept.points.rows(), 3);
  out.offsets = {0};
  std::vector<size_t> sorted_at(want.size());
  for (size_t s = 0; s < want.size(); ++s) sorted_at[want[s].second] = s;
  for (size_t i = 0; i < want.size(); ++i)
    for (std::int64_t q = 0; q < ppc; ++q) {
      const auto from = static_cast<Eigen::Index>(sorted_at[i] * ppc + q),
                 to = static_cast<Eigen::Index>(i * ppc + q);
      out.points.row(to) = kept.points.row(from);
      append_point(out, kept, from);
    }
  return out;
}

}  // namespace mumodel
