// SPDX-License-Identifier: GPL-3.0-or-later
// CVODE driver for one motor unit (BDF + Newton, dense or banded direct solve): the discharge
// current is switched at pulse edges by restarting (CVodeReInit) with a stop time at each edge.
#include "mumodel/activity/integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "mumodel/errors.hpp"

namespace mumodel::activity {

const std::vector<std::pair<std::string, LinearSolver>> kLinearSolvers = {{"dense", LinearSolver::dense},
                                                                          {"band", LinearSolver::band}};

namespace {
// The cross-bridge rows reach two columns either side of the diagonal (see unit_jacobian).
constexpr sunindextype kBand = 2;

struct UserData {
  const UnitModel* model = nullptr;
  double scaling = 1.0;
  bool stimulated = false;
  int copies = 1;
  std::string last_error;
};

int rhs_fn(realtype, N_Vector y, N_Vector ydot, void* ud) {
  auto* d = static_cast<UserData*>(ud);
  const double* yp = N_VGetArrayPointer(y);
  double* fp = N_VGetArrayPointer(ydot);
  membrane_rhs(*d->model, d->stimulated, yp, fp);
  for (int c = 0; c < d->copies; ++c) bridge_rhs(*d->model, d->scaling, yp[kV], yp + kD + 3 * c, fp + kD + 3 * c);
  return 0;
}

int jac_dense(realtype, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
  auto* d = static_cast<UserData*>(ud);
  const double* yp = N_VGetArrayPointer(y);
  SUNMatZero(J);
  double Jm[2][2], Jb[3][4];
  membrane_jacobian(*d->model, yp, Jm);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) SM_ELEMENT_D(J, i, j) = Jm[i][j];
  for (int c = 0; c < d->copies; ++c) {
    const int o = kD + 3 * c;
    bridge_jacobian(*d->model, d->scaling, yp[kV], yp + o, Jb);
    for (int i = 0; i < 3; ++i) {
      SM_ELEMENT_D(J, o + i, kV) = Jb[i][0];
      for (int j = 0; j < 3; ++j) SM_ELEMENT_D(J, o + i, o + j) = Jb[i][j + 1];
    }
  }
  return 0;
}

int jac_band(realtype, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
  auto* d = static_cast<UserData*>(ud);
  Jacobian jac;
  unit_jacobian(*d->model, d->scaling, N_VGetArrayPointer(y), jac);
  for (int i = 0; i < kNumStates; ++i)
    for (int j = std::max(0, i - static_cast<int>(kBand)); j <= std::min(kNumStates - 1, i + static_cast<int>(kBand)); ++j)
      SM_ELEMENT_B(J, i, j) = jac[i][j];
  return 0;
}

void err_fn(int code, const char* module, const char* function, char* msg, void* ud) {
  static_cast<UserData*>(ud)->last_error = std::string(function) + ": " + msg;
}
}  // namespace

struct UnitIntegrator::Impl {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  UserData data;
  bool initialised = false;

