// SPDX-License-Identifier: GPL-3.0-or-later
// The monodomain equation on one fibre (Sect. 2.3.2's CEM reference) by operator splitting: the
// cell models (Aliev-Panfilov + Razumova) by one classical Runge-Kutta step per node and step
// (cell_kernel.hpp: one array per state, the loop over nodes in SIMD lanes), before the first
// discharge not at all (rest is a fixed point of both halves),
// split at discharge-pulse edges; the diffusion of u implicitly, one tridiagonal solve per step.
#include "mumodel/activity/monodomain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mumodel/activity/cell_kernel.hpp"

namespace mumodel::activity {

const std::vector<std::pair<std::string, Splitting>> kSplittings = {{"strang", Splitting::strang},
                                                                    {"godunov", Splitting::godunov}};
const std::vector<std::pair<std::string, Diffusion>> kDiffusions = {
    {"crank-nicolson", Diffusion::crank_nicolson}, {"backward-euler", Diffusion::backward_euler}};

double membrane_stiffness(const MembraneParams& m) {
  // |d(du/dt)/du| = (k |g(u)| + v) / T with g(u) = 3u^2 - 2(1 + a)u + a; |g| on [0, 1] is largest
  // at an end or at the vertex, and v stays below the largest v-nullcline value k (1 + a)^2 / 4.
  const double uv = (1.0 + m.a) / 3.0;
  const double g_max =
      std::max({std::fabs(m.a), std::fabs(1.0 - m.a), std::fabs(3 * uv * uv - 2 * (1 + m.a) * uv + m.a)});
  const double v_max = m.k * (1.0 + m.a) * (1.0 + m.a) / 4.0;
  return (m.k * g_max + v_max) / m.time_unit;
}

double max_stable_dt(const UnitModel& m, const MonodomainParams&) {
  return kRk4StabilityLimit / membrane_stiffness(m.membrane);
}

namespace {
// (I - theta h D L) u_new = (I + (1 - theta) h D L) u with L the second difference and mirrored
// (no-flux) ends; the constant matrix is factorised once (Thomas algorithm).
class ImplicitDiffusion {
 public:
  ImplicitDiffusion(int n, double spacing, double D, double h, double theta) : n_(n), theta_(theta) {
    r_ = n > 1 ? D * h / (spacing * spacing) : 0.0;
    lower_.assign(n, 0.0);
    upper_.assign(n, 0.0);
    if (n > 1) {
      upper_[0] = -2.0 * theta * r_;
      lower_[n - 1] = -2.0 * theta * r_;
      for (int i = 1; i < n - 1; ++i) lower_[i] = upper_[i] = -theta * r_;
    }
    const double diag = 1.0 + 2.0 * theta * r_;
    cp_.assign(n, 0.0);
    inv_.assign(n, 0.0);
    m_.assign(n, 0.0);
    double c_prev = 0.0;
    for (int i = 0; i < n; ++i) {
      const double den = diag - (i ? lower_[i] * c_prev : 0.0);
      inv_[i] = 1.0 / den;
      m_[i] = lower_[i] * inv_[i];
      c_prev = cp_[i] = upper_[i] * inv_[i];
    }
    rhs_.assign(n, 0.0);
  }
  // One pass forward (right-hand side and elimination together), one back: the recurrences carry
  // one multiply and one subtract each, the rest is off the dependency chain.
  void step(double* u) {
    if (n_ < 2) return;
    const double e = (1.0 - theta_) * r_;
    double* __restrict d = rhs_.data();
    const double* __restrict m = m_.data();
    const double* __restrict inv = inv_.data();
    const double* __restrict cp = cp_.data();
    double prev = (u[0] + 2.0 * e * (u[1] - u[0])) * inv[0];
    d[0] = prev;
    for (int i = 1; i < n_ - 1; ++i) {
      prev = (u[i] + e * (u[i - 1] - 2.0 * u[i] + u[i + 1])) * inv[i] - m[i] * prev;
      d[i] = prev;
    }
    double x = (u[n_ - 1] + 2.0 * e * (u[n_ - 2] - u[n_ - 1])) * inv[n_ - 1] - m[n_ - 1] * prev;
    u[n_ - 1] = x;
    for (int i = n_ - 2; i >= 0; --i) {
      x = d[i] - cp[i] * x;
      u[i] = x;
    }
  }

 private:
  int n_;
  double theta_, r_ = 0.0;
  std::vector<double> lower_, upper_, cp_, inv_, m_, rhs_;
};

class CellStep {
 public:
  CellStep(const UnitModel& m, double scaling, const std::vector<char>& stimulated,
           const std::vector<double>& discharges)
      : c_(m, scaling), dis_(discharges), dur_(m.stimulus.duration) {
    // Runs of nodes with the same flag: each run is one vector loop per (sub)step.
    for (size_t i = 0; i < stimulated.size();) {
      size_t j = i;
      while (j < stimulated.size() && (stimulated[j] != 0) == (stimulated[i] != 0)) ++j;
      runs_.push_back({i, j, stimulated[i] != 0});
      i = j;
    }
  }

