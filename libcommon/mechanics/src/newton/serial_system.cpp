// SPDX-License-Identifier: GPL-3.0-or-later
// The one-process NewtonSystem: sliding nodes' frames rotated and Dirichlet rows and columns
// replaced by a scaled identity in the assembled tangent, the systems solved by ReusedFactorisation.
#include "mumodel/mechanics/serial_system.hpp"

#include "mumodel/mechanics/boundary.hpp"
#include "mumodel/mechanics/solver.hpp"

namespace mumodel::mechanics {

SerialSystem::SerialSystem(Model& model, const Boundary& bc, const NewtonOptions& newton)
    : model_(model),
      layout_(LocalLayout::whole(model.mesh())),
      rtol_(newton.krylov.rtol),
      constrained_(rotated_constrained_dofs(bc, model.n_dof())),
      frames_(bc.frames),
      frame_of_(frame_index(bc.frames, layout_.own.nodes)),
      lin_(
          make_linear_solver(newton.linear_solver, newton.pivot_threshold, resolved_factor_precision(newton)),
          newton.krylov) {
  set_blas_threads(newton.blas_threads);
  const int n = model.n_dof();
  K_ = model.pattern();
  for (int j = 0; j < n; ++j)
    for (int k = K_.outerIndexPtr()[j]; k < K_.outerIndexPtr()[j + 1]; ++k) {
      const int i = K_.innerIndexPtr()[k];
      if (constrained_[i] || constrained_[j]) constrained_values_.push_back(k);
      if (i == j && constrained_[i]) diag_values_.push_back(k);
    }
}

SerialSystem::SerialSystem(std::unique_ptr<Model> model, const Boundary& bc, const NewtonOptions& newton)
    : SerialSystem(*model, bc, newton) {
  owned_ = std::move(model);
}

json SerialSystem::describe() const {
  return json{{"ranks", 1},
              {"linear_solver", lin_.last_backend.empty() ? lin_.direct().name() : lin_.last_backend}};
}

json SerialSystem::counters() const {
  return json{{"factorisations", lin_.factorisations},
              {"linear_solves", lin_.solves},
              {"krylov_iterations", lin_.krylov_iterations},
              {"peak_memory_mib_per_rank", peak_rss_mib()}};
}

std::unique_ptr<NewtonSystem> make_newton_system(const Mesh& mesh, const MaterialMap& mat,
                                                 const ElementOptions& el, const Boundary& bc,
                                                 const NewtonOptions& newton, const ParallelOptions&) {
  return std::make_unique<SerialSystem>(std::make_unique<Model>(mesh, mat, el), bc, newton);
}

bool SerialSystem::assemble(const Eigen::VectorXd& u, Eigen::VectorXd& f_int, bool tangent) {
  if (tangent) rotated_ = false;
  return model_.assemble(u, f_int, tangent ? &K_ : nullptr);
}

void SerialSystem::apply_dirichlet() {
  if (!rotated_) rotate_tangent(K_, frame_of_, frames_);
  rotated_ = true;
  double* v = K_.valuePtr();
  double sum = 0;
  long cnt = 0;
  for (int j = 0; j < K_.cols(); ++j)
    if (!constrained_[j])
      for (int k = K_.outerIndexPtr()[j]; k < K_.outerIndexPtr()[j + 1]; ++k)
        if (K_.innerIndexPtr()[k] == j) sum += std::abs(v[k]), ++cnt;
  const double diag = dirichlet_diagonal(sum, static_cast<double>(cnt));
  for (int k : constrained_values_) v[k] = 0.0;
  for (int k : diag_values_) v[k] = diag;
}

bool SerialSystem::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveReport& report, double rtol) {
  apply_dirichlet();
  bool solved = false;
  if (frames_.empty()) {
    solved = lin_.solve(K_, b, std::max(rtol, rtol_), x, report.refactorised);
  } else {
    Eigen::VectorXd bl = b;
    rotate_vector(bl, frame_of_, frames_, true);
    solved = lin_.solve(K_, bl, std::max(rtol, rtol_), x, report.refactorised);
    rotate_vector(x, frame_of_, frames_, false);
  }
  report.krylov_iterations = lin_.last_krylov_iterations;
  report.failed_iterations = lin_.last_failed_iterations;
  report.backend = lin_.last_backend;
  return solved;
}

bool SerialSystem::factorise() {
  apply_dirichlet();
  return lin_.factorise(K_);
}

// The one-process Simulation of a Model (tests, benchmark, fe-solve without mpirun).
Simulation::Simulation(Model& model, const Boundary& bc, const ActivationField& act,
                       const std::vector<double>& times, const NewtonOptions& newton,
                       const OutputOptions& out, bool quiet, bool verbose)
    : Simulation(std::make_unique<SerialSystem>(model, bc, newton), model.mesh(), bc, act, times, newton, out,
                 quiet, verbose) {}

const ReusedFactorisation& Simulation::linear() const {
  return dynamic_cast<const SerialSystem&>(*sys_).linear();
}

}  // namespace mumodel::mechanics
