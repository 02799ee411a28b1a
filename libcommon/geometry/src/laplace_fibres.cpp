// SPDX-License-Identifier: GPL-3.0-or-later
// Laplace fibre field: linear FE potential between two node sets (phi = 0 and phi = 1), a0 the
// normalised gradient per cell; Eigen's SimplicialLDLT factorises the reduced stiffness matrix.
// Cells with every node in one set (phi constant) take the mean a0 of their neighbours; node-located
// a0 (optional) is tangent to the free surface.
#include "mumodel/geometry/laplace_fibres.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <map>
#include <numeric>

#include "mumodel/errors.hpp"

namespace mumodel::geometry {
namespace {

// |sum of the neighbours' unit a0| below this (half of one neighbour's) means they cancel: no
// direction to take from them this wave.
constexpr double kMinNeighbourSum = 0.5;
// A node's a0 made tangent to the surface keeps less than this of its length (it crossed the
// surface at more than 89.9 degrees): the surface faces the fibres there, so a0 is not projected.
constexpr double kMinTangent = 1e-3;

// Union-find over nodes: connected components of the mesh through its cells.
struct Components {
  std::vector<std::int64_t> parent;
  explicit Components(std::int64_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::int64_t find(std::int64_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(std::int64_t a, std::int64_t b) { parent[find(a)] = find(b); }
};

// dN/dX (npc x dim) and det(dX/dxi) at xi of cell c.
double physical_gradients(const Mesh& m, std::int64_t c, const double* xi, Eigen::MatrixXd& dNdX) {
  const int npc = nodes_per_cell(m.cell_type), dim = m.dim();
  std::vector<double> N(npc), dN(npc * dim);
  shape_functions(m.cell_type, xi, N.data(), dN.data());
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> dNdxi(dN.data(), npc,
                                                                                           dim);
  Eigen::MatrixXd X(npc, dim);
  for (int a = 0; a < npc; ++a)
    for (int d = 0; d < dim; ++d) X(a, d) = m.nodes(m.cells(c, a), d);
  const Eigen::MatrixXd J = X.transpose() * dNdxi;  // dim x dim, dX/dxi
  const double det = J.determinant();
  dNdX = dNdxi * J.inverse();
  return det;
}

const std::vector<std::int64_t>& node_set(const Mesh& m, const std::string& name, const std::string& source) {
  auto it = m.node_sets.find(name);
  if (it == m.node_sets.end()) {
    std::string names;
    for (const auto& [k, v] : m.node_sets) names += (names.empty() ? "" : ", ") + k;
    throw InputError(source + ": no node set '" + name + "' (node sets: " + (names.empty() ? "none" : names) +
                     ")");
  }
  require_input(!it->second.empty(), source + ": node set '" + name + "' is empty");
  return it->second;
}

// A cell whose nodes all lie in one set has phi constant, so no gradient: on a surface mesh whose
// set boxes reach into the volume this is normal. Such cells take the normalised sum of the a0 of
// the cells sharing nodes with them (once per shared node, so face neighbours weigh most), wave by
// wave from the defined cells inward; a wave reads only earlier waves, so the result does not
// depend on cell order. Neighbouring a0 all point from 'from' to 'to', so the sum keeps a
// direction. Returns the number of cells filled.
std::int64_t fill_from_neighbours(const Mesh& m, std::vector<char>& defined, MatX3& dir,
                                  const std::string& undefined_what) {
  const std::int64_t nn = m.n_nodes(), nc = m.n_cells();
  const int npc = nodes_per_cell(m.cell_type);
  std::vector<std::int64_t> start(nn + 1, 0), cells_of;
  for (std::int64_t c = 0; c < nc; ++c)
    for (int a = 0; a < npc; ++a) ++start[m.cells(c, a) + 1];
  for (std::int64_t n = 0; n < nn; ++n) start[n + 1] += start[n];
  cells_of.resize(start[nn]);
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
  for (std::int64_t c = 0; c < nc; ++c)
    for (int a = 0; a < npc; ++a) cells_of[fill[m.cells(c, a)]++] = c;

  std::vector<std::int64_t> todo;
  for (std::int64_t c = 0; c < nc; ++c)
    if (!defined[c]) todo.push_back(c);
  const auto filled = static_cast<std::int64_t>(todo.size());
  std::vector<std::pair<std::int64_t, Vec3>> wave;
  while (!todo.empty()) {
    wave.clear();
    std::vector<std::int64_t> rest;
    for (auto c : todo) {
      Vec3 sum = Vec3::Zero();
      for (int a = 0; a < npc; ++a) {
        const auto n = m.cells(c, a);
        for (auto k = start[n]; k < start[n + 1]; ++k)
          if (defined[cells_of[k]]) sum += dir.row(cells_of[k]).transpose();
      }
      if (sum.norm() > kMinNeighbourSum)
        wave.emplace_back(c, sum.normalized());
      else
        rest.push_back(c);
    }
    if (wave.empty())
      throw InputError(undefined_what + std::to_string(rest.front()) +
                       " and every cell connected to it (no neighbour has a fibre direction to take)");
    for (const auto& [c, d] : wave) {
      dir.row(c) = d.transpose();
      defined[c] = 1;
    }
    todo.swap(rest);
  }
  return filled;
}

// Node-located a0: at each node the volume-weighted mean of its cells' a0, made tangent to the free
// surface (boundary nodes in neither set). The Laplace problem's natural condition grad phi . n = 0
// holds there, but the discrete gradient meets it only weakly, and its normal component lets fibre
// tracks leave the side of a tapering muscle long before they reach an attachment (the spindle of
// docs/own-muscle.md: 97 of 315 end more than 1 mm short of an attachment with cell a0, 9 with
// node a0).
MatX3 node_directions(const Mesh& m, const MatX3& cell_dir, const std::vector<double>& cell_volume,
                      const std::vector<int>& fixed) {
  const std::int64_t nn = m.n_nodes(), nc = m.n_cells();
  const int npc = nodes_per_cell(m.cell_type), nf = faces_per_cell(m.cell_type);
  MatX3 a = MatX3::Zero(nn, 3), normal = MatX3::Zero(nn, 3);
  for (std::int64_t c = 0; c < nc; ++c)
    for (int k = 0; k < npc; ++k) a.row(m.cells(c, k)) += cell_volume[c] * cell_dir.row(c);
  // Boundary faces: those of one cell only. Their outward normals (face_nodes() order), scaled by
  // area, summed at their nodes.
  std::map<std::vector<std::int64_t>, std::pair<int, Vec3>> faces;
  for (std::int64_t c = 0; c < nc; ++c)
    for (int f = 0; f < nf; ++f) {
      const auto local = face_nodes(m.cell_type, f);
      std::vector<std::int64_t> key;
      std::vector<Vec3> p;
      for (int k : local) {
        key.push_back(m.cells(c, k));
        p.push_back(m.nodes.row(m.cells(c, k)).transpose());
      }
      Vec3 n = p.size() == 2   ? Vec3(p[1].y() - p[0].y(), p[0].x() - p[1].x(), 0.0)
               : p.size() == 3 ? Vec3((p[1] - p[0]).cross(p[2] - p[0]))
                               : Vec3((p[2] - p[0]).cross(p[3] - p[1]));
      std::sort(key.begin(), key.end());
      auto& e = faces[key];
      ++e.first;
      e.second = n;
    }
  for (const auto& [key, e] : faces)
    if (e.first == 1)
      for (auto n : key) normal.row(n) += e.second.transpose();
  for (std::int64_t n = 0; n < nn; ++n) {
    Vec3 v = a.row(n).transpose();
    if (v.norm() == 0) continue;  // a node of no cell
    v.normalize();
    const Vec3 u = normal.row(n).transpose();
    if (fixed[n] < 0 && u.norm() > 0) {
      const Vec3 t = v - v.dot(u.normalized()) * u.normalized();
      // a0 nearly along the normal (a surface facing the fibres, e.g. the corner of a set): keep it.
      if (t.norm() > kMinTangent) v = t.normalized();
    }
    a.row(n) = v.transpose();
  }
  return a;
}

// The cells of `of` as a mesh of their own (nodes renumbered in ascending order), with every node
// set restricted to its nodes; `node_of` maps the submesh's nodes back.
Mesh cell_set_submesh(const Mesh& m, const std::vector<std::int64_t>& cells,
                      std::vector<std::int64_t>& node_of) {
  const int npc = nodes_per_cell(m.cell_type);
  std::vector<std::int64_t> local(m.n_nodes(), -1);
  for (auto c : cells)
    for (int a = 0; a < npc; ++a) local[m.cells(c, a)] = 0;
  node_of.clear();
  for (std::int64_t n = 0; n < m.n_nodes(); ++n)
    if (local[n] == 0) {
      local[n] = static_cast<std::int64_t>(node_of.size());
      node_of.push_back(n);
    }
  Mesh s;
  s.cell_type = m.cell_type;
  s.nodes.resize(static_cast<Eigen::Index>(node_of.size()), m.nodes.cols());
  for (std::size_t i = 0; i < node_of.size(); ++i)
    s.nodes.row(static_cast<Eigen::Index>(i)) = m.nodes.row(node_of[i]);
  s.cells.resize(static_cast<Eigen::Index>(cells.size()), npc);
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (int a = 0; a < npc; ++a) s.cells(static_cast<Eigen::Index>(i), a) = local[m.cells(cells[i], a)];
  for (const auto& [name, ids] : m.node_sets) {
    auto& out = s.node_sets[name];
    for (auto n : ids)
      if (local[n] >= 0) out.push_back(local[n]);
  }
  return s;
}

LaplaceResult laplace_on_all(const Mesh& m, const LaplaceOptions& opt, const std::string& source);

}  // namespace

LaplaceResult laplace_fibres(const Mesh& m, const LaplaceOptions& opt, const std::string& source) {
  if (opt.of.empty()) return laplace_on_all(m, opt, source);
  require_input(opt.location == FieldLocation::cell,
                source + ": a potential on cell set '" + opt.of + "' gives cell a0 only (location 'cell')");
  auto it = m.cell_sets.find(opt.of);
  if (it == m.cell_sets.end()) {
    std::string names;
    for (const auto& [k, v] : m.cell_sets) names += (names.empty() ? "" : ", ") + k;
    throw InputError(source + ": no cell set '" + opt.of +
                     "' (cell sets: " + (names.empty() ? "none" : names) + ")");
  }
  require_input(!it->second.empty(), source + ": cell set '" + opt.of + "' is empty");
  std::vector<std::int64_t> cells = it->second;
  std::sort(cells.begin(), cells.end());
  std::vector<std::int64_t> node_of;
  const Mesh sub = cell_set_submesh(m, cells, node_of);
  LaplaceOptions o = opt;
  o.of.clear();
  const LaplaceResult rs = laplace_on_all(sub, o, source + " (cell set '" + opt.of + "')");
  LaplaceResult r;
  r.phi = Eigen::VectorXd::Zero(m.n_nodes());
  for (std::size_t i = 0; i < node_of.size(); ++i) r.phi[node_of[i]] = rs.phi[static_cast<Eigen::Index>(i)];
  r.direction = MatX3::Zero(m.n_cells(), 3);
  for (std::size_t i = 0; i < cells.size(); ++i)
    r.direction.row(cells[i]) = rs.direction.row(static_cast<Eigen::Index>(i));
  r.cells = cells;
  r.cells_from_neighbours = rs.cells_from_neighbours;
  return r;
}

namespace {

LaplaceResult laplace_on_all(const Mesh& m, const LaplaceOptions& opt, const std::string& source) {
  const std::int64_t nn = m.n_nodes(), nc = m.n_cells();
  const int npc = nodes_per_cell(m.cell_type);
  require_input(opt.from_set != opt.to_set,
                source + ": --from and --to name the same node set '" + opt.from_set + "'");
  // value: -1 free, 0 or 1 prescribed.
  std::vector<int> fixed(nn, -1);
  for (auto n : node_set(m, opt.from_set, source)) fixed[n] = 0;
  for (auto n : node_set(m, opt.to_set, source)) {
    require_input(fixed[n] != 0, source + ": node " + std::to_string(n) + " is in both '" + opt.from_set +
                                     "' and '" + opt.to_set + "'");
    fixed[n] = 1;
  }
  Components comp(nn);
  for (std::int64_t c = 0; c < nc; ++c)
    for (int a = 1; a < npc; ++a) comp.join(m.cells(c, 0), m.cells(c, a));
  std::vector<char> has0(nn, 0), has1(nn, 0), used(nn, 0);
  for (std::int64_t c = 0; c < nc; ++c)
    for (int a = 0; a < npc; ++a) used[m.cells(c, a)] = 1;
  for (std::int64_t n = 0; n < nn; ++n) {
    if (fixed[n] == 0) has0[comp.find(n)] = 1;
    if (fixed[n] == 1) has1[comp.find(n)] = 1;
  }
  for (std::int64_t n = 0; n < nn; ++n) {
    const auto r = comp.find(n);
    if (used[n] && !(has0[r] && has1[r]))
      throw InputError(source + ": the part of the mesh with node " + std::to_string(n) + " touches " +
                       (has0[r]   ? "only '" + opt.from_set + "'"
                        : has1[r] ? "only '" + opt.to_set + "'"
                                  : "neither set") +
                       "; every connected part needs nodes of both '" + opt.from_set + "' and '" +
                       opt.to_set + "'");
  }

  // Free nodes numbered densely; prescribed values move to the right-hand side.
  std::vector<std::int64_t> dof(nn, -1);
  std::int64_t nf = 0;
  for (std::int64_t n = 0; n < nn; ++n)
    if (fixed[n] < 0 && used[n]) dof[n] = nf++;
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nf);
  const QuadratureRule& rule = fe_quadrature(m.cell_type);
  Eigen::MatrixXd dNdX;
  for (std::int64_t c = 0; c < nc; ++c) {
    Eigen::MatrixXd Ke = Eigen::MatrixXd::Zero(npc, npc);
    for (std::size_t q = 0; q < rule.weight.size(); ++q) {
      const double det = physical_gradients(m, c, rule.xi[q].data(), dNdX);
      require_input(det > 0, source + ": cell " + std::to_string(c) + " has a non-positive Jacobian");
      Ke += rule.weight[q] * det * dNdX * dNdX.transpose();
    }
    for (int a = 0; a < npc; ++a) {
      const auto ia = dof[m.cells(c, a)];
      if (ia < 0) continue;
      for (int b = 0; b < npc; ++b) {
        const auto nb = m.cells(c, b);
        if (dof[nb] >= 0)
          trip.emplace_back(ia, dof[nb], Ke(a, b));
        else
          rhs[ia] -= Ke(a, b) * fixed[nb];
      }
    }
  }
  LaplaceResult r;
  r.phi = Eigen::VectorXd::Zero(nn);
  for (std::int64_t n = 0; n < nn; ++n)
    if (fixed[n] >= 0) r.phi[n] = fixed[n];
  if (nf > 0) {
    Eigen::SparseMatrix<double> K(nf, nf);
    K.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(K);
    if (ldlt.info() != Eigen::Success)
      throw RuntimeError(source + ": Laplace stiffness factorisation failed");
    const Eigen::VectorXd x = ldlt.solve(rhs);
    if (ldlt.info() != Eigen::Success || !x.allFinite())
      throw RuntimeError(source + ": Laplace solve failed");
    for (std::int64_t n = 0; n < nn; ++n)
      if (dof[n] >= 0) r.phi[n] = x[dof[n]];
  }

