// SPDX-License-Identifier: GPL-3.0-or-later
// Muscle activation alpha_m at every quadrature point (Eq. 7): alpha_m = sum_i alpha_i(t) kappa_i,
// optionally with each unit's activation delayed by arc distance / conduction velocity.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "mumodel/activity.hpp"
#include "mumodel/kappa.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::mechanics {

// Refuses a kappa computed at points other than fe-solve's quadrature points of this mesh
// (rule name, points per cell, count and coordinates within tol_rel of the mesh size).
void check_kappa_matches(const Kappa& kappa, const Mesh& mesh, const std::string& kappa_path, double tol_rel);

class ActivationField {
 public:
  // No activity: passive (alpha_m = 0). Activity without kappa: only a one-unit activity is
  // accepted and its alpha_1 acts at every point (the spatially constant status quo).
  // velocity > 0 with propagate: unit i acts at a point with alpha_i(t - arc / velocity).
  ActivationField(const Mesh& mesh, const Kappa* kappa, const Activity* activity, bool propagate,
                  double velocity, const std::string& kappa_path, const std::string& activity_path);
  std::vector<double> at(double t) const;  // per quadrature point, row c*nq + q
  // At the points of the listed cells only (one process's share), row i*nq + q for cells[i].
  std::vector<double> at(double t, const std::vector<std::int64_t>& cells) const;

 private:
  double unit_alpha(int unit, double t) const;
  std::int64_t n_cells_ = 0;
  int nq_ = 1;
  const Kappa* kappa_;
  const Activity* activity_;
  bool propagate_;
  double velocity_;
};

}  // namespace mumodel::mechanics