  // Every node from t0 to t1; stimulated nodes step from pulse edge to pulse edge.
  void operator()(NodeStates& y, double t0, double t1) {
    while (next_ < dis_.size() && dis_[next_] + dur_ <= t0) ++next_;
    cuts_.assign(1, t0);
    for (size_t k = next_; k < dis_.size() && dis_[k] < t1; ++k)
      for (double e : {dis_[k], dis_[k] + dur_})
        if (e > t0 && e < t1) cuts_.push_back(e);
    cuts_.push_back(t1);
    std::sort(cuts_.begin(), cuts_.end());
    on_.resize(cuts_.size() - 1);
    for (size_t j = 0; j + 1 < cuts_.size(); ++j) on_[j] = pulse_on(0.5 * (cuts_[j] + cuts_[j + 1]));
    for (const Run& r : runs_) {
      if (!r.stimulated) {
        rk4_nodes(c_, false, t1 - t0, y, r.begin, r.end);
        continue;
      }
      for (size_t j = 0; j + 1 < cuts_.size(); ++j)
        if (cuts_[j + 1] > cuts_[j]) rk4_nodes(c_, on_[j], cuts_[j + 1] - cuts_[j], y, r.begin, r.end);
    }
  }

  // The first discharge at or after t (infinity: none): before it a resting fibre stays at rest.
  double next_discharge(double t) const {
    for (size_t k = next_; k < dis_.size(); ++k)
      if (dis_[k] + dur_ > t) return dis_[k];
    return std::numeric_limits<double>::infinity();
  }

 private:
  struct Run {
    size_t begin, end;
    bool stimulated;
  };
  bool pulse_on(double t) const {
    for (size_t k = next_; k < dis_.size() && dis_[k] <= t; ++k)
      if (t < dis_[k] + dur_) return true;
    return false;
  }
  CellCoefficients c_;
  const std::vector<double>& dis_;
  double dur_;
  std::vector<Run> runs_;
  size_t next_ = 0;
  std::vector<double> cuts_;
  std::vector<char> on_;
};
}  // namespace

FibreOutput run_fibre(const UnitModel& model, const MonodomainParams& p, double scaling, int n, double h,
                      const std::vector<char>& stimulated, const std::vector<double>& discharges,
                      const std::vector<double>& out_times) {
  if (n < 1 || static_cast<int>(stimulated.size()) != n || out_times.empty() || out_times.front() < 0.0)
    throw std::invalid_argument("run_fibre: inconsistent fibre, stimulus or output times");
  const bool strang = p.splitting == Splitting::strang;
  const double theta = p.diffusion == Diffusion::crank_nicolson ? 0.5 : 1.0;
  const double D = p.diffusivity();
  NodeStates y(static_cast<size_t>(n));
  FibreOutput out;
  out.time = out_times;
  out.u.reserve(out_times.size() * n);
  out.a2.reserve(out_times.size() * n);
  out.arrival.assign(n, -1.0);
  std::vector<double> u_prev(n, 0.0);
  auto sample = [&]() {
    out.u.insert(out.u.end(), y.u.begin(), y.u.end());
    out.a2.insert(out.a2.end(), y.a2.begin(), y.a2.end());
  };
  auto arrivals = [&](double t_prev, double t_now) {
    for (int i = 0; i < n; ++i) {
      const double u = y.u[i];
      if (out.arrival[i] < 0.0 && u_prev[i] < p.arrival_threshold && u >= p.arrival_threshold)
        out.arrival[i] = t_prev + (t_now - t_prev) * (p.arrival_threshold - u_prev[i]) / (u - u_prev[i]);
      u_prev[i] = u;
    }
  };
  CellStep cells(model, scaling, stimulated, discharges);
  // Until the first discharge every right-hand side is zero at rest (no current, c = 0, k0_on = 0)
  // and so is the diffusion of a zero potential: those output intervals are skipped, not stepped.
  bool at_rest = model.bridges.k0_on == 0.0;
  double t = 0.0;
  size_t k = 0;
  while (k < out_times.size() && out_times[k] <= 0.0) {
    sample();
    ++k;
  }
  for (; k < out_times.size(); ++k) {
    const double t1 = out_times[k];
    if (at_rest && cells.next_discharge(t) >= t1) {
      t = t1;
      sample();
      continue;
    }
    at_rest = false;
    const auto m = static_cast<long>(std::ceil((t1 - t) / p.dt * (1.0 - 1e-12)));
    const double dt = (t1 - t) / static_cast<double>(m);
    ImplicitDiffusion diffusion(n, h, D, dt, theta);
    if (strang) {
      cells(y, t, t + 0.5 * dt);
      for (long j = 0; j < m; ++j) {
        const double ts = t + dt * static_cast<double>(j);
        diffusion.step(y.u.data());
        arrivals(ts, ts + dt);
        cells(y, ts + 0.5 * dt, j + 1 < m ? ts + 1.5 * dt : t1);
      }
    } else {
      for (long j = 0; j < m; ++j) {
        const double ts = t + dt * static_cast<double>(j);
        cells(y, ts, j + 1 < m ? ts + dt : t1);
        diffusion.step(y.u.data());
        arrivals(ts, ts + dt);
      }
    }
    out.steps += m;
    t = t1;
    sample();
  }
  return out;
}

}  // namespace mumodel::activity
