// SPDX-License-Identifier: GPL-3.0-or-later
// Quasi-static time stepping with Newton-Raphson (residual and energy tests), bisection
// cut-back on non-convergence or J <= 0, and the per-step history fe-solve writes.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/mechanics/activation.hpp"
#include "mumodel/mechanics/boundary.hpp"
#include "mumodel/mechanics/failure_report.hpp"
#include "mumodel/mechanics/model.hpp"
#include "mumodel/mechanics/newton_system.hpp"
#include "mumodel/mechanics/predictor.hpp"
#include "mumodel/mechanics/reused_factorisation.hpp"

namespace mumodel::mechanics {

struct NewtonOptions {
  int max_iterations = 25;
  double residual_rtol = 1e-8;   // ||R_free|| relative to the step's force scale
  double residual_atol = 1e-12;  // [N] a residual this small converges regardless
  double energy_rtol = 1e-12;    // |du_{k-1} . R_k| relative to |du_0 . R_0|
  double stall_rtol = 1e-6;      // round-off floor acceptance (see solver.cpp)
  double divergence = 1e8;       // residual growth over the scale that aborts the attempt
  int rises_allowed = 0;         // residual rises after the first iteration before an attempt is abandoned
  double chord_factor = 0.1;     // see read_newton: when an iteration keeps the last tangent (0: never)
  bool extrapolate = true;       // start each step from the last increments extrapolated
  int predictor_order = 3;       // highest degree of that extrapolation
  bool adapt_substeps = true;    // start a step with the bisections the previous one needed
  int max_cutbacks = 8;          // bisections of one output step
  LinearBackend linear_solver = LinearBackend::automatic;
  double pivot_threshold = 1e-3;  // MUMPS CNTL(1)
  // automatic: single (MUMPS LDL^T in float, a GMRES preconditioner) when the factorisation is
  // reused and the backend has single precision, else double (resolved_factor_precision).
  FactorPrecision factor_precision = FactorPrecision::automatic;
  int blas_threads = 1;
  KrylovOptions krylov;
};

// The state whose tangent the held factorisation belongs to: a checkpoint stores it so that a
// resumed run refactorises the same matrix and continues bit-identically.
struct PreconditionerState {
  bool valid = false;
  bool stale = false;   // the next system is refactorised
  int solver_mode = 0;  // LinearSolver::mode() after the factorisation
  Eigen::VectorXd u;
  std::vector<double> alpha;
};

// What else the solver carries from one step to the next: the held factorisation's state, the
// last converged increments (the extrapolated predictor) and the bisections the next step starts
// with. A checkpoint stores all of it, so a resumed run is the uninterrupted run's bytes.
struct CarriedState {
  PreconditionerState preconditioner;
  PastIncrements past;  // the last converged (sub)steps' increments, newest first
  int order = 1;        // the predictor's degree for the next step (predictor.hpp)
  int depth = 0;        // the next step is first split into 2^depth substeps
};

struct OutputOptions {
  int every = 10;  // keep the displacement field every this many steps (and the last)
};

// What fe-solve records; a checkpoint stores the same plus the state.
struct History {
  std::vector<double> time;
  std::vector<std::int32_t> iterations, cutbacks;
  std::vector<double> residual, mean_activation;
  std::vector<std::int64_t> residual_offsets{0};  // CSR over steps of every logged residual
  std::vector<double> residual_log;
  std::vector<std::string> reaction_sets;
  std::map<std::string, std::vector<double>> force, moment;  // n_steps x 3, row-major
  std::vector<std::int64_t> snap_step;
  std::vector<double> snap_time;
  std::vector<std::vector<double>> snap_u, snap_alpha, snap_J, snap_stretch;  // per node x3 / per cell
  size_t n_steps() const { return time.size(); }
};

// The precision the factorisation takes: automatic is single where the factorisation is reused
// anyway and the backend has single precision (every system then goes through GMRES), double
// otherwise (a factorisation per system stays exact); double and single are themselves.
FactorPrecision resolved_factor_precision(const NewtonOptions& o);
// The newton section; after parsing, the derived values are set (the resolved factor precision,
// which the effective config records in place of "auto").
NewtonOptions read_newton(Config& cfg);

class Simulation {
 public:
  // On one process, over a Model (defined beside SerialSystem).
  Simulation(Model& model, const Boundary& bc, const ActivationField& act, const std::vector<double>& times,
             const NewtonOptions& newton, const OutputOptions& out, bool quiet, bool verbose);
  // Over any NewtonSystem of `mesh` (e.g. a distributed one).
  Simulation(std::unique_ptr<NewtonSystem> system, const Mesh& mesh, const Boundary& bc,
             const ActivationField& act, const std::vector<double>& times, const NewtonOptions& newton,
             const OutputOptions& out, bool quiet, bool verbose);
  // Advances from step `first` (u is the state after step first-1, zero for first == 0) to the
  // end. after_step(step, u, history) runs after each recorded step (checkpoints, signals).
  // RuntimeError when a step fails after all cut-backs. u and the history's snapshots are this
  // process's rows (the system's layout): the owned nodes' dofs and the owned cells.
  void run(size_t first, Eigen::VectorXd& u, History& h,
           const std::function<void(size_t, const Eigen::VectorXd&, const History&)>& after_step);

