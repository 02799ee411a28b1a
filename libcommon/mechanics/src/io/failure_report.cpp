// SPDX-License-Identifier: GPL-3.0-or-later
// fe-solve's failure artefact (mumodel.fe-failure): the last converged state and the failing
// Newton iterate of a step that did not converge, with the fields that locate the trouble.
#include "mumodel/mechanics/failure_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "mumodel/cell_quality.hpp"
#include "mumodel/mechanics/newton_system.hpp"

namespace mumodel::mechanics {

using u64 = std::uint64_t;

std::string failure_path_for(const std::string& stem) { return stem + ".failure.h5"; }

namespace {

// |v_a| per owned node of a 3-per-node vector; zeros when v is empty.
std::vector<double> node_norms(const Eigen::VectorXd& v, size_t n_owned) {
  std::vector<double> out(n_owned, 0.0);
  if (v.size() == 0) return out;
  for (size_t a = 0; a < n_owned; ++a) out[a] = v.segment<3>(3 * static_cast<Eigen::Index>(a)).norm();
  return out;
}

// The first cell set of each cell, by its index among the mesh's (sorted) set names; -1: none.
// As float64, the XDMF field type.
std::vector<double> first_set(const Mesh& mesh) {
  std::vector<double> s(static_cast<size_t>(mesh.n_cells()), -1);
  double k = 0;
  for (const auto& [name, cells] : mesh.cell_sets) {
    for (std::int64_t c : cells)
      if (s[static_cast<size_t>(c)] < 0) s[static_cast<size_t>(c)] = k;
    ++k;
  }
  return s;
}

std::string sets_of(const Mesh& mesh, std::int64_t cell) {
  std::string out;
  for (const auto& [name, cells] : mesh.cell_sets)
    if (std::find(cells.begin(), cells.end(), cell) != cells.end()) out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? "no cell set" : "set " + out;
}

// Non-finite entries (a diverged iterate) are passed over.
size_t arg_min(const std::vector<double>& v) {
  size_t k = 0;
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i] < v[k] || !std::isfinite(v[k])) k = i;
  return k;
}
size_t arg_max(const std::vector<double>& v) {
  size_t k = 0;
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i] > v[k] || !std::isfinite(v[k])) k = i;
  return k;
}

}  // namespace

FailureFields failure_fields(const NewtonSystem& sys, const Mesh& mesh, const FailureState& s) {
  const LocalLayout& lay = sys.layout();
  const int nq = sys.n_qp();
  const auto& wv = sys.point_volumes();
  const auto ps = sys.point_states(s.u);
  const size_t n = lay.owned_at.size();
  std::vector<double> J(n), al(n), st(n);
  for (size_t c = 0; c < n; ++c) {
    const std::int64_t i = lay.owned_at[c];
    double v = 0, sa = 0, ss = 0, jm = std::numeric_limits<double>::infinity();
    for (int q = 0; q < nq; ++q) {
      const double w = wv[i * nq + q];
      v += w;
      sa += w * s.alpha[i * nq + q];
      ss += w * ps[i * nq + q].stretch;
      jm = std::min(jm, ps[i * nq + q].J);
    }
    J[c] = jm;
    al[c] = sa / v;
    st[c] = ss / v;
  }
  const size_t nodes = lay.own.nodes.size();
  FailureFields f;
  f.u = sys.gather(std::vector<double>(s.u.data(), s.u.data() + s.u.size()), 3, false);
  f.J_min = sys.gather(J, 1, true);
  f.alpha = sys.gather(al, 1, true);
  f.stretch = sys.gather(st, 1, true);
  f.residual = sys.gather(node_norms(s.residual, nodes), 1, false);
  f.update = sys.gather(node_norms(s.update, nodes), 1, false);
  if (sys.is_root()) {
    MatX3 x = mesh.nodes;
    for (std::int64_t a = 0; a < mesh.n_nodes(); ++a)
      for (int k = 0; k < 3; ++k) x(a, k) += f.u[static_cast<size_t>(3 * a + k)];
    f.quality.resize(static_cast<size_t>(mesh.n_cells()));
    for (std::int64_t c = 0; c < mesh.n_cells(); ++c)
      f.quality[static_cast<size_t>(c)] = cell_quality(mesh, x, c);
  }
  return f;
}

