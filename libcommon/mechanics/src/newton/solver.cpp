// SPDX-License-Identifier: GPL-3.0-or-later
// Newton-Raphson for the quasi-static balance with Dirichlet elimination by identity rows, an
// extrapolated (or, for the first step, linearised) predictor, bisection cut-back of failed
// steps, and steps that start with the bisections the previous step needed.
#include "mumodel/mechanics/solver.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "mumodel/errors.hpp"
#include "mumodel/mechanics/krylov_tolerance.hpp"
#include "mumodel/progress.hpp"

namespace mumodel::mechanics {

using Eigen::VectorXd;

FactorPrecision resolved_factor_precision(const NewtonOptions& o) {
  if (o.factor_precision != FactorPrecision::automatic) return o.factor_precision;
  return has_single_precision(o.linear_solver) && o.krylov.reuse ? FactorPrecision::single_precision
                                                                 : FactorPrecision::double_precision;
}

namespace {
// After parsing: the one combination the choices cannot refuse alone, and the resolved
// precision, which the parameters record (a result says which factorisation it had).
void derive(Config& c, NewtonOptions& o) {
  if (o.factor_precision == FactorPrecision::single_precision && !has_single_precision(o.linear_solver))
    c.fail("factor_precision", "'double' or 'auto' with linear_solver '" +
                                   name_of(o.linear_solver, kLinearBackends) +
                                   "' (single precision is MUMPS only: linear_solver auto or mumps)");
  o.factor_precision = resolved_factor_precision(o);
  c.record("factor_precision", name_of(o.factor_precision, kFactorPrecisions));
}
}  // namespace

NewtonOptions read_newton(Config& c) {
  const NewtonOptions d;  // the defaults
  NewtonOptions o;
  o.max_iterations = static_cast<int>(
      c.integer("max_iterations", d.max_iterations, 1, 1000, "Newton iterations per attempt"));
  o.residual_rtol =
      c.number("residual_rtol", d.residual_rtol, Range::positive(), "1",
               "residual norm over the step's force scale (largest of first residual and |f_int|)");
  o.residual_atol = c.number("residual_atol", d.residual_atol, Range::at_least(0), "N",
                             "residual norm that converges regardless");
  o.energy_rtol = c.number("energy_rtol", d.energy_rtol, Range::positive(), "1",
                           "|du_(k-1) . R_k| over |du_0 . R_0| (energy test)");
  o.stall_rtol =
      c.number("stall_rtol", d.stall_rtol, Range::positive(), "1",
               "a residual below stall_rtol * scale that stops decreasing is the round-off floor: converged");
  o.divergence = c.number("divergence", d.divergence, Range::positive(), "1",
                          "residual over scale that abandons an attempt");
  o.rises_allowed = static_cast<int>(c.integer(
      "rises_allowed", d.rises_allowed, 0, 1000,
      "residual rises (iteration k >= 2 above k-1) tolerated before the attempt is abandoned and cut back"));
  o.chord_factor = c.number(
      "chord_factor", d.chord_factor, Range::at_least(0), "1",
      "a Newton iteration solves with the last tangent instead of assembling a new one (a chord step) when "
      "its "
      "residual r_k, falling on at the rate of its last decrease (to r_k^2 / r_(k-1)), would be below "
      "chord_factor "
      "x the converged residual: that close to convergence the tangent barely changes. A chord step that "
      "does "
      "not converge is followed by a full one; the residual and energy tests are unchanged (0: never)");
  o.extrapolate =
      c.boolean("extrapolate", d.extrapolate,
                "start each step from the last converged states extrapolated to the step's end "
                "(false: from the last state, with the linearised prescribed-displacement predictor)");
  o.predictor_order = static_cast<int>(c.integer("predictor_order", d.predictor_order, 1, 5,
                                                 "highest degree of that extrapolation: each step uses the "
                                                 "degree (1 to this, as far as the converged steps "
                                                 "so far allow) that would have predicted the last step "
                                                 "best; 1 is the last increment scaled to the step"));
  o.adapt_substeps =
      c.boolean("adapt_substeps", d.adapt_substeps,
                "start a step with the bisections the previous step's last substep needed, one fewer "
                "after a step that needed none (false: every step starts whole)");
  o.max_cutbacks = static_cast<int>(
      c.integer("max_cutbacks", d.max_cutbacks, 0, 30, "bisections of a step before giving up"));
  o.linear_solver = c.choice("linear_solver", d.linear_solver, kLinearBackends,
                             "sparse direct solver: CHOLMOD Cholesky, MUMPS LDL^T, UMFPACK LU, or auto "
                             "(Cholesky, LDL^T when indefinite; with factor_precision single, MUMPS LDL^T "
                             "throughout)");
  o.pivot_threshold =
      c.number("pivot_threshold", d.pivot_threshold, Range{0.0, 1.0, true, true}, "1",
               "LDL^T (MUMPS) pivoting threshold: a pivot is kept when at least this fraction of "
               "its column's largest entry; smaller is faster, 0 never pivots");
  o.blas_threads = static_cast<int>(
      c.integer("blas_threads", d.blas_threads, 1, 256,
                "BLAS (OpenBLAS) threads in the factorisations: 2 gains about 15 % on an idle 2-core machine "
                "and costs up to 7 times on a busy one"));
  o.krylov.reuse = c.boolean("reuse_factorisation", d.krylov.reuse,
                             "solve Newton systems by GMRES preconditioned with the last factorisation, "
                             "refactorising only when GMRES is slow (false: factorise every system)");
  o.krylov.rtol =
      c.number("krylov_rtol", d.krylov.rtol, Range{0.0, 1.0, true, true}, "1",
               "GMRES tolerance: residual over right-hand side (tight, as near a material instability a "
               "loosely solved step finds a less accurate equilibrium)");
  o.krylov.forcing = c.number(
      "krylov_forcing", d.krylov.forcing, Range::closed(0.0, 1.0), "1",
      "each Newton system is solved to a relative residual of krylov_forcing x (the residual at which Newton "
      "converges) / (the system's right-hand side), never tighter than krylov_rtol: accuracy beyond what the "
      "residual test can see is wasted work (0: every system to krylov_rtol)");
  o.krylov.tighten = c.boolean(
      "krylov_tighten", d.krylov.tighten,
      "once Newton's residual rises, or falls by less than half, in an iteration, the rest of that attempt "
      "solves every system to krylov_rtol; a rise after a system solved more loosely first redoes that "
      "system "
      "so, from the iterate before (near a limit point a loose solve's error lies along the soft mode); "
      "false: "
      "the forcing alone");
  o.krylov.max_iterations =
      static_cast<int>(c.integer("krylov_max_iterations", d.krylov.max_iterations, 1, 1000,
                                 "GMRES iterations before the tangent is refactorised at once"));
  o.krylov.give_up_from = static_cast<int>(c.integer(
      "krylov_give_up_from", d.krylov.give_up_from, 0, 1000,
      "from this GMRES iteration on, a solve whose mean residual reduction per iteration so far, continued "
      "to "
      "krylov_max_iterations, would not reach its tolerance is given up and the tangent refactorised at once "
      "(0: never)"));
  o.krylov.refactor_iterations =
      static_cast<int>(c.integer("krylov_refactor_iterations", d.krylov.refactor_iterations, 0, 1000,
                                 "a GMRES solve that needed more refactorises the next system"));
  o.factor_precision = c.choice(
      "factor_precision", d.factor_precision, kFactorPrecisions,
      "precision of the factorisation: single (MUMPS LDL^T in float: half the memory and triangular-solve "
      "traffic; a preconditioner only, every system then solved by GMRES in double), double, or "
      "auto: single when the factorisation is reused anyway (reuse_factorisation) and the backend is MUMPS "
      "(linear_solver auto or mumps), double otherwise; the resolved value is recorded");
  derive(c, o);
  return o;
}

Simulation::Simulation(std::unique_ptr<NewtonSystem> system, const Mesh& mesh, const Boundary& bc,
                       const ActivationField& act, const std::vector<double>& times,
                       const NewtonOptions& newton, const OutputOptions& out, bool quiet, bool verbose)
    : sys_(std::move(system)),
      mesh_(mesh),
      bc_(bc),
      act_(act),
      times_(times),
      opt_(newton),
      out_(out),
      quiet_(quiet),
      verbose_(verbose) {
  if (act.n_points() != static_cast<std::int64_t>(sys_->layout().cells.size()) * sys_->n_qp())
    throw std::logic_error("Simulation: the activation field does not cover the system's cells");
  // The boundary's node sets as positions among the owned nodes (sorted), each in its set's order.
  const std::vector<std::int64_t>& owned = sys_->layout().own.nodes;
  const auto local = [&](const std::vector<std::int64_t>& nodes) {
    std::vector<Eigen::Index> at;
    for (std::int64_t a : nodes) {
      const auto it = std::lower_bound(owned.begin(), owned.end(), a);
      if (it != owned.end() && *it == a) at.push_back(it - owned.begin());
    }
    return at;
  };
  for (const auto& d : bc.dirichlet) dirichlet_at_.push_back(local(d.nodes));
  for (const auto& r : bc.reactions) reaction_at_.push_back(local(r.nodes));
  const std::vector<char> all = constrained_dofs(bc, sys_->n_dof());
  constrained_.resize(static_cast<size_t>(sys_->n_local()));
  for (size_t i = 0; i < owned.size(); ++i)
    for (int k = 0; k < 3; ++k) constrained_[3 * i + k] = all[3 * static_cast<size_t>(owned[i]) + k];
  slide_frame_ = frame_index(bc.frames, owned);
  // A node on several sliding sets (an edge of two planes) splits its reaction among them.
  std::map<std::int64_t, std::vector<std::pair<size_t, Vec3>>> normals_at;
  for (size_t j = 0; j < bc.sliding.size(); ++j)
    for (size_t i = 0; i < bc.sliding[j].nodes.size(); ++i)
      normals_at[bc.sliding[j].nodes[i]].emplace_back(j, bc.sliding[j].normal[i]);
  reaction_share_.resize(bc.reactions.size());
  for (size_t s = 0; s < bc.reactions.size(); ++s)
    for (size_t j = 0; j < bc.sliding.size(); ++j) {
      if (bc.sliding[j].set != bc.reactions[s].set) continue;
      for (Eigen::Index i : reaction_at_[s]) {
        const auto& at = normals_at.at(owned[static_cast<size_t>(i)]);
        std::vector<Vec3> n;
        size_t mine = 0;
        for (const auto& [set, normal] : at) {
          if (set == j) mine = n.size();
          n.push_back(normal);
        }
        reaction_share_[s].push_back(reaction_shares(n)[mine]);
      }
      break;
    }
}

void Simulation::project_free(VectorXd& v) const {
  for (int i = 0; i < v.size(); ++i)
    if (constrained_[i]) v[i] = 0.0;
  project_normals(v, slide_frame_, bc_.frames, false);
}

double Simulation::dot(const VectorXd& a, const VectorXd& b) const { return sys_->sum(a.dot(b)); }
double Simulation::norm(const VectorXd& v) const { return std::sqrt(sys_->sum(v.squaredNorm())); }

// The owned rows of a whole-mesh vector.
VectorXd Simulation::owned_rows(const VectorXd& global) const {
  const std::vector<std::int64_t>& owned = sys_->layout().own.nodes;
  if (!sys_->layout().distributed) return global;
  VectorXd v(sys_->n_local());
  for (size_t i = 0; i < owned.size(); ++i)
    v.segment<3>(3 * static_cast<Eigen::Index>(i)) = global.segment<3>(3 * owned[i]);
  return v;
}

Simulation::Loads Simulation::loads_at(double t) const {
  Loads L;
  L.t = t;
  L.alpha = act_.at(t);
  L.u_fixed = VectorXd::Zero(sys_->n_local());
  for (size_t s = 0; s < bc_.dirichlet.size(); ++s) {
    const double v = bc_.dirichlet[s].value.at(t);
    for (Eigen::Index i : dirichlet_at_[s]) L.u_fixed[3 * i + bc_.dirichlet[s].component] = v;
  }
  L.f_ext =
      bc_.traction.empty() ? VectorXd::Zero(sys_->n_local()) : owned_rows(external_forces(mesh_, bc_, t));
  return L;
}

Simulation::Loads Simulation::mix(const Loads& a, const Loads& b, double s) {
  Loads L;
  L.t = (1 - s) * a.t + s * b.t;
  L.alpha.resize(a.alpha.size());
  for (size_t i = 0; i < a.alpha.size(); ++i) L.alpha[i] = (1 - s) * a.alpha[i] + s * b.alpha[i];
  L.u_fixed = (1 - s) * a.u_fixed + s * b.u_fixed;
  L.f_ext = (1 - s) * a.f_ext + s * b.f_ext;
  return L;
}

double Simulation::assemble(const VectorXd& u, const Loads& L, VectorXd& R, bool tangent, bool& ok) {
  const auto t0 = std::chrono::steady_clock::now();
  ok = sys_->assemble(u, f_int_, tangent);
  assembly_seconds += seconds_since(t0);
  ++assemblies;
  if (tangent) ++tangent_assemblies, tangent_at_ = u;
  R = f_int_ - L.f_ext;
  project_free(R);
  if (ok && on_failure_) last_R_ = R, last_R_u_ = u;
  return norm(R);
}

// Solves with the tangent assembled last, at u with the loads `to`: the state a refactorisation
// belongs to.
bool Simulation::solve(const VectorXd& u, const Loads& to, const VectorXd& b, VectorXd& x, double converged) {
  const auto t0 = std::chrono::steady_clock::now();
  SolveReport rep;
  last_rtol_ = tight_ ? opt_.krylov.rtol : forcing_tolerance(opt_.krylov, converged, norm(b));
  const bool solved = sys_->solve(b, x, rep, last_rtol_);
  if (!rep.fallback.empty() && !quiet_)
    std::fprintf(stderr, "fe-solve: t = %.6g s: %s\n", to.t, rep.fallback.c_str());
  if (verbose_ && !quiet_) {
    const auto krylov = [](int n) { return "Krylov " + std::to_string(n) + " iterations"; };
    std::string what = krylov(rep.krylov_iterations);
    if (rep.refactorised) {
      what = "factorised (" + rep.backend + ")" + (rep.krylov_iterations > 0 ? ", " + what : std::string());
      if (rep.failed_iterations > 0) what = krylov(rep.failed_iterations) + " failed, " + what;
    }
    std::fprintf(stderr, "fe-solve:     linear solve: %s, %.2f s\n", what.c_str(), seconds_since(t0));
  }
  auto& prec = carried_.preconditioner;
  if (rep.refactorised) {
    prec.valid = sys_->has_factor();
    prec.u = tangent_at_;  // u itself after a chord step
    prec.alpha = to.alpha;
  }
  prec.stale = sys_->stale();
  prec.solver_mode = sys_->solver_mode();
  return solved;
}

bool Simulation::newton(VectorXd& u, const Loads& from, const Loads& to, int& iterations, double& residual,
                        std::vector<double>& log) {
  sys_->set_activation(to.alpha);
  tight_ = false;
  last_du_.resize(0);
  VectorXd du_c = to.u_fixed - from.u_fixed;
  VectorXd R, rhs;
  bool ok = false;
  double e_predicted = 0;
  if (start_extrapolated(u, from, to, R, e_predicted)) {
    du_c.setZero();  // u already holds the new prescribed values
    rhs = -R;
  } else {
    assemble(u, to, R, true, ok);
    if (!ok) return false;
    // Linearised predictor: moving the prescribed dofs by du_c changes the free residual by K_fc du_c.
    rhs = -(R + sys_->tangent_times(du_c));
    project_free(rhs);
  }
  const double r0 = norm(rhs);
  const double scale = std::max({r0, norm(f_int_), norm(to.f_ext)});
  const double converged = std::max(opt_.residual_rtol * scale, opt_.residual_atol);
  log.push_back(r0);
  if (verbose_ && !quiet_) std::fprintf(stderr, "fe-solve:   iteration 0 residual %.6e N\n", r0);
  VectorXd du;
  if (sys_->sum(du_c.squaredNorm()) == 0.0 && r0 <= opt_.residual_atol) {
    iterations = 0;
    residual = r0;
    return true;
  }
  if (!solve(u, to, rhs, du, converged)) return false;
  u += du_c + du;
  last_du_ = du_c + du;
  VectorXd last_rhs = rhs;  // of the last solve, for a correction redone more tightly
  // The energy test's reference is the step's energy; after a prediction the first correction
  // carries only a part of it.
  const double e0 = std::max(std::abs(dot(du, rhs)), e_predicted);
  int rises = 0;
  bool chord_last = false;
  for (int k = 1; k <= opt_.max_iterations; ++k) {
    iterations = k;  // failed attempts count too: they are work done
    const double r = assemble(u, to, R, false, ok);
    if (!ok) return false;
    log.push_back(r);
    if (verbose_ && !quiet_) std::fprintf(stderr, "fe-solve:   iteration %d residual %.6e N\n", k, r);
    if (!std::isfinite(r) || r > opt_.divergence * std::max(scale, opt_.residual_atol)) return false;
    const double e = std::abs(dot(du, R));
    // Quadratic convergence cannot stall above round-off: a residual that stops decreasing while
    // below stall_rtol * scale, or near the estimated floor of cancelling tendon stresses, is
    // that floor.
    const bool stalled = k >= 2 && r >= 0.5 * log[log.size() - 2] &&
                         r <= std::max(opt_.stall_rtol * scale, 100.0 * sys_->roundoff_force());
    if (r <= opt_.residual_atol || stalled ||
        (r <= opt_.residual_rtol * scale && (e0 == 0.0 || e <= opt_.energy_rtol * e0))) {
      residual = r;
      return true;
    }
    const bool rose = k >= 2 && r > log[log.size() - 2];
    if (opt_.krylov.tighten && k >= 2 && r >= 0.5 * log[log.size() - 2] && !tight_) {
      // Slow or rising: the forcing's slack may be what Newton lacks (inexact Newton near a
      // limit point), so the rest of the attempt is solved to krylov_rtol. A rise after a loose
      // solve redoes that correction so, from the iterate before, with the same tangent.
      tight_ = true;
      if (rose && last_rtol_ > opt_.krylov.rtol) {
        if (verbose_ && !quiet_)
          std::fprintf(stderr, "fe-solve:   residual rose: correction redone to krylov_rtol\n");
        u -= du;
        log.pop_back();
        if (!solve(u, to, last_rhs, du, converged)) return false;
        u += du;
        last_du_ = du;
        chord_last = false;
        continue;
      }
    }
    // Newton's residual falls once it is in its basin; a rise means it is not (near a material
    // instability it wanders along a soft mode), and a smaller step is cheaper than more tries.
    if (rose && ++rises > opt_.rises_allowed) {
      if (verbose_ && !quiet_) std::fprintf(stderr, "fe-solve:   residual rose: attempt abandoned\n");
      return false;
    }
    // Near convergence the remaining correction barely moves the tangent: the last one serves (a
    // chord step) and its assembly is saved. A chord step contracts the residual by about the
    // ratio of Newton's last decrease, r_k / r_(k-1); one that does not converge is followed by a
    // full Newton step.
    const double previous = log[log.size() - 2];
    const bool chord = !chord_last && previous > 0 && r * r <= opt_.chord_factor * converged * previous;
    chord_last = chord;
    if (!chord) {
      assemble(u, to, R, true, ok);
      if (!ok) return false;
    } else {
      ++chord_steps;
      if (verbose_ && !quiet_) std::fprintf(stderr, "fe-solve:     chord step: the last tangent kept\n");
    }
    last_rhs = -R;
    if (!solve(u, to, last_rhs, du, converged)) return false;
    u += du;
    last_du_ = du;
  }
  return false;
}

// The degree the next step extrapolates with: the chosen one, as far as the history allows (0:
// no history yet, the linearised predictor).
int Simulation::predictor_degree() const {
  return std::min(carried_.order, static_cast<int>(carried_.past.size()));
}

// The predicted state: the polynomial through the last converged states extrapolated to the
// step's end (predictor.hpp), with the prescribed dofs at their new values; the tangent and R
// assembled there, and the prediction's tangent energy |p . K p|. False (u untouched) when there
// is no increment yet or a Jacobian of the prediction is non-positive.
bool Simulation::start_extrapolated(VectorXd& u, const Loads& from, const Loads& to, VectorXd& R,
                                    double& energy) {
  const PastIncrements& past = carried_.past;
  if (!opt_.extrapolate || past.size() == 0 || past.increments[0].size() != u.size()) return false;
  const double h = to.t - from.t;
  if (!(h > 0)) return false;
  VectorXd trial = extrapolate(u, past, h, predictor_degree());
  for (int i = 0; i < trial.size(); ++i)
    if (constrained_[i]) trial[i] = u[i] + (to.u_fixed[i] - from.u_fixed[i]);
  project_normals(trial, slide_frame_, bc_.frames, false);  // sliding nodes stay on their planes
  bool ok = false;
  assemble(trial, to, R, true, ok);
  if (!ok) return false;
  const VectorXd p = trial - u;
  energy = std::abs(dot(p, sys_->tangent_times(p)));
  u = trial;
  return true;
}

bool Simulation::attempt(VectorXd& u, const Loads& from, const Loads& to, int depth, int& iterations,
                         int& cutbacks, double& residual, std::vector<double>& log, int& last_depth) {
  VectorXd trial = u;
  int it = 0;
  bool converged = newton(trial, from, to, it, residual, log);
  if (!converged) {
    // The iterative paths' last resort for the attempt (parallel.fallback_retry): redone from
    // the same start on the factorisation, before the step is cut back.
    const std::string redo = sys_->redo_with_factor();
    if (!redo.empty()) {
      if (!quiet_)
        std::fprintf(stderr,
                     "fe-solve: t = %.6g s: Newton failed with the iterative solver (%d iterations): this "
                     "attempt is redone with %s for every system\n",
                     to.t, it, redo.c_str());
      iterations += it;
      it = 0;
      trial = u;
      converged = newton(trial, from, to, it, residual, log);
    }
  }
  if (converged) {
    const double h = to.t - from.t;
    PastIncrements& past = carried_.past;
    // The next step's degree: the one that would have foreseen this step best from the history
    // this step had; one higher, while the history grows, when that was the highest it allowed.
    // A step of no duration (a first output time at the start) has no rate to extrapolate.
    if (h > 0) {
      if (past.size() > 0) {
        const int top = std::min(opt_.predictor_order, static_cast<int>(past.size()));
        const int best =
            best_order(u, trial, past, h, top, constrained_, [this](double e) { return sys_->sum(e); });
        carried_.order = best == top && top < opt_.predictor_order ? best + 1 : best;
      }
      past.push(trial - u, h, static_cast<size_t>(opt_.predictor_order));
    }
    u = trial;
    iterations += it;
    last_depth = depth;
    if (on_failure_) converged_ = FailureState{to.t, u, to.alpha, last_R_, {}, true};
    return true;
  }
  iterations += it;
  if (on_failure_) {
    const bool here = last_R_u_.size() == trial.size() && last_R_u_ == trial;
    failed_ = FailureState{to.t, trial, to.alpha, last_R_, last_du_, here};
  }
  if (depth >= opt_.max_cutbacks) return false;
  ++cutbacks;
  const Loads mid = mix(from, to, 0.5);
  if (!attempt(u, from, mid, depth + 1, iterations, cutbacks, residual, log, last_depth)) return false;
  return attempt(u, mid, to, depth + 1, iterations, cutbacks, residual, log, last_depth);
}

void Simulation::record(size_t step, const VectorXd& u, const Loads& L, History& h, int iterations,
                        int cutbacks, double residual, const std::vector<double>& log) {
  const Mesh& mesh = mesh_;
  h.time.push_back(times_[step]);
  h.iterations.push_back(iterations);
  h.cutbacks.push_back(cutbacks);
  h.residual.push_back(residual);
  h.residual_log.insert(h.residual_log.end(), log.begin(), log.end());
  h.residual_offsets.push_back(static_cast<std::int64_t>(h.residual_log.size()));
  // Sums over this process's cells and nodes, then over all processes.
  const LocalLayout& lay = sys_->layout();
  const auto& wv = sys_->point_volumes();
  const int nq = sys_->n_qp();
  double act[2] = {0, 0};
  for (std::int64_t i : lay.owned_at) {
    if (!(mesh.gamma[lay.cells[i]] > 0)) continue;
    for (int q = 0; q < nq; ++q) {
      act[0] += wv[i * nq + q] * L.alpha[i * nq + q];
      act[1] += wv[i * nq + q];
    }
  }
  sys_->sum(act, 2);
  h.mean_activation.push_back(act[1] > 0 ? act[0] / act[1] : 0.0);
  // Reactions: f_int - f_ext summed over the set is the force the supports exert on the body; a
  // sliding support exerts only the normal part (the tangential rest is Newton's residual).
  VectorXd r = f_int_ - L.f_ext;
  project_normals(r, slide_frame_, bc_.frames, true);
  if (h.reaction_sets.empty())
    for (const auto& rs : bc_.reactions) h.reaction_sets.push_back(rs.set);
  for (size_t s = 0; s < bc_.reactions.size(); ++s) {
    const ReactionSet& rs = bc_.reactions[s];
    Vec3 F = Vec3::Zero(), M = Vec3::Zero();
    for (size_t k = 0; k < reaction_at_[s].size(); ++k) {
      const Eigen::Index i = reaction_at_[s][k];
      const Vec3 fa = reaction_share_[s].empty() ? Vec3(r.segment<3>(3 * i))
                                                 : Vec3(reaction_share_[s][k] * r.segment<3>(3 * i));
      const Vec3 x = mesh.nodes.row(lay.own.nodes[static_cast<size_t>(i)]).transpose() + u.segment<3>(3 * i);
      F += fa;
      M += (x - rs.point).cross(fa);
    }
    double fm[6] = {F[0], F[1], F[2], M[0], M[1], M[2]};
    sys_->sum(fm, 6);
    auto& fv = h.force[rs.set];
    auto& mv = h.moment[rs.set];
    for (int k = 0; k < 3; ++k) fv.push_back(fm[k]), mv.push_back(fm[3 + k]);
  }
  const bool last = step + 1 == times_.size();
  if (last || (out_.every > 0 && step % static_cast<size_t>(out_.every) == 0)) {
    // This process's rows: the owned nodes' displacements, the owned cells' means.
    h.snap_step.push_back(static_cast<std::int64_t>(step));
    h.snap_time.push_back(times_[step]);
    h.snap_u.emplace_back(u.data(), u.data() + u.size());
    const auto ps = sys_->point_states(u);
    const size_t n = lay.owned_at.size();
    std::vector<double> al(n), J(n), st(n);
    for (size_t c = 0; c < n; ++c) {
      const std::int64_t i = lay.owned_at[c];
      double v = 0, sa = 0, sj = 0, ss = 0;
      for (int q = 0; q < nq; ++q) {
        const double w = wv[i * nq + q];
        v += w;
        sa += w * L.alpha[i * nq + q];
        sj += w * ps[i * nq + q].J;
        ss += w * ps[i * nq + q].stretch;
      }
      al[c] = sa / v;
      J[c] = sj / v;
      st[c] = ss / v;
    }
    h.snap_alpha.push_back(al);
    h.snap_J.push_back(J);
    h.snap_stretch.push_back(st);
  }
}

bool Simulation::restore(const CarriedState& c) {
  carried_ = c;
  const PreconditionerState& s = c.preconditioner;
  sys_->invalidate();
  sys_->set_solver_mode(s.solver_mode);
  if (!s.valid) return true;
  sys_->set_activation(s.alpha);
  if (!sys_->assemble(s.u, f_int_, true)) return false;
  if (!sys_->factorise()) return false;
  sys_->set_stale(s.stale);
  return true;
}

void Simulation::run(size_t first, VectorXd& u, History& h,
                     const std::function<void(size_t, const VectorXd&, const History&)>& after_step) {
  if (u.size() != sys_->n_local()) u = VectorXd::Zero(sys_->n_local());
  Progress progress(quiet_, "fe-solve", static_cast<double>(times_.size()));
  progress.resume_from(static_cast<double>(first));
  // Step 0 starts from the unloaded reference; step n from the loads of step n-1.
  Loads from;
  if (first == 0) {
    from.alpha.assign(sys_->layout().cells.size() * static_cast<size_t>(sys_->n_qp()), 0.0);
    from.u_fixed = VectorXd::Zero(sys_->n_local());
    from.f_ext = VectorXd::Zero(sys_->n_local());
  } else {
    from = loads_at(times_[first - 1]);
  }
  if (on_failure_) converged_ = FailureState{from.t, u, from.alpha, {}, {}, true};
  for (size_t step = first; step < times_.size(); ++step) {
    const auto t_step = std::chrono::steady_clock::now();
    const Loads to = loads_at(times_[step]);
    const int degree = opt_.extrapolate ? predictor_degree() : 0;
    int iterations = 0, cutbacks = 0;
    double residual = 0;
    std::vector<double> log;
    // Near an instability a step that needed bisecting is followed by one that needs it too:
    // split it at once, and try one bisection fewer after a step that went through.
    const int depth = opt_.adapt_substeps ? std::min(carried_.depth, opt_.max_cutbacks) : 0;
    const int substeps = 1 << depth;
    int last_depth = depth;
    bool ok = true;
    Loads a = from;
    for (int j = 1; j <= substeps && ok; ++j) {
      Loads b = j == substeps ? to : mix(from, to, double(j) / substeps);
      ok = attempt(u, a, b, depth, iterations, cutbacks, residual, log, last_depth);
      a = std::move(b);
    }
    carried_.depth = !opt_.adapt_substeps ? 0 : cutbacks > 0 ? last_depth : std::max(depth - 1, 0);
    if (!ok) {
      const std::string where =
          on_failure_ ? on_failure_(FailedStep{step, times_[step], converged_, failed_}) : "";
      throw RuntimeError("step " + std::to_string(step) + " (t = " + std::to_string(times_[step]) +
                         " s) did not converge after " + std::to_string(opt_.max_cutbacks) +
                         " cut-backs (Newton failed or a Jacobian became non-positive); try more time steps, "
                         "newton.max_cutbacks or newton.max_iterations" +
                         (where.empty() ? "" : "; " + where));
    }
    // f_int_ is from the last residual check of the converged attempt: the step's own loads.
    record(step, u, to, h, iterations, cutbacks, residual, log);
    char extra[160];
    std::string more;
    if (substeps > 1) more += ", " + std::to_string(substeps) + " substeps";
    if (cutbacks) more += ", " + std::to_string(cutbacks) + " cut-backs";
    std::snprintf(extra, sizeof extra, "step %zu/%zu t=%.6g s, %d iterations, residual %.3e N%s", step + 1,
                  times_.size(), times_[step], iterations, residual, more.c_str());
    if (verbose_ && !quiet_)
      std::fprintf(stderr, "fe-solve: %s, predictor degree %d, %.2f s\n", extra, degree,
                   seconds_since(t_step));
    else
      progress.update(static_cast<double>(step + 1), extra);
    if (after_step) after_step(step, u, h);
    from = to;
  }
  progress.done();
}

}  // namespace mumodel::mechanics
