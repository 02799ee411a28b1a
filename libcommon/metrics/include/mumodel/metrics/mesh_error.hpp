// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh dependency of muscle activity (Sect. 2.3.1, Eq. 16 read as a mean, docs/parameters.md reading 6):
// (1/N_RE) sum_k |alpha^RE_k - alpha^mesh_e(k)|, alpha = sum_i alpha_i kappa_i (Eq. 7).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "mumodel/kappa.hpp"
#include "mumodel/types.hpp"

namespace mumodel::metrics {

// Activation per cell: the mean of Eq. 7 over the cell's evaluation points.
std::vector<double> cell_activation(const Kappa& k, const std::vector<double>& alpha);
// Cell centres: the mean of the cell's evaluation points (the centroid for the centroid rule
// and for symmetric quadrature rules on affine cells).
MatX3 cell_centres(const Kappa& k);

// Cell of `coarse` containing point p, or -1 when outside.
using CellLocator = std::function<std::int64_t(const Vec3&)>;

struct MeshError {
  double mean = 0, max = 0;
  std::int64_t n_reference = 0, n_cells = 0;
  std::vector<double> per_reference;  // |alpha^RE_k - alpha^mesh_e(k)|
};

// `locate` empty: e(k) is the coarse cell whose centre is nearest to RE k's centre (the paper's
// nearest-neighbour search). InputError when a reference centre lies outside the coarse mesh.
MeshError mesh_error(const Kappa& reference, const Kappa& coarse, const std::vector<double>& alpha,
                     const CellLocator& locate = {});

}  // namespace mumodel::metrics
