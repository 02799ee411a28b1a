// SPDX-License-Identifier: GPL-3.0-or-later
// Flexible GMRES (Saad 1993): Arnoldi on K P^-1 with modified Gram-Schmidt repeated once (two
// passes keep the basis orthogonal to working precision), Givens rotations for the least-squares
// residual, x = Z y from the stored preconditioned vectors.
#include "mumodel/mechanics/flexible_gmres.hpp"

#include <cmath>
#include <vector>

#include "mumodel/mechanics/krylov_tolerance.hpp"

namespace mumodel::mechanics {

GmresOutcome flexible_gmres(const SparseMatrix& K,
                            const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& prec,
                            const Eigen::VectorXd& b, double rtol, int max_iterations, Eigen::VectorXd& x,
                            const GiveUpRule& give_up) {
  GmresOutcome out;
  const Eigen::Index n = b.size();
  x = Eigen::VectorXd::Zero(n);
  const double bnorm = b.norm();
  if (bnorm == 0.0) {
    out.converged = true;
    return out;
  }
  const int m = max_iterations;
  Eigen::MatrixXd V(n, m + 1), Z(n, m), H = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1), cs(m), sn(m);
  V.col(0) = b / bnorm;
  g[0] = bnorm;
  std::vector<double> residuals{bnorm};  // the least-squares residual of every iteration
  int j = 0;
  while (j < m) {
    Z.col(j) = prec(V.col(j));
    Eigen::VectorXd w = K * Z.col(j);
    for (int pass = 0; pass < 2; ++pass)
      for (int i = 0; i <= j; ++i) {
        const double h = V.col(i).dot(w);
        H(i, j) += h;
        w -= h * V.col(i);
      }
    H(j + 1, j) = w.norm();
    if (!std::isfinite(H(j + 1, j))) return out;
    if (H(j + 1, j) > 0)
      V.col(j + 1) = w / H(j + 1, j);
    else
      V.col(j + 1).setZero();
    for (int i = 0; i < j; ++i) {
      const double t = cs[i] * H(i, j) + sn[i] * H(i + 1, j);
      H(i + 1, j) = -sn[i] * H(i, j) + cs[i] * H(i + 1, j);
      H(i, j) = t;
    }
    const double r = std::hypot(H(j, j), H(j + 1, j));
    cs[j] = r > 0 ? H(j, j) / r : 1.0;
    sn[j] = r > 0 ? H(j + 1, j) / r : 0.0;
    H(j, j) = r;
    H(j + 1, j) = 0.0;
    g[j + 1] = -sn[j] * g[j];
    g[j] = cs[j] * g[j];
    ++j;
    // An exact subspace (breakdown) or the estimated residual at the tolerance ends the Arnoldi.
    if (std::abs(g[j]) <= rtol * bnorm || !(r > 0)) break;
    // A solve projected to miss rtol would fail anyway: its remaining iterations would be wasted.
    residuals.push_back(std::abs(g[j]));
    if (mechanics::give_up(give_up, residuals, m, rtol)) {
      out.iterations = j;
      out.gave_up = true;
      return out;
    }
  }
  out.iterations = j;
  if (!(H(j - 1, j - 1) != 0.0)) return out;
  const Eigen::VectorXd y = H.topLeftCorner(j, j).triangularView<Eigen::Upper>().solve(g.head(j));
  x = Z.leftCols(j) * y;
  // The least-squares residual, not a recomputed b - K x: with x = Z y it is the true residual
  // in exact arithmetic, and a recomputed one carries round-off of order eps cond(K) that can
  // exceed a tight rtol on nearly incompressible tangents (Cook's membrane at 16 x 16).
  out.converged = x.allFinite() && std::abs(g[j]) <= rtol * bnorm;
  return out;
}

}  // namespace mumodel::mechanics