  // Takes over a checkpointed carried state and refactorises its preconditioner's tangent.
  // False when that tangent is singular.
  bool restore(const CarriedState& s);
  // Called (on every process) when a step fails after all cut-backs, before run() throws; what it
  // returns is appended to the error message (fe-solve: the failure artefact it wrote).
  void on_failure(std::function<std::string(const FailedStep&)> f) { on_failure_ = std::move(f); }
  const CarriedState& carried() const { return carried_; }

  // Timings accumulated over run() [s] and counts, for the benchmark; the linear solves' own
  // counters are in linear() (one-process runs) or system().
  double assembly_seconds = 0;
  long assemblies = 0, tangent_assemblies = 0, chord_steps = 0;
  const ReusedFactorisation& linear() const;
  const NewtonSystem& system() const { return *sys_; }

 private:
  struct Loads {
    double t = 0;  // [s]
    std::vector<double> alpha;
    Eigen::VectorXd u_fixed;  // prescribed values on constrained dofs, zero elsewhere
    Eigen::VectorXd f_ext;
  };
  Loads loads_at(double t) const;
  static Loads mix(const Loads& a, const Loads& b, double s);
  bool newton(Eigen::VectorXd& u, const Loads& from, const Loads& to, int& iterations, double& residual,
              std::vector<double>& log);
  bool attempt(Eigen::VectorXd& u, const Loads& from, const Loads& to, int depth, int& iterations,
               int& cutbacks, double& residual, std::vector<double>& log, int& last_depth);
  int predictor_degree() const;
  double dot(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;  // over all processes
  double norm(const Eigen::VectorXd& v) const;
  Eigen::VectorXd owned_rows(const Eigen::VectorXd& global) const;
  bool start_extrapolated(Eigen::VectorXd& u, const Loads& from, const Loads& to, Eigen::VectorXd& R,
                          double& energy);
  void record(size_t step, const Eigen::VectorXd& u, const Loads& L, History& h, int iterations, int cutbacks,
              double residual, const std::vector<double>& log);
  double assemble(const Eigen::VectorXd& u, const Loads& L, Eigen::VectorXd& R, bool tangent, bool& ok);
  // `converged`: the residual at which this Newton attempt converges [N].
  bool solve(const Eigen::VectorXd& u, const Loads& to, const Eigen::VectorXd& b, Eigen::VectorXd& x,
             double converged);

  std::unique_ptr<NewtonSystem> sys_;
  const Mesh& mesh_;
  const Boundary& bc_;
  const ActivationField& act_;
  std::vector<double> times_;
  NewtonOptions opt_;
  OutputOptions out_;
  bool quiet_, verbose_;
  void project_free(Eigen::VectorXd& v) const;           // zero on constrained dofs and sliding normals
  std::vector<char> constrained_;                        // owned dofs
  std::vector<int> slide_frame_;                         // per owned node: its sliding frame or -1
  std::vector<std::vector<Eigen::Index>> dirichlet_at_;  // per Dirichlet set: its owned nodes' positions
  std::vector<std::vector<Eigen::Index>> reaction_at_;   // per reaction set
  // Per reaction set that is also a sliding set, per node of reaction_at_: its share of the
  // node's reaction (reaction_shares in sliding.hpp); empty for other sets.
  std::vector<std::vector<Mat3>> reaction_share_;
  Eigen::VectorXd tangent_at_;  // the state the system's tangent was last assembled at
  Eigen::VectorXd f_int_;       // internal forces of the last assembly
  CarriedState carried_;
  // The failure diagnostics: the last converged (sub)state, the last failed Newton attempt's
  // final iterate, and what it is made of (the last residual assembled, the last correction).
  std::function<std::string(const FailedStep&)> on_failure_;
  FailureState converged_, failed_;
  Eigen::VectorXd last_R_, last_R_u_, last_du_;
  bool tight_ = false;    // this attempt solves every system to krylov_rtol (krylov_tighten)
  double last_rtol_ = 0;  // the tolerance the last system was solved to
};

}  // namespace mumodel::mechanics
