// SPDX-License-Identifier: GPL-3.0-or-later
// The Newton predictor of each step (solver.cpp): the displacement extrapolated by the polynomial
// through the last converged states, its order chosen by how well each order foresaw the last step.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace mumodel::mechanics {

// The last converged (sub)steps' increments, newest first: increments[j] = u_(n-j) - u_(n-j-1)
// over spans[j] = t_(n-j) - t_(n-j-1) [s], u_n the current state.
struct PastIncrements {
  std::vector<Eigen::VectorXd> increments;  // [m]
  std::vector<double> spans;                // [s], each > 0
  size_t size() const { return increments.size(); }
  // Records the newest increment, keeping at most `keep`.
  void push(Eigen::VectorXd increment, double span, size_t keep);
};

// u at t_n + h from the Lagrange polynomial of degree `order` through u_n and the `order` states
// before it (order <= past.size()): exact when u(t) is a polynomial of that degree.
Eigen::VectorXd extrapolate(const Eigen::VectorXd& u, const PastIncrements& past, double h, int order);

// The order (1 to min(max_order, past.size())) whose extrapolation from u_before over h comes
// closest to u_after on the dofs not marked in `fixed` (Euclidean norm; the lower order on a tie).
// The vectors may be one process's share: `total` then sums a squared norm over all processes.
int best_order(const Eigen::VectorXd& u_before, const Eigen::VectorXd& u_after, const PastIncrements& past,
               double h, int max_order, const std::vector<char>& fixed,
               const std::function<double(double)>& total = {});

}  // namespace mumodel::mechanics
