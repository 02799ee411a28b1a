// SPDX-License-Identifier: GPL-3.0-or-later
// Eq. 7 at fe-solve's quadrature points, with the optional conduction delay along the fibres, or
// alpha_m read at those points (the fibre-resolved model's point activation).
#include "mumodel/mechanics/activation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mumodel/elements.hpp"
#include "mumodel/errors.hpp"

namespace mumodel::mechanics {

void check_kappa_header(const Kappa& k, std::int64_t n_points, const Mesh& mesh, const std::string& path) {
  const std::string rule = fe_quadrature_name();
  const std::int64_t nq = static_cast<std::int64_t>(fe_quadrature(mesh.cell_type).weight.size());
  require_input(k.rule == rule, path + ": kappa was computed at '" + k.rule + "' points, fe-solve needs '" +
                                    rule + "' (run homogenise with the quadrature-point option)");
  require_input(k.points_per_cell == nq, path + ": kappa has " + std::to_string(k.points_per_cell) +
                                             " points per cell, fe-solve's rule has " + std::to_string(nq));
  require_input(n_points == mesh.n_cells() * nq,
                path + ": kappa has " + std::to_string(n_points) + " points, the mesh has " +
                    std::to_string(mesh.n_cells() * nq) + " quadrature points (kappa from another mesh?)");
}

KappaPoints::KappaPoints(const Mesh& mesh, const std::string& path, double tol_rel)
    : mesh_(mesh), path_(path) {
  const Vec3 lo = mesh.nodes.colwise().minCoeff().transpose(), hi = mesh.nodes.colwise().maxCoeff().transpose();
  tol_ = tol_rel * std::max((hi - lo).norm(), 1e-300);
}

void KappaPoints::operator()(const Kappa& block, std::int64_t first) const {
  const auto& rule = fe_quadrature(mesh_.cell_type);
  const auto nq = static_cast<std::int64_t>(rule.xi.size());
  for (std::int64_t i = 0; i < block.size(); ++i) {
    const std::int64_t e = first + i;
    const Vec3 x = mesh_.map_point(e / nq, rule.xi[static_cast<size_t>(e % nq)].data());
    if ((x.transpose() - block.points.row(i)).norm() > tol_)
      throw InputError(path_ + ": kappa point " + std::to_string(e) + " is not at quadrature point " +
                       std::to_string(e) + " of the mesh (kappa from another mesh?)");
  }
}

void check_activation_inputs(const Kappa* kappa, bool has_arc, const Activity* activity, bool propagate,
                             const std::string& kappa_path, const std::string& activity_path) {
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
    require_input(
        has_arc,
        kappa_path + ": activation.propagate needs the kappa dataset arc_distance (homogenise writes it)");
}

ActivationField::ActivationField(const Mesh& mesh, const Kappa* kappa, const Activity* activity,
                                 bool propagate, double velocity, const std::string& kappa_path,
                                 const std::string& activity_path)
    : ActivationField(mesh, mesh.n_cells(), kappa, activity, propagate, velocity, kappa_path, activity_path) {
}

ActivationField::ActivationField(const Mesh& mesh, std::int64_t n_cells, const Kappa* kappa,
                                 const Activity* activity, bool propagate, double velocity,
                                 const std::string& kappa_path, const std::string& activity_path)
    : kappa_(kappa), activity_(activity), propagate_(propagate), velocity_(velocity) {
  n_cells_ = n_cells;
  nq_ = static_cast<int>(fe_quadrature(mesh.cell_type).weight.size());
  check_activation_inputs(kappa, kappa && kappa->arc_distance.size() == kappa->unit.size(), activity,
                          propagate, kappa_path, activity_path);
  if (kappa && kappa->size() != n_points())
    throw std::logic_error("ActivationField: the kappa does not cover the field's cells");
}

void check_point_activation(const PointActivation& a, const Mesh& mesh, const std::string& path, double tol_rel) {
  const auto& rule = fe_quadrature(mesh.cell_type);
  const auto nq = static_cast<std::int64_t>(rule.weight.size());
  require_input(a.rule == fe_quadrature_name(), path + ": activation given at '" + a.rule + "' points, fe-solve needs '" +
                                                    fe_quadrature_name() + "'");
  require_input(a.points_per_cell == nq, path + ": " + std::to_string(a.points_per_cell) +
                                             " points per cell, fe-solve's rule has " + std::to_string(nq));
  require_input(a.n_points() == mesh.n_cells() * nq,
                path + ": " + std::to_string(a.n_points()) + " points, the mesh has " +
                    std::to_string(mesh.n_cells() * nq) + " quadrature points (activation for another mesh?)");
  const Vec3 lo = mesh.nodes.colwise().minCoeff().transpose(), hi = mesh.nodes.colwise().maxCoeff().transpose();
  const double tol = tol_rel * std::max((hi - lo).norm(), 1e-300);
  for (std::int64_t e = 0; e < a.n_points(); ++e) {
    const Vec3 x = mesh.map_point(e / nq, rule.xi[static_cast<size_t>(e % nq)].data());
    if ((x.transpose() - a.points.row(e)).norm() > tol)
      throw InputError(path + ": point " + std::to_string(e) + " is not at quadrature point " + std::to_string(e) +
                       " of the mesh (activation for another mesh?)");
  }
}

ActivationField::ActivationField(const Mesh& mesh, const std::vector<std::int64_t>& cells, const PointActivation& given)
    : given_(&given) {
  n_cells_ = static_cast<std::int64_t>(cells.size());
  nq_ = static_cast<int>(fe_quadrature(mesh.cell_type).weight.size());
  rows_.reserve(cells.size() * static_cast<size_t>(nq_));
  for (std::int64_t c : cells)
    for (int q = 0; q < nq_; ++q) rows_.push_back(c * nq_ + q);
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
  if (given_) return given_->at(t, rows_);
  std::vector<double> a(static_cast<size_t>(n_points()), 0.0);
  if (!activity_) return a;
  if (!kappa_) {
    std::fill(a.begin(), a.end(), unit_alpha(0, t));
    return a;
  }
  if (!propagate_) {
    // Eq. 7 exactly as the kappa artefact defines it.
    const std::vector<double> alpha = activity_->at(t);
    for (std::int64_t e = 0; e < n_points(); ++e)
      a[static_cast<size_t>(e)] = kappa_->activation(e, alpha.data());
    return a;
  }
  for (std::int64_t e = 0; e < n_points(); ++e) {
    double s = 0;
    for (std::int64_t j = kappa_->offsets[e]; j < kappa_->offsets[e + 1]; ++j)
      s += kappa_->fraction[j] * unit_alpha(kappa_->unit[j], t - kappa_->arc_distance[j] / velocity_);
    a[static_cast<size_t>(e)] = s;
  }
  return a;
}

}  // namespace mumodel::mechanics
