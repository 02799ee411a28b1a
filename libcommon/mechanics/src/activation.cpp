// SPDX-License-Identifier: GPL-3.0-or-later
// Eq. 7 at fe-solve's quadrature points, with the optional conduction delay along the fibres.
#include "mumodel/mechanics/activation.hpp"

#include <algorithm>
#include <cmath>

#include "mumodel/elements.hpp"
#include "mumodel/errors.hpp"

namespace mumodel::mechanics {

void check_kappa_matches(const Kappa& k, const Mesh& mesh, const std::string& path, double tol_rel) {
  const std::string rule = fe_quadrature_name();
  const std::int64_t nq = static_cast<std::int64_t>(fe_quadrature(mesh.cell_type).weight.size());
  require_input(k.rule == rule, path + ": kappa was computed at '" + k.rule + "' points, fe-solve needs '" +
                                    rule + "' (run homogenise with the quadrature-point option)");
  require_input(k.points_per_cell == nq, path + ": kappa has " + std::to_string(k.points_per_cell) +
                                             " points per cell, fe-solve's rule has " + std::to_string(nq));
  const MatX3 pts = quadrature_points(mesh, true);
  require_input(k.size() == pts.rows(), path + ": kappa has " + std::to_string(k.size()) +
                                            " points, the mesh has " + std::to_string(pts.rows()) +
                                            " quadrature points (kappa from another mesh?)");
  const Vec3 lo = mesh.nodes.colwise().minCoeff().transpose(), hi = mesh.nodes.colwise().maxCoeff().transpose();
  const double tol = tol_rel * std::max((hi - lo).norm(), 1e-300);
  for (std::int64_t e = 0; e < pts.rows(); ++e)
    if ((pts.row(e) - k.points.row(e)).norm() > tol)
      throw InputError(path + ": kappa point " + std::to_string(e) + " is not at quadrature point " +
                       std::to_string(e) + " of the mesh (kappa from another mesh?)");
}

ActivationField::ActivationField(const Mesh& mesh, const Kappa* kappa, const Activity* activity, bool propagate,
                                 double velocity, const std::string& kappa_path, const std::string& activity_path)
    : kappa_(kappa), activity_(activity), propagate_(propagate), velocity_(velocity) {
  n_cells_ = mesh.n_cells();
  nq_ = static_cast<int>(fe_quadrature(mesh.cell_type).weight.size());
  if (!activity) {
    require_input(!kappa, kappa_path + ": kappa given without an activity file");
    return;
  }
  if (!kappa) {
    require_input(activity->n_units() == 1,
                  activity_path + ": " + std::to_string(activity->n_units()) +
                      " motor units but no kappa file; without kappa only a one-unit (spatially constant) activity works");
    require_input(!propagate, "activation.propagate needs a kappa file with arc_distance");
    return;
  }
  require_input(kappa->n_units == activity->n_units(),
                kappa_path + ": " + std::to_string(kappa->n_units) + " motor units, but " + activity_path + " has " +
                    std::to_string(activity->n_units()));
  if (propagate)
    require_input(kappa->arc_distance.size() == kappa->unit.size(),
                  kappa_path + ": activation.propagate needs the kappa dataset arc_distance (homogenise writes it)");
}

double ActivationField::unit_alpha(int unit, double t) const {
  const auto& T = activity_->time;
  if (t <= T.front()) return activity_->alpha(0, unit);
  if (t >= T.back()) return activity_->alpha(static_cast<Eigen::Index>(T.size() - 1), unit);
  const size_t i = static_cast<size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin());
  const double s = (t - T[i - 1]) / (T[i] - T[i - 1]);
  return (1.0 - s) * activity_->alpha(static_cast<Eigen::Index>(i - 1), unit) +
         s * activity_->alpha(static_cast<Eigen::Index>(i), unit);
}

std::vector<double> ActivationField::at(double t) const {
  std::vector<std::int64_t> all(static_cast<size_t>(n_cells_));
  for (std::int64_t c = 0; c < n_cells_; ++c) all[static_cast<size_t>(c)] = c;
  return at(t, all);
}

std::vector<double> ActivationField::at(double t, const std::vector<std::int64_t>& cells) const {
  const size_t nq = static_cast<size_t>(nq_);
  std::vector<double> a(cells.size() * nq, 0.0);
  if (!activity_) return a;
  if (!kappa_) {
    std::fill(a.begin(), a.end(), unit_alpha(0, t));
    return a;
  }
  const std::vector<double> alpha = propagate_ ? std::vector<double>() : activity_->at(t);
  for (size_t i = 0; i < cells.size(); ++i)
    for (size_t q = 0; q < nq; ++q) {
      const std::int64_t e = cells[i] * nq_ + static_cast<std::int64_t>(q);
      double& v = a[i * nq + q];
      if (!propagate_) {
        v = kappa_->activation(e, alpha.data());  // Eq. 7 exactly as the kappa artefact defines it
        continue;
      }
      double s = 0;
      for (std::int64_t j = kappa_->offsets[e]; j < kappa_->offsets[e + 1]; ++j)
        s += kappa_->fraction[j] * unit_alpha(kappa_->unit[j], t - kappa_->arc_distance[j] / velocity_);
      v = s;
    }
  return a;
}

}  // namespace mumodel::mechanics
