// SPDX-License-Identifier: GPL-3.0-or-later
// The kappa artefact (mumodel.kappa): motor-unit volume fractions kappa_i (Eq. 13) at
// evaluation points (cell centroids or fe-solve's quadrature points), sparse as CSR.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "mumodel/artefact.hpp"
#include "mumodel/types.hpp"

namespace mumodel {

inline constexpr const char* kKappaFormat = "mumodel.kappa";
inline constexpr int kKappaVersion = 1;

struct Kappa {
  int n_units = 0;
  std::string rule;                   // "centroid" or fe_quadrature_name()
  std::int64_t points_per_cell = 1;   // evaluation point e lies in cell e / points_per_cell
  MatX3 points;                       // n_eval x 3 [m]
  std::vector<std::int64_t> offsets;  // n_eval + 1
  std::vector<std::int32_t> unit;     // nnz, 0-based
  std::vector<double> fraction;       // nnz, each row sums to 1 (or is empty)
  std::vector<std::int64_t> count;    // n_eval: micro points that voted for the point
  // Optional (empty when absent), nnz: mean distance along the fibre from the scaffold's middle
  // (its neuromuscular junction) of the micro points of that unit voting here [m]; fe-solve's
  // propagating option delays activation by arc_distance / conduction velocity.
  std::vector<double> arc_distance;

  std::int64_t size() const { return points.rows(); }
  // alpha_m at evaluation point e for unit activities alpha (Eq. 7).
  double activation(std::int64_t e, const double* alpha) const;
};

void validate_kappa(const Kappa& k, const std::string& source);
void write_kappa(const std::string& path, const Kappa& k, const Provenance& prov);
Kappa read_kappa(const std::string& path);

// A kappa artefact read block by block, so that one process of a distributed run keeps the
// points of its own cells and never holds the whole file. Every point is validated as
// read_kappa does (the same messages), so every process refuses the same file alike.
class KappaReader {
 public:
  explicit KappaReader(const std::string& path);  // the attributes and every dataset's shape
  // n_units, rule and points_per_cell (no points), and whether arc_distance is stored.
  const Kappa& header() const { return head_; }
  bool has_arc_distance() const { return arc_; }
  std::int64_t n_points() const { return n_; }
  // The points of `cells` (points_per_cell each), in that order; nullptr: every point.
  // `each` sees every block as it is read: its points, with the file's offsets (offsets[0] is
  // where the block's fractions start), and the index of its first point.
  using Block = std::function<void(const Kappa& block, std::int64_t first_point)>;
  Kappa read(const std::vector<std::int64_t>* cells, const Block& each = {}) const;

 private:
  ArtefactReader r_;
  Kappa head_;
  std::int64_t n_ = 0, nnz_ = 0;
  bool arc_ = false;
};

}  // namespace mumodel
