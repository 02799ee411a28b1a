// SPDX-License-Identifier: GPL-3.0-or-later
// Polynomial extrapolation of the converged displacements (the Newton predictor) and the choice of
// its order from the last step's outcome, as multistep integrators choose theirs.
#include "mumodel/mechanics/predictor.hpp"

#include <algorithm>
#include <stdexcept>

namespace mumodel::mechanics {

using Eigen::VectorXd;

void PastIncrements::push(VectorXd increment, double span, size_t keep) {
  increments.insert(increments.begin(), std::move(increment));
  spans.insert(spans.begin(), span);
  if (increments.size() > keep) increments.resize(keep), spans.resize(keep);
}

VectorXd extrapolate(const VectorXd& u, const PastIncrements& past, double h, int order) {
  if (order < 1 || static_cast<size_t>(order) > past.size())
    throw std::invalid_argument("extrapolate: order outside 1 to the number of past increments");
  // The classical predictor, kept in this form so that order 1 repeats the earlier releases' bytes.
  if (order == 1) return u + (h / past.spans[0]) * past.increments[0];
  // Times relative to t_n: node j sits at -(spans[0] + ... + spans[j-1]).
  std::vector<double> t(static_cast<size_t>(order) + 1, 0.0);
  for (size_t j = 1; j < t.size(); ++j) t[j] = t[j - 1] - past.spans[j - 1];
  std::vector<double> w(t.size(), 1.0);  // Lagrange weights at +h, summing to 1
  for (size_t j = 0; j < t.size(); ++j)
    for (size_t m = 0; m < t.size(); ++m)
      if (m != j) w[j] *= (h - t[m]) / (t[j] - t[m]);
  // u_(n-j) = u_n - (increments[0] + ... + increments[j-1]), so sum_j w_j u_(n-j) is u_n minus
  // each increment times the weights of the states behind it.
  VectorXd p = u;
  double behind = 1.0 - w[0];
  for (size_t i = 0; i < static_cast<size_t>(order); ++i) {
    p -= behind * past.increments[i];
    behind -= w[i + 1];
  }
  return p;
}

int best_order(const VectorXd& u_before, const VectorXd& u_after, const PastIncrements& past, double h,
               int max_order, const std::vector<char>& fixed, const std::function<double(double)>& total) {
  const int top = std::min<int>(max_order, static_cast<int>(past.size()));
  int best = 1;
  double best_error = -1;
  for (int p = 1; p <= top; ++p) {
    const VectorXd miss = u_after - extrapolate(u_before, past, h, p);
    double e = 0;
    for (Eigen::Index i = 0; i < miss.size(); ++i)
      if (!fixed[static_cast<size_t>(i)]) e += miss[i] * miss[i];
    if (total) e = total(e);
    if (best_error < 0 || e < best_error) best = p, best_error = e;
  }
  return best;
}

}  // namespace mumodel::mechanics