std::string write_failure(const std::string& path, const NewtonSystem& sys, const Mesh& mesh,
                          const FailedStep& f, const Provenance& prov) {
  const FailureFields fc = failure_fields(sys, mesh, f.converged);
  const FailureFields ff = failure_fields(sys, mesh, f.failed);
  if (!sys.is_root()) return {};
  const u64 nn = static_cast<u64>(mesh.n_nodes()), nc = static_cast<u64>(mesh.n_cells());
  const auto both = [](const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<double> v(a);
    v.insert(v.end(), b.begin(), b.end());
    return v;
  };
  const std::vector<double> quality = cell_qualities(mesh);
  ArtefactWriter w(path, kFailureFormat, kFailureVersion, prov);
  w.attribute("/", "cell_type", to_string(mesh.cell_type));
  w.attribute("/", "failed_step", static_cast<std::int64_t>(f.step));
  w.attribute("/", "failed_step_time", f.t_step);
  w.attribute("/", "residual_at_failed_iterate", static_cast<std::int64_t>(f.failed.residual_at_u ? 1 : 0));
  w.write("mesh/nodes", mesh.nodes.data(), {nn, 3}, "m");
  w.write("mesh/cells", mesh.cells.data(), {nc, static_cast<u64>(mesh.cells.cols())}, "1");
  json names = json::array();
  for (const auto& [name, cells] : mesh.cell_sets) names.push_back(name);
  w.write("cells/quality", quality, {nc}, "1");
  w.write("cells/set", first_set(mesh), {nc}, "1");
  w.attribute("cells/set", "names", names.dump());
  w.write("states/time", std::vector<double>{f.converged.t, f.failed.t}, {2}, "s");
  w.write("states/displacement", both(fc.u, ff.u), {2, nn, 3}, "m");
  w.write("states/J_min", both(fc.J_min, ff.J_min), {2, nc}, "1");
  w.write("states/quality_deformed", both(fc.quality, ff.quality), {2, nc}, "1");
  w.write("states/alpha_m", both(fc.alpha, ff.alpha), {2, nc}, "1");
  w.write("states/fibre_stretch", both(fc.stretch, ff.stretch), {2, nc}, "1");
  w.write("states/residual", both(fc.residual, ff.residual), {2, nn}, "N");
  w.write("states/update", both(fc.update, ff.update), {2, nn}, "m");
  w.commit();

  // Where the failing iterate goes wrong.
  const size_t c = arg_min(ff.J_min), a = arg_max(ff.update), r = arg_max(ff.residual);
  const auto at = [&](size_t node) {
    char b[96];
    std::snprintf(b, sizeof b, "(%.4g, %.4g, %.4g) m", mesh.nodes(static_cast<Eigen::Index>(node), 0),
                  mesh.nodes(static_cast<Eigen::Index>(node), 1),
                  mesh.nodes(static_cast<Eigen::Index>(node), 2));
    return std::string(b);
  };
  const Vec3 x = mesh.centroid(static_cast<std::int64_t>(c));
  char line[640];
  std::snprintf(
      line, sizeof line,
      "failing iterate (t = %.6g s): smallest J %.4g in cell %zu (%s, quality %.3g, deformed %.3g, J "
      "%.4g when last converged; centroid (%.4g, %.4g, %.4g) m), largest Newton update %.3g m at node "
      "%zu %s, largest residual %.3g N at node %zu %s",
      f.failed.t, ff.J_min[c], c, sets_of(mesh, static_cast<std::int64_t>(c)).c_str(), quality[c],
      ff.quality[c], fc.J_min[c], x[0], x[1], x[2], ff.update[a], a, at(a).c_str(), ff.residual[r], r,
      at(r).c_str());
  return line;
}

}  // namespace mumodel::mechanics
