// SPDX-License-Identifier: GPL-3.0-or-later
// CVODE (BDF, Newton, dense or banded direct solve) for one motor unit's membrane + cross-bridge
// system; restarted at every pulse edge so no discharge current is stepped over.
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mumodel/activity/model.hpp"

namespace mumodel::activity {

// CVODE's direct linear solve: dense, or banded (half-bandwidth 2; one unit's system only).
enum class LinearSolver { dense, band };
extern const std::vector<std::pair<std::string, LinearSolver>> kLinearSolvers;

struct SolverParams {
  double rtol = 1e-6;
  double atol = 1e-9;
  LinearSolver linear_solver = LinearSolver::dense;
  long max_steps = 100000;             // per segment between pulse edges
  double max_step = 0.0;               // [s], 0: unbounded (pulse edges are restarts anyway)
};

struct SolverStats {
  long rhs_evals = 0, steps = 0, jac_evals = 0, restarts = 0;
  SolverStats& operator+=(const SolverStats& o) {
    rhs_evals += o.rhs_evals;
    steps += o.steps;
    jac_evals += o.jac_evals;
    restarts += o.restarts;
    return *this;
  }
};

// One CVODE instance, reused across units and segments (one per thread: not thread-safe). The
// system is one membrane (u, v) driving `copies` cross-bridge triples (D, A1, A2): one copy is a
// motor unit; several copies share the membrane's steps (the normalisation's affine map).
class UnitIntegrator {
 public:
  UnitIntegrator(const UnitModel& model, const SolverParams& solver, int copies = 1);
  ~UnitIntegrator();
  UnitIntegrator(const UnitIntegrator&) = delete;
  UnitIntegrator& operator=(const UnitIntegrator&) = delete;

  int size() const { return 2 + 3 * copies_; }
  // Integrates from (t0, y0) to t_end with a pulse starting at every time in `discharges`
  // (sorted; pulses must not overlap), storing the state at each of `out_times` (sorted, in
  // [t0, t_end]) row by row into `samples` when given. Returns the state at t_end.
  // RuntimeError when CVODE fails.
  std::vector<double> run(double scaling, const std::vector<double>& discharges, double t0,
                          const std::vector<double>& y0, double t_end, const std::vector<double>& out_times,
                          std::vector<double>* samples);
  // The one-copy form with the state as an array.
  State run(double scaling, const std::vector<double>& discharges, double t0, const State& y0, double t_end,
            const std::vector<double>& out_times, std::vector<State>* samples);
  const SolverStats& stats() const { return stats_; }
  void reset_stats() { stats_ = SolverStats{}; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  SolverStats stats_;
  int copies_;
};

}  // namespace mumodel::activity
