// SPDX-License-Identifier: GPL-3.0-or-later
// Rigid-body modes of a mesh or of each of its bodies (see rigid_modes.hpp): the near-null
// vectors of the tangent of Eq. 1 at small strain.
#include "mumodel/mechanics/rigid_modes.hpp"

#include <cmath>

namespace mumodel::mechanics {

double shear_modulus(const Material& m, double gamma) {
  if (m.law == Law::bone) return bone_mu(m);
  const TissueParams t = m.at(gamma);
  return 2.0 * (t.c1 + t.c2);
}

std::vector<int> node_bodies(const Mesh& mesh, const MaterialMap& mat) {
  std::vector<int> body(static_cast<size_t>(mesh.n_nodes()), -1);
  std::vector<double> stiffest(body.size(), 0.0);
  for (std::int64_t c = 0; c < mesh.n_cells(); ++c) {
    const int b = mat.of_cell(c);
    const double g = mesh.gamma.size() ? mesh.gamma[c] : 1.0;
    const double mu = shear_modulus(mat.laws[static_cast<size_t>(b)], g);
    for (Eigen::Index a = 0; a < mesh.cells.cols(); ++a) {
      const auto n = static_cast<size_t>(mesh.cells(c, a));
      if (body[n] < 0 || mu > stiffest[n] || (mu == stiffest[n] && b < body[n]))
        body[n] = b, stiffest[n] = mu;
    }
  }
  return body;
}

std::vector<Vec3> body_centres(const Mesh& mesh, const std::vector<int>& body, int n_bodies) {
  std::vector<Vec3> sum(static_cast<size_t>(n_bodies), Vec3::Zero());
  std::vector<double> count(sum.size(), 0.0);
  for (std::int64_t n = 0; n < mesh.n_nodes(); ++n) {
    const int b = body[static_cast<size_t>(n)];
    if (b < 0) continue;  // a node of no cell
    sum[static_cast<size_t>(b)] += mesh.nodes.row(n).transpose();
    count[static_cast<size_t>(b)] += 1;
  }
  for (size_t b = 0; b < sum.size(); ++b)
    if (count[b] > 0) sum[b] /= count[b];
  return sum;
}

Eigen::MatrixXd rigid_modes(const Mesh& mesh, const std::vector<std::int64_t>& nodes,
                            const std::vector<int>& body, const std::vector<Vec3>& centres) {
  const auto rows = static_cast<Eigen::Index>(3 * nodes.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(6 * centres.size()));
  for (size_t i = 0; i < nodes.size(); ++i) {
    const int b = body[static_cast<size_t>(nodes[i])];
    if (b < 0) continue;
    const Vec3 x = mesh.nodes.row(nodes[i]).transpose() - centres[static_cast<size_t>(b)];
    const auto r = static_cast<Eigen::Index>(3 * i);
    const Eigen::Index c = 6 * b;
    for (int k = 0; k < 3; ++k) m(r + k, c + k) = 1.0;
    // omega x x for omega = e_x, e_y, e_z.
    m(r + 1, c + 3) = -x[2], m(r + 2, c + 3) = x[1];
    m(r + 0, c + 4) = x[2], m(r + 2, c + 4) = -x[0];
    m(r + 0, c + 5) = -x[1], m(r + 1, c + 5) = x[0];
  }
  return m;
}

Eigen::MatrixXd orthonormalised(const Eigen::MatrixXd& modes, const Eigen::MatrixXd& gram) {
  std::vector<Eigen::VectorXd> columns;
  for (Eigen::Index b = 0; b + 6 <= gram.cols(); b += 6) {
    // One body's block: its modes share no row with another body's, so blocks stay orthogonal.
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram.block(b, b, 6, 6));
    const Eigen::VectorXd& l = eig.eigenvalues();  // ascending
    for (Eigen::Index j = 0; j < 6; ++j)
      if (l[5] > 0 && l[j] > kModeRankTolerance * l[5])
        columns.push_back(modes.middleCols(b, 6) * eig.eigenvectors().col(j) / std::sqrt(l[j]));
  }
  Eigen::MatrixXd q(modes.rows(), static_cast<Eigen::Index>(columns.size()));
  for (size_t j = 0; j < columns.size(); ++j) q.col(static_cast<Eigen::Index>(j)) = columns[j];
  return q;
}

}  // namespace mumodel::mechanics