  r.direction = MatX3::Zero(nc, 3);
  std::vector<char> defined(nc, 0);
  std::vector<double> volume(nc);  // up to the reference cell's volume, the same for all cells
  const auto xc = reference_centroid(m.cell_type);
  for (std::int64_t c = 0; c < nc; ++c) {
    volume[c] = physical_gradients(m, c, xc.data(), dNdX);
    Vec3 g = Vec3::Zero();
    double diam = 0;
    for (int a = 0; a < npc; ++a) {
      for (int d = 0; d < m.dim(); ++d) g[d] += dNdX(a, d) * r.phi[m.cells(c, a)];
      for (int b = a + 1; b < npc; ++b)
        diam = std::max(diam, (m.nodes.row(m.cells(c, a)) - m.nodes.row(m.cells(c, b))).norm());
    }
    if (g.norm() * diam > opt.min_gradient) {
      r.direction.row(c) = g.normalized().transpose();
      defined[c] = 1;
    }
  }
  r.cells_from_neighbours = fill_from_neighbours(m, defined, r.direction,
                                                 source + ": the potential is constant (it lies beyond '" +
                                                     opt.from_set + "' or '" + opt.to_set + "') over cell ");
  if (opt.location == FieldLocation::node) r.node_direction = node_directions(m, r.direction, volume, fixed);
  r.cells.resize(static_cast<std::size_t>(nc));
  std::iota(r.cells.begin(), r.cells.end(), std::int64_t{0});
  return r;
}

}  // namespace

}  // namespace mumodel::geometry
