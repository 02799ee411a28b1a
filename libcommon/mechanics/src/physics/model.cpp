// SPDX-License-Identifier: GPL-3.0-or-later
// Element kernels and parallel assembly of the total-Lagrangian F-bar formulation. The energy
// Pi = sum_q w_q W(F_bar_q) with F_bar = (J_bar/J)^(1/3) F, J_bar = v_P / V_P of the patch,
// is differentiated twice in closed form, so the tangent is exact and symmetric.
#include "mumodel/mechanics/model.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "mumodel/errors.hpp"

namespace mumodel::mechanics {

using Eigen::MatrixXd;
using Eigen::VectorXd;

Model::Model(const Mesh& mesh, const Material& material, const ElementOptions& opt,
             const std::vector<std::vector<std::int64_t>>* patches)
    : Model(mesh, single_material(material), opt, patches) {}

Model::Model(const Mesh& mesh, const MaterialMap& materials, const ElementOptions& opt,
             const std::vector<std::vector<std::int64_t>>* patches)
    : mesh_(mesh), mat_(materials), threads_(std::max(1, opt.threads)) {
  require_input(!mat_.laws.empty() &&
                    (mat_.cell.empty() || static_cast<std::int64_t>(mat_.cell.size()) == mesh.n_cells()),
                "material map does not fit the mesh");
  require_input(mesh.cell_type == CellType::hex8 || mesh.cell_type == CellType::tet4,
                "fe-solve needs a 3D mesh of hex8 or tet4 cells, found " + to_string(mesh.cell_type));
  fbar_ = opt.volumetric == Volumetric::fbar;
  npc_ = nodes_per_cell(mesh.cell_type);
  const QuadratureRule& rule = fe_quadrature(mesh.cell_type);
  nq_ = static_cast<int>(rule.weight.size());
  const std::int64_t nc = mesh.n_cells();
  grad_.assign(static_cast<size_t>(nc * nq_ * npc_ * 3), 0.0);
  wv_.assign(static_cast<size_t>(nc * nq_), 0.0);
  a0_.resize(static_cast<size_t>(nc * nq_));
  std::vector<double> N(npc_), dN(npc_ * 3);
  for (std::int64_t c = 0; c < nc; ++c) {
    for (int q = 0; q < nq_; ++q) {
      shape_functions(mesh.cell_type, rule.xi[q].data(), N.data(), dN.data());
      Mat3 Jx = Mat3::Zero();  // dX/dxi
      for (int a = 0; a < npc_; ++a) {
        const Vec3 X = mesh.nodes.row(mesh.cells(c, a)).transpose();
        for (int k = 0; k < 3; ++k) Jx.col(k) += X * dN[a * 3 + k];
      }
      const double det = Jx.determinant();
      require_input(det > 0, "cell " + std::to_string(c) + " is inverted or degenerate (det dX/dxi = " +
                                 std::to_string(det) + ")");
      const Mat3 Ji = Jx.inverse();
      const std::int64_t cq = c * nq_ + q;
      for (int a = 0; a < npc_; ++a) {
        Eigen::RowVector3d g(dN[a * 3], dN[a * 3 + 1], dN[a * 3 + 2]);
        Eigen::RowVector3d G = g * Ji;
        for (int k = 0; k < 3; ++k) grad_[(cq * npc_ + a) * 3 + k] = G(k);
      }
      wv_[cq] = rule.weight[q] * det;
      a0_[cq] = mesh.fibre_at(c, rule.xi[q].data());
    }
  }
  alpha_.assign(static_cast<size_t>(nc * nq_), 0.0);
  build_patches(opt, patches);
  build_pattern();
  build_colours();
}

void Model::build_patches(const ElementOptions& opt, const std::vector<std::vector<std::int64_t>>* patches) {
  patch_cells_ = patches ? *patches : volume_patches(mesh_, opt, &mat_);
  const size_t np = patch_cells_.size();
  patch_nodes_.assign(np, {});
  patch_volume_.assign(np, 0.0);
  for (size_t p = 0; p < np; ++p) {
    auto& nodes = patch_nodes_[p];
    for (std::int64_t c : patch_cells_[p]) {
      for (int a = 0; a < npc_; ++a) nodes.push_back(mesh_.cells(c, a));
      for (int q = 0; q < nq_; ++q) patch_volume_[p] += wv_[c * nq_ + q];
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  }
}

void Model::build_pattern() {
  const std::int64_t nn = mesh_.n_nodes();
  std::vector<std::vector<std::int64_t>> adj(nn);
  for (const auto& nodes : patch_nodes_)
    for (std::int64_t a : nodes)
      for (std::int64_t b : nodes) adj[a].push_back(b);
  for (auto& v : adj) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  const int n = n_dof();
  std::vector<int> colptr(n + 1, 0);
  for (std::int64_t b = 0; b < nn; ++b)
    for (int k = 0; k < 3; ++k) colptr[3 * b + k + 1] = static_cast<int>(3 * adj[b].size());
  for (int j = 0; j < n; ++j) colptr[j + 1] += colptr[j];
  K_.resize(n, n);
  K_.resizeNonZeros(colptr[n]);
  std::copy(colptr.begin(), colptr.end(), K_.outerIndexPtr());
  int* rows = K_.innerIndexPtr();
  for (std::int64_t b = 0; b < nn; ++b)
    for (int k = 0; k < 3; ++k) {
      int pos = colptr[3 * b + k];
      for (std::int64_t a : adj[b])
        for (int i = 0; i < 3; ++i) rows[pos++] = static_cast<int>(3 * a + i);
    }
  std::fill(K_.valuePtr(), K_.valuePtr() + K_.nonZeros(), 0.0);
  // Dense patch block -> value array: the rows of a node are consecutive in every column, so one
  // position per (patch column dof V, row node an) addresses the three rows 3 an + i (a third of
  // the index traffic of one position per entry).
  patch_pos_.assign(patch_nodes_.size(), {});
  for (size_t p = 0; p < patch_nodes_.size(); ++p) {
    const auto& nodes = patch_nodes_[p];
    const size_t nn_p = nodes.size();
    auto& pos = patch_pos_[p];
    pos.resize(3 * nn_p * nn_p);
    for (size_t bn = 0; bn < nn_p; ++bn) {
      const auto& col_nodes = adj[nodes[bn]];
      for (size_t an = 0; an < nn_p; ++an) {
        const int slot = static_cast<int>(std::lower_bound(col_nodes.begin(), col_nodes.end(), nodes[an]) - col_nodes.begin());
        for (int k = 0; k < 3; ++k) pos[(3 * bn + k) * nn_p + an] = colptr[3 * nodes[bn] + k] + slot * 3;
      }
    }
  }
}

void Model::build_colours() {
  const std::int64_t nn = mesh_.n_nodes();
  std::vector<std::vector<int>> node_patches(nn);
  for (size_t p = 0; p < patch_nodes_.size(); ++p)
    for (std::int64_t a : patch_nodes_[p]) node_patches[a].push_back(static_cast<int>(p));
  std::vector<int> colour(patch_nodes_.size(), -1);
  colours_.clear();
  std::vector<char> used;
  for (size_t p = 0; p < patch_nodes_.size(); ++p) {
    used.assign(colours_.size() + 1, 0);
    for (std::int64_t a : patch_nodes_[p])
      for (int q : node_patches[a])
        if (colour[q] >= 0) used[colour[q]] = 1;
    int c = 0;
    while (used[c]) ++c;
    colour[p] = c;
    if (c == static_cast<int>(colours_.size())) colours_.emplace_back();
    colours_[c].push_back(static_cast<int>(p));
  }
}

double roundoff_force(const Mesh& mesh, const MaterialMap& mat, const std::vector<double>& point_volumes) {
  double stress = 0, volume = 0;
  for (std::int64_t c = 0; c < mesh.n_cells(); ++c)
    stress = std::max(stress, cancelling_stress(mat.laws[mat.of_cell(c)], mesh.gamma[c]));
  for (double w : point_volumes) volume += w;
  const double area = std::pow(volume / std::max<std::int64_t>(1, mesh.n_cells()), 2.0 / 3.0);
  return std::numeric_limits<double>::epsilon() * stress * area * std::sqrt(3.0 * static_cast<double>(mesh.n_nodes()));
}

double Model::roundoff_force() const { return mechanics::roundoff_force(mesh_, mat_, wv_); }

Mat3 Model::deformation_gradient(std::int64_t c, int q, const VectorXd& u) const {
  const double* G = &grad_[static_cast<size_t>((c * nq_ + q) * npc_ * 3)];
  Mat3 F = Mat3::Identity();
  for (int a = 0; a < npc_; ++a) {
    const std::int64_t n = mesh_.cells(c, a);
    for (int i = 0; i < 3; ++i)
      for (int Jj = 0; Jj < 3; ++Jj) F(i, Jj) += u[3 * n + i] * G[a * 3 + Jj];
  }
  return F;
}

// The dense blocks of one patch, M its dofs: 24 for a hex8 cell, 12 for a tet4 cell, Dynamic for
// multi-cell tet4 patches. Fixed sizes let Eigen unroll the per-point products that dominate
// the tangent (Bbar^T A Bbar); the arithmetic is the same for every M.
template <int M>
struct Model::Blocks {
  using Vec = Eigen::Matrix<double, M, 1>;
  Vec R, dv, dlnjb, dg, pdF, x;
  Eigen::Matrix<double, M, M> K, S;
  // A times the gradient operator of one cell's nodes, columns 3a+k in cell-local node order
  // (a fixed M is a single cell's 3 npc dofs).
  Eigen::Matrix<double, 9, M> AG;
  // One column per point of the patch: the spatial gradients b (entry 3 map[a] + i = b_ai), the
  // rank-two factors x and dg of the F-bar terms, and the weights of the b b^T sums.
  Eigen::Matrix<double, M, Eigen::Dynamic> Vb, X, DG;
  Eigen::VectorXd wJ, c3;
};

namespace {

// K += w B^T A B, B the gradient operator of one cell (B(3i+J, 3 map[a]+i) = G_aJ), without
// forming B: its columns hold one gradient each, so A B costs 27 multiply-adds per node and each
// 3x3 block of B^T (A B) 27 more; blocks below the diagonal are mirrored (A is symmetric).
template <class KMat, class AGMat>
void add_btab(KMat& K, AGMat& AG, const Eigen::Matrix<double, 9, 9>& A, const double* G, const int* map, int npc,
              double w) {
  AG.resize(9, 3 * npc);
  for (int a = 0; a < npc; ++a) {
    const Vec3 Ga(G[a * 3], G[a * 3 + 1], G[a * 3 + 2]);
    for (int k = 0; k < 3; ++k) AG.col(3 * a + k).noalias() = A.template middleCols<3>(3 * k) * Ga;
  }
  for (int b = 0; b < npc; ++b)
    for (int a = 0; a <= b; ++a) {
      const Eigen::RowVector3d Ga(w * G[a * 3], w * G[a * 3 + 1], w * G[a * 3 + 2]);
      Mat3 blk;
      for (int i = 0; i < 3; ++i) blk.row(i).noalias() = Ga * AG.template block<3, 3>(3 * i, 3 * b);
      const int ra = 3 * map[a], rb = 3 * map[b];
      K.template block<3, 3>(ra, rb) += blk;
      if (a != b) K.template block<3, 3>(rb, ra) += blk.transpose();
    }
}

// out += sign x S with every 3x3 block transposed in place (block (a, b) of S^T would also swap
// a and b): the form of d2 ln J and d2 v in node-block layout.
template <class Out, class In>
void add_blocks_transposed(Out& out, const In& S, double sign) {
  for (Eigen::Index bj = 0; bj < S.cols(); bj += 3)
    for (Eigen::Index bi = 0; bi < S.rows(); bi += 3)
      out.template block<3, 3>(bi, bj) += sign * S.template block<3, 3>(bi, bj).transpose();
}

}  // namespace

struct Model::PatchWork {
  Blocks<24> hex;
  Blocks<12> tet;
  Blocks<Eigen::Dynamic> any;
  std::vector<int> map;  // cell-local node -> patch node
  std::vector<Mat3> F;
  std::vector<double> J;
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>> b;  // spatial gradients per (cell,q)
  double v = 0;
};

template <int M>
bool Model::assemble_patch(int p, const VectorXd& u, PatchWork& w, Blocks<M>& blk, bool tangent) const {
  const auto& cells = patch_cells_[p];
  const auto& nodes = patch_nodes_[p];
  const int m = static_cast<int>(nodes.size()) * 3;
  auto& R = blk.R;
  auto& K = blk.K;
  R.setZero(m);
  if (tangent) K.setZero(m, m);
  const size_t npq = cells.size() * nq_;
  w.F.resize(npq);
  w.J.resize(npq);
  w.b.resize(npq);
  w.map.resize(cells.size() * npc_);
  for (size_t ci = 0; ci < cells.size(); ++ci)
    for (int a = 0; a < npc_; ++a)
      w.map[ci * npc_ + a] = static_cast<int>(
          std::lower_bound(nodes.begin(), nodes.end(), mesh_.cells(cells[ci], a)) - nodes.begin());

  // Pass 1: kinematics and the patch volume v_P with its first and second derivatives.
  w.v = 0;
  if (fbar_) {
    blk.dv.setZero(m);
    if (tangent) {
      blk.Vb.setZero(m, static_cast<Eigen::Index>(npq));
      blk.X.resize(m, static_cast<Eigen::Index>(npq));
      blk.DG.resize(m, static_cast<Eigen::Index>(npq));
      blk.wJ.resize(static_cast<Eigen::Index>(npq));
      blk.c3.resize(static_cast<Eigen::Index>(npq));
    }
  }
  for (size_t ci = 0; ci < cells.size(); ++ci) {
    const std::int64_t c = cells[ci];
    for (int q = 0; q < nq_; ++q) {
      const std::int64_t cq = c * nq_ + q;
      const double* G = &grad_[static_cast<size_t>(cq * npc_ * 3)];
      const Mat3 F = deformation_gradient(c, q, u);
      const double J = F.determinant();
      if (!(J > 0)) return false;
      const size_t k = ci * nq_ + q;
      w.F[k] = F;
      w.J[k] = J;
      const Mat3 Fi = F.inverse();
      auto& b = w.b[k];
      b.resize(npc_, 3);
      for (int a = 0; a < npc_; ++a) {
        const Vec3 Ga(G[a * 3], G[a * 3 + 1], G[a * 3 + 2]);
        b.row(a) = (Fi.transpose() * Ga).transpose();
      }
      const double wJ = wv_[cq] * J;
      w.v += wJ;
      if (!fbar_) continue;
      for (int a = 0; a < npc_; ++a)
        for (int i = 0; i < 3; ++i) blk.dv[3 * w.map[ci * npc_ + a] + i] += wJ * b(a, i);
      if (tangent) {
        for (int a = 0; a < npc_; ++a)
          for (int i = 0; i < 3; ++i) blk.Vb(3 * w.map[ci * npc_ + a] + i, static_cast<Eigen::Index>(k)) = b(a, i);
        blk.wJ[static_cast<Eigen::Index>(k)] = wJ;
      }
    }
  }
  const double Jbar = w.v / patch_volume_[p];
  if (!(Jbar > 0)) return false;
  if (fbar_) blk.dlnjb = blk.dv / w.v;

  // Pass 2: stresses, residual and tangent. d2g collects the scalar in front of
  // d2(ln J_bar), which is the same matrix for every point of the patch.
  double coef_d2lnjb = 0;
  StressTangent st;
  blk.dg.resize(m);
  blk.pdF.resize(m);
  for (size_t ci = 0; ci < cells.size(); ++ci) {
    const std::int64_t c = cells[ci];
    const double gamma = mesh_.gamma[c];
    for (int q = 0; q < nq_; ++q) {
      const std::int64_t cq = c * nq_ + q;
      const size_t k = ci * nq_ + q;
      const double* G = &grad_[static_cast<size_t>(cq * npc_ * 3)];
      const Mat3& F = w.F[k];
      const double s = fbar_ ? std::cbrt(Jbar / w.J[k]) : 1.0;
      stress_tangent(mat_.laws[mat_.of_cell(c)], s * F, a0_[cq], gamma, alpha_[cq], st, tangent);
      const double wv = wv_[cq];
      const auto& b = w.b[k];
      const int* map = &w.map[ci * npc_];
      blk.pdF.setZero();
      if (fbar_) blk.dg = blk.dlnjb / 3.0;
      for (int a = 0; a < npc_; ++a) {
        const Vec3 PG = st.P * Vec3(G[a * 3], G[a * 3 + 1], G[a * 3 + 2]);
        for (int i = 0; i < 3; ++i) {
          const int U = 3 * map[a] + i;
          blk.pdF[U] += PG[i];
          if (fbar_) blk.dg[U] -= b(a, i) / 3.0;
        }
      }
      if (!fbar_) {
        R.noalias() += wv * blk.pdF;
        if (tangent) add_btab(K, blk.AG, st.A, G, map, npc_, wv);
        continue;
      }
      const double PF = (st.P.array() * F.array()).sum();
      R.noalias() += (wv * s) * (blk.pdF + PF * blk.dg);
      if (!tangent) continue;
      Eigen::Matrix<double, 9, 1> vF;
      for (int i = 0; i < 3; ++i)
        for (int Jj = 0; Jj < 3; ++Jj) vF[3 * i + Jj] = F(i, Jj);
      // With Bbar = s (B + vF dg^T) and A symmetric,
      //   wv Bbar^T A Bbar + ws (dg pdF^T + pdF dg^T + PF dg dg^T)
      //   = wv s^2 B^T A B + x dg^T + dg x^T,  x = ws pdF + wv s^2 B^T A vF + (ws PF + wv s^2 vF.A vF)/2 dg.
      const double ws = wv * s, wss = wv * s * s;
      add_btab(K, blk.AG, st.A, G, map, npc_, wss);
      const Eigen::Matrix<double, 9, 1> AvF = st.A * vF;
      blk.x = ws * blk.pdF + (0.5 * (ws * PF + wss * vF.dot(AvF))) * blk.dg;
      for (int a = 0; a < npc_; ++a)
        for (int i = 0; i < 3; ++i)
          blk.x[3 * map[a] + i] += wss * (G[a * 3] * AvF[3 * i] + G[a * 3 + 1] * AvF[3 * i + 1] + G[a * 3 + 2] * AvF[3 * i + 2]);
      blk.X.col(static_cast<Eigen::Index>(k)) = blk.x;
      blk.DG.col(static_cast<Eigen::Index>(k)) = blk.dg;
      blk.c3[static_cast<Eigen::Index>(k)] = ws * PF / 3.0;
      coef_d2lnjb += ws * PF / 3.0;
    }
  }
  if (fbar_ && tangent) {
    // The per-point rank-two terms x dg^T + dg x^T, summed as one product over the points.
    K.noalias() += blk.X * blk.DG.transpose();
    K.noalias() += blk.DG * blk.X.transpose();
    // Two terms are sums over the points of the block-structured b b^T (T_q, block (a, b) =
    // b_a b_b^T): -d2(ln J)/3 on the cell's own dofs, c3_q T_q with every 3x3 block transposed
    // (d2 ln J = -b_ak b_bi), and d2(ln J_bar) = d2 v / v - dln J_bar (x) dln J_bar with
    // d2 v = sum_q wJ_q (T_q - T_q with blocks transposed). With s = coef_d2lnjb / v:
    //   K += s sum wJ T + blocks-transposed(sum (c3 - s wJ) T) - coef dlnJb dlnJb^T.
    const double s = coef_d2lnjb / w.v;
    blk.S.noalias() = blk.Vb * (blk.c3 - s * blk.wJ).asDiagonal() * blk.Vb.transpose();
    add_blocks_transposed(K, blk.S, 1.0);
    blk.S.noalias() = blk.Vb * (s * blk.wJ).asDiagonal() * blk.Vb.transpose();
    K += blk.S;
    K.noalias() -= coef_d2lnjb * blk.dlnjb * blk.dlnjb.transpose();
  }
  return true;
}

bool Model::assemble(const VectorXd& u, VectorXd& f_int, SparseMatrix* K, PatchVolumes* volumes) const {
  f_int.setZero(n_dof());
  require_input(!volumes || (K && fbar_), "patch volume derivatives need the tangent and element.volumetric \"fbar\"");
  if (volumes) {
    volumes->v.assign(patch_cells_.size(), 0.0);
    volumes->dv.assign(patch_cells_.size(), {});
    volumes->d2v.assign(volumes->second ? patch_cells_.size() : 0, {});
  }
  if (K) {
    if (K->nonZeros() != K_.nonZeros()) *K = K_;
    std::fill(K->valuePtr(), K->valuePtr() + K->nonZeros(), 0.0);
  }
  std::atomic<bool> ok{true};
  const int T = threads_;
  std::vector<PatchWork> work(T);
  // Patches of one colour share no node, so their scatters never touch the same entry and the
  // sums are the same for any thread count.
  auto scatter = [&](int p, const auto& blocks) {
    if (volumes) {  // patches are disjoint: each thread writes its own entries
      volumes->dv[p] = blocks.dv;
      if (volumes->second) {
        // d2 v = sum_q wJ_q (T_q - T_q with its 3x3 blocks transposed), as in assemble_patch.
        const Eigen::MatrixXd S = blocks.Vb * blocks.wJ.asDiagonal() * blocks.Vb.transpose();
        Eigen::MatrixXd d2v = S;
        add_blocks_transposed(d2v, S, -1.0);
        volumes->d2v[p] = d2v;
      }
    }
    const auto& nodes = patch_nodes_[p];
    const int m = static_cast<int>(nodes.size()) * 3;
    for (int U = 0; U < m; ++U) f_int[3 * nodes[U / 3] + U % 3] += blocks.R[U];
    if (K) {
      double* val = K->valuePtr();
      const int* pos = patch_pos_[p].data();
      const int nn_p = m / 3;
      for (int V = 0; V < m; ++V)
        for (int an = 0; an < nn_p; ++an, ++pos)
          for (int i = 0; i < 3; ++i) val[*pos + i] += blocks.K(3 * an + i, V);
    }
  };
  auto process = [&](int p, PatchWork& w) {
    const bool tangent = K != nullptr;
    const size_t m = patch_nodes_[p].size() * 3;
    if (m == 24 && patch_cells_[p].size() == 1) {
      if (!assemble_patch(p, u, w, w.hex, tangent)) return false;
      if (volumes) volumes->v[p] = w.v;
      scatter(p, w.hex);
    } else if (m == 12 && patch_cells_[p].size() == 1) {
      if (!assemble_patch(p, u, w, w.tet, tangent)) return false;
      if (volumes) volumes->v[p] = w.v;
      scatter(p, w.tet);
    } else {
      if (!assemble_patch(p, u, w, w.any, tangent)) return false;
      if (volumes) volumes->v[p] = w.v;
      scatter(p, w.any);
    }
    return true;
  };
  for (const auto& colour : colours_) {
    const size_t n = colour.size();
    const int nt = (n < 64) ? 1 : T;
    auto job = [&](int t) {
      const size_t lo = n * t / nt, hi = n * (t + 1) / nt;
      for (size_t i = lo; i < hi && ok.load(std::memory_order_relaxed); ++i)
        if (!process(colour[i], work[t])) ok = false;
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < nt; ++t) pool.emplace_back(job, t);
    job(0);
    for (auto& th : pool) th.join();
    if (!ok) return false;
  }
  return ok.load();
}

std::vector<PointState> Model::point_states(const VectorXd& u) const {
  std::vector<PointState> out(static_cast<size_t>(n_points()));
  for (size_t p = 0; p < patch_cells_.size(); ++p) {
    // The same kinematics as pass 1 of assemble_patch, without stresses.
    const auto& cells = patch_cells_[p];
    double v = 0;
    std::vector<Mat3> Fs;
    for (std::int64_t c : cells)
      for (int q = 0; q < nq_; ++q) {
        const Mat3 F = deformation_gradient(c, q, u);
        v += wv_[c * nq_ + q] * F.determinant();
        Fs.push_back(F);
      }
    const double Jbar = v / patch_volume_[p];
    size_t k = 0;
    for (std::int64_t c : cells)
      for (int q = 0; q < nq_; ++q, ++k) {
        const std::int64_t cq = c * nq_ + q;
        const double J = Fs[k].determinant();
        const double s = fbar_ ? std::cbrt(Jbar / J) : 1.0;
        PointState& ps = out[static_cast<size_t>(cq)];
        ps.J = J;
        ps.J_bar = fbar_ ? Jbar : J;
        ps.stretch = (s * Fs[k] * a0_[cq]).norm();
      }
  }
  return out;
}

}  // namespace mumodel::mechanics