  void check(int flag, const char* what) {
    if (flag < 0)
      throw RuntimeError(std::string("CVODE ") + what + " failed (flag " + std::to_string(flag) + ")" +
                         (data.last_error.empty() ? "" : ": " + data.last_error));
  }
  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

UnitIntegrator::UnitIntegrator(const UnitModel& model, const SolverParams& solver, int copies)
    : impl_(new Impl), copies_(copies) {
  Impl& m = *impl_;
  m.data.model = &model;
  m.data.copies = copies;
  const sunindextype n = size();
  // The band solver's layout holds one copy; several copies couple every triple to v.
  const bool band = solver.linear_solver == LinearSolver::band && copies == 1;
  if (SUNContext_Create(nullptr, &m.ctx) != 0) throw RuntimeError("SUNDIALS: cannot create a context");
  m.y = N_VNew_Serial(n, m.ctx);
  m.mem = CVodeCreate(CV_BDF, m.ctx);
  if (!m.y || !m.mem) throw RuntimeError("CVODE: out of memory");
  m.check(CVodeSetErrHandlerFn(m.mem, err_fn, &m.data), "SetErrHandlerFn");
  N_VConst(0.0, m.y);
  m.check(CVodeInit(m.mem, rhs_fn, 0.0, m.y), "Init");
  m.check(CVodeSetUserData(m.mem, &m.data), "SetUserData");
  m.check(CVodeSStolerances(m.mem, solver.rtol, solver.atol), "SStolerances");
  if (band) {
    m.A = SUNBandMatrix(n, kBand, kBand, m.ctx);
    m.LS = SUNLinSol_Band(m.y, m.A, m.ctx);
  } else {
    m.A = SUNDenseMatrix(n, n, m.ctx);
    m.LS = SUNLinSol_Dense(m.y, m.A, m.ctx);
  }
  if (!m.A || !m.LS) throw RuntimeError("CVODE: cannot create the linear solver");
  m.check(CVodeSetLinearSolver(m.mem, m.LS, m.A), "SetLinearSolver");
  m.check(CVodeSetJacFn(m.mem, band ? jac_band : jac_dense), "SetJacFn");
  m.check(CVodeSetMaxNumSteps(m.mem, solver.max_steps), "SetMaxNumSteps");
  if (solver.max_step > 0) m.check(CVodeSetMaxStep(m.mem, solver.max_step), "SetMaxStep");
}

UnitIntegrator::~UnitIntegrator() = default;

State UnitIntegrator::run(double scaling, const std::vector<double>& discharges, double t0, const State& y0,
                          double t_end, const std::vector<double>& out_times, std::vector<State>* samples) {
  if (copies_ != 1) throw RuntimeError("UnitIntegrator: the State form needs one cross-bridge copy");
  std::vector<double> flat;
  const std::vector<double> end = run(scaling, discharges, t0, std::vector<double>(y0.begin(), y0.end()), t_end,
                                      out_times, samples ? &flat : nullptr);
  if (samples) {
    samples->resize(flat.size() / kNumStates);
    for (size_t k = 0; k < samples->size(); ++k)
      std::copy(flat.begin() + k * kNumStates, flat.begin() + (k + 1) * kNumStates, (*samples)[k].begin());
  }
  State out;
  std::copy(end.begin(), end.end(), out.begin());
  return out;
}

std::vector<double> UnitIntegrator::run(double scaling, const std::vector<double>& discharges, double t0,
                                        const std::vector<double>& y0, double t_end,
                                        const std::vector<double>& out_times, std::vector<double>* samples) {
  Impl& m = *impl_;
  m.data.scaling = scaling;
  const double dur = m.data.model->stimulus.duration;
  const int n = size();
  double* yp = N_VGetArrayPointer(m.y);
  std::copy(y0.begin(), y0.begin() + n, yp);
  auto store = [&]() {
    if (samples) samples->insert(samples->end(), yp, yp + n);
  };
  if (samples) {
    samples->clear();
    samples->reserve(out_times.size() * static_cast<size_t>(n));
  }
  size_t k = 0;  // next output time
  // The first pulse that can still be on at t0.
  size_t idx = static_cast<size_t>(std::lower_bound(discharges.begin(), discharges.end(), t0 - dur) - discharges.begin());
  while (idx < discharges.size() && discharges[idx] + dur <= t0) ++idx;

  double t = t0;
  while (true) {
    while (k < out_times.size() && out_times[k] <= t) {
      store();
      ++k;
    }
    if (t >= t_end) break;
    double seg_end;
    if (idx < discharges.size() && discharges[idx] <= t) {
      m.data.stimulated = true;
      seg_end = std::min(discharges[idx] + dur, t_end);
      ++idx;
    } else {
      m.data.stimulated = false;
      seg_end = idx < discharges.size() ? std::min(discharges[idx], t_end) : t_end;
    }
    // Segments shorter than rounding leave the state as it is.
    if (seg_end - t > 1e-13 * std::max(1.0, std::fabs(t))) {
      m.check(CVodeReInit(m.mem, t, m.y), "ReInit");
      m.check(CVodeSetStopTime(m.mem, seg_end), "SetStopTime");
      ++stats_.restarts;
      realtype tret = t;
      while (k < out_times.size() && out_times[k] <= seg_end) {
        // An output time within rounding of the current one takes the current state.
        if (out_times[k] - tret > 1e-13 * std::max(1.0, std::fabs(tret)))
          m.check(CVode(m.mem, out_times[k], m.y, &tret, CV_NORMAL), "solve");
        store();
        ++k;
      }
      if (seg_end - tret > 1e-13 * std::max(1.0, std::fabs(tret)))
        m.check(CVode(m.mem, seg_end, m.y, &tret, CV_NORMAL), "solve");
      long nfe = 0, nst = 0, nje = 0;
      CVodeGetNumRhsEvals(m.mem, &nfe);
      CVodeGetNumSteps(m.mem, &nst);
      CVodeGetNumJacEvals(m.mem, &nje);
      stats_.rhs_evals += nfe;
      stats_.steps += nst;
      stats_.jac_evals += nje;
    }
    t = seg_end;
  }
  // A caller reading samples by index must get one row per output time.
  if (k != out_times.size())
    throw RuntimeError("UnitIntegrator: output time " + std::to_string(out_times[k]) + " s lies after the end of the run (" +
                       std::to_string(t_end) + " s)");
  return std::vector<double>(yp, yp + n);
}

}  // namespace mumodel::activity
