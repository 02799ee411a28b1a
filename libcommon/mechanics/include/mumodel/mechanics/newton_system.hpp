// SPDX-License-Identifier: GPL-3.0-or-later
// What Newton's method (solver.cpp) needs of the discretised balance of Eq. 1: internal forces,
// the tangent's action and solves with it. One process (SerialSystem: Model + the sparse direct
// solvers) or many (PetscSystem: each rank assembles its own patches, PETSc solves); the physics
// is the same Model either way. Newton's vectors are distributed: each process holds the dofs of
// the nodes it owns (LocalLayout), and every norm and sum over them goes through sum().
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/mechanics/model.hpp"
#include "mumodel/mechanics/partition.hpp"

namespace mumodel::mechanics {

struct NewtonOptions;
struct Boundary;

// What the last linear solve did, for the verbose log and the checkpointed preconditioner state.
struct SolveReport {
  bool refactorised = false;  // the tangent itself was factorised (or the preconditioner rebuilt)
  int krylov_iterations = 0;  // 0: a direct solve
  int failed_iterations = 0;  // of a Krylov attempt that failed before the refactorisation
  std::string backend;        // who factorised, when it refactorised
  std::string fallback;       // non-empty: why the iterative solver handed over to a factorisation
};

class NewtonSystem {
 public:
  virtual ~NewtonSystem() = default;
  virtual int n_dof() const = 0;  // of the whole mesh
  virtual const LocalLayout& layout() const = 0;
  int n_local() const { return static_cast<int>(layout().n_local_dofs()); }
  virtual int n_qp() const = 0;
  // Reference volume of every quadrature point of the layout's cells (row i * nq + q for cell
  // layout().cells[i]); activations and point states are laid out alike.
  virtual const std::vector<double>& point_volumes() const = 0;
  virtual double roundoff_force() const = 0;  // see Model::roundoff_force
  virtual void set_activation(const std::vector<double>& alpha) = 0;
  // f_int(u) and, with `tangent`, the tangent held for the next tangent_times / solve (vectors in
  // the layout's owned dofs). False when a quadrature point anywhere has J <= 0 (then on every
  // rank).
  virtual bool assemble(const Eigen::VectorXd& u, Eigen::VectorXd& f_int, bool tangent) = 0;
  // K x with the held tangent as assembled (before the Dirichlet rows are replaced).
  virtual Eigen::VectorXd tangent_times(const Eigen::VectorXd& x) const = 0;
  // Solves K x = b, K the held tangent with identity rows and columns on the constrained dofs
  // (b is zero there), to the relative residual `rtol` Newton asks for or the system's own
  // Krylov tolerance, the looser. False when K cannot be factorised.
  virtual bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveReport& report, double rtol) = 0;
  // Factorises the held tangent as the preconditioner to reuse (resume from a checkpoint).
  virtual bool factorise() = 0;
  // Forget the preconditioner; then whether the next system is refactorised (checkpointed state).
  virtual void invalidate() = 0;
  virtual bool has_factor() const = 0;
  virtual bool stale() const = 0;
  virtual void set_stale(bool s) = 0;
  virtual int solver_mode() const = 0;
  virtual void set_solver_mode(int m) = 0;
  virtual std::vector<PointState> point_states(const Eigen::VectorXd& u) const = 0;
  // The last resort for a whole Newton attempt (the iterative paths' parallel.fallback_retry):
  // called when an attempt failed; if it failed on the iterative solver's solutions (the fallback
  // had not taken it over), the next attempt (its redo from the same start) solves every system
  // with the fallback factorisation, and the return value says with what; empty (the default): no
  // redo, the step is cut back.
  virtual std::string redo_with_factor() { return {}; }
  // Whether this process prints and writes (rank 0; always in a serial run).
  virtual bool is_root() const { return true; }
  // True on every rank when `flag` is true on any (a signal seen by one rank stops them all).
  virtual bool any(bool flag) const { return flag; }
  // The sums over all processes of v[0..n), the same bits on every one (a fixed order).
  virtual void sum(double* v, int n) const { (void)v, (void)n; }
  double sum(double v) const {
    sum(&v, 1);
    return v;
  }
  // The whole-mesh array from every process's owned rows (`width` values per owned node, or
  // per owned cell with `cells`), on the root; empty elsewhere. Collective.
  virtual std::vector<double> gather(const std::vector<double>& owned, int width, bool cells) const {
    (void)width, (void)cells;
    return owned;
  }
  // How it solves (ranks, solvers, options), for the result's provenance.
  virtual json describe() const = 0;
  // What it did (factorisations, linear solves, Krylov iterations, peak memory per rank), for
  // the closing summary: not in the result, whose bytes must not depend on the run's history.
  virtual json counters() const = 0;
};

struct MaterialMap;
struct ParallelOptions;

// The system a fe-solve run uses: SerialSystem in the one-process build, PetscSystem in the MPI
// build (fe-solve under mpirun), each linking its own definition.
std::unique_ptr<NewtonSystem> make_newton_system(const Mesh& mesh, const MaterialMap& mat,
                                                 const ElementOptions& el, const Boundary& bc,
                                                 const NewtonOptions& newton, const ParallelOptions& par);

// Marks the constrained dofs (fixed and prescribed sets) of an n_dof system.
std::vector<char> constrained_dofs(const Boundary& bc, int n_dof);
// The same plus the sliding normals' dofs of the rotated frames (sliding.hpp): the dofs the
// linear systems, whose sliding nodes are in their rotated frames, hold fixed.
std::vector<char> rotated_constrained_dofs(const Boundary& bc, int n_dof);

// The diagonal of the identity rows and columns that replace the constrained ones: the mean
// |K_ii| over the free dofs (sum and count), which keeps the matrix well conditioned; 1 if none.
inline double dirichlet_diagonal(double abs_sum, double count) {
  return count > 0 && abs_sum > 0 ? abs_sum / count : 1.0;
}

}  // namespace mumodel::mechanics
