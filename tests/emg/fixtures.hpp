// SPDX-License-Identifier: GPL-3.0-or-later
// Small inputs of the emg tests: a hex8 box, straight fibres along x with the innervation zone
// at a chosen point, their innervation and an activity with given discharge times.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mumodel/activity.hpp"
#include "mumodel/config.hpp"
#include "mumodel/emg/conductor.hpp"
#include "mumodel/emg/electrodes.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/mesh.hpp"
#include "mumodel/scaffolds.hpp"

namespace emg_test {

using namespace mumodel;

// The hex8 tensor-product mesh of the given node coordinates per axis (fibres along x).
inline Mesh tensor_box(const std::vector<double>& X, const std::vector<double>& Y,
                       const std::vector<double>& Z) {
  Mesh m;
  m.cell_type = CellType::hex8;
  const int nx = static_cast<int>(X.size()) - 1, ny = static_cast<int>(Y.size()) - 1,
            nz = static_cast<int>(Z.size()) - 1;
  auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  m.nodes.resize((nx + 1) * (ny + 1) * (nz + 1), 3);
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.nodes.row(id(i, j, k)) << X[i], Y[j], Z[k];
  m.cells.resize(nx * ny * nz, 8);
  int c = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, ++c)
        m.cells.row(c) << id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
            id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1);
  m.fibre_direction = MatX3::Zero(m.n_cells(), 3);
  m.fibre_direction.col(0).setOnes();
  m.gamma = Eigen::VectorXd::Ones(m.n_cells());
  return m;
}

inline std::vector<double> uniform(double length, int n) {
  std::vector<double> v;
  for (int i = 0; i <= n; ++i) v.push_back(length * i / n);
  return v;
}

// nx x ny x nz hex8 cells over [0, L] (fibres along x).
inline Mesh box(const Vec3& L, int nx, int ny, int nz) {
  return tensor_box(uniform(L.x(), nx), uniform(L.y(), ny), uniform(L.z(), nz));
}

// Symmetric about 0: spacing h up to +-core, then growing by `growth` per cell up to +-outer.
inline std::vector<double> graded(double core, double h, double outer, double growth) {
  std::vector<double> half;
  const int n = static_cast<int>(std::round(core / h));
  for (int i = 0; i <= n; ++i) half.push_back(core * i / n);
  double step = h;
  while (half.back() < outer) {
    step *= growth;
    half.push_back(std::min(outer, half.back() + step));
  }
  std::vector<double> v;
  for (size_t i = half.size(); i-- > 1;) v.push_back(-half[i]);
  v.insert(v.end(), half.begin(), half.end());
  return v;
}

// Straight scaffolds along x from x0 to x1 through (y, z) of each entry, seeds at x_iz (a point
// of every scaffold).
inline Scaffolds straight(const std::vector<std::pair<double, double>>& yz, double x0, double x1, double x_iz,
                          int per = 21) {
  std::vector<double> xs;
  for (int p = 0; p < per; ++p) xs.push_back(x0 + (x1 - x0) * p / (per - 1));
  if (std::find(xs.begin(), xs.end(), x_iz) == xs.end()) xs.push_back(x_iz);
  std::sort(xs.begin(), xs.end());
  const auto n = static_cast<std::int64_t>(xs.size());
  const std::int64_t iz = std::find(xs.begin(), xs.end(), x_iz) - xs.begin();
  Scaffolds s;
  s.seeds.resize(yz.size(), 3);
  s.points.resize(yz.size() * n, 3);
  s.offsets.push_back(0);
  for (size_t k = 0; k < yz.size(); ++k) {
    for (std::int64_t p = 0; p < n; ++p) s.points.row(k * n + p) << xs[p], yz[k].first, yz[k].second;
    s.seeds.row(k) << x_iz, yz[k].first, yz[k].second;
    s.seed_index.push_back(iz);
    s.offsets.push_back(static_cast<std::int64_t>(k + 1) * n);
  }
  return s;
}

inline Innervation innervation_of(const std::vector<std::int32_t>& unit, int n_units) {
  Innervation v;
  v.n_units = n_units;
  v.unit = unit;
  v.ratio.assign(n_units, 0);
  for (auto u : unit)
    if (u >= 0) ++v.ratio[u];
  v.ratio_target = v.ratio;
  v.reference_seed.resize(n_units);
  for (int u = 0; u < n_units; ++u)
    for (size_t k = 0; k < unit.size(); ++k)
      if (unit[k] == u) {
        v.reference_seed[u] = static_cast<std::int64_t>(k);
        break;
      }
  v.final_R.assign(n_units, 1e-3);
  v.final_D.assign(n_units, 1e-3);
  return v;
}

// Discharge times per unit over [0, duration].
inline Activity activity_of(const std::vector<std::vector<double>>& spikes, double duration) {
  Activity a;
  a.kind = "motor-units";
  const int n = static_cast<int>(spikes.size()), nt = 11;
  a.alpha = MatXd::Zero(nt, n);
  for (int i = 0; i < nt; ++i) a.time.push_back(duration * i / (nt - 1));
  a.spike_offsets.push_back(0);
  for (const auto& s : spikes) {
    a.spike_times.insert(a.spike_times.end(), s.begin(), s.end());
    a.spike_offsets.push_back(static_cast<std::int64_t>(a.spike_times.size()));
  }
  return a;
}

inline emg::Montage montage(const json& electrodes) {
  Config c(json{{"electrodes", electrodes}}, "<test>");
  emg::Montage m = emg::read_montage(c);
  c.finish();
  return m;
}

// The infinite-medium lead several files compute against: sigma 0.5 / 0.1 S/m (along / across the
// fibres), every source at least 25 um from a site.
inline const mumodel::emg::AnalyticLead kLead(mumodel::emg::AnalyticConductor{0.5, 0.1, 25e-6});

}  // namespace emg_test
