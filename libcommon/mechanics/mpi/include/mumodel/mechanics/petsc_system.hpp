// SPDX-License-Identifier: GPL-3.0-or-later
// The distributed NewtonSystem of `mpirun fe-solve`: each rank assembles its patches with the
// same Model as a one-process run, inserts the complete rows of the nodes it owns into a PETSc
// matrix (block size 3, rank-contiguous numbering) and PETSc solves: MUMPS or SuperLU_dist,
// reused across systems, or GMRES + GAMG (or the pressure split), a parallel factorisation taking
// over a system those cannot solve (parallel.fallback). Newton's vectors are the owned rows in PETSc's order;
// the ghost rows an assembly needs come by a PETSc scatter.
#pragma once
#include <petscksp.h>

#include <memory>
#include <vector>

#include "mumodel/mechanics/boundary.hpp"
#include "mumodel/mechanics/krylov_tolerance.hpp"
#include "mumodel/mechanics/newton_system.hpp"
#include "mumodel/mechanics/parallel_options.hpp"
#include "mumodel/mechanics/partition.hpp"
#include "mumodel/mechanics/pressure_split.hpp"
#include "mumodel/mechanics/solver.hpp"

namespace mumodel::mechanics {

class PetscSystem : public NewtonSystem {
 public:
  PetscSystem(const Mesh& mesh, const MaterialMap& mat, const ElementOptions& el, const Boundary& bc,
              const NewtonOptions& newton, const ParallelOptions& par);
  ~PetscSystem() override;
  PetscSystem(const PetscSystem&) = delete;
  PetscSystem& operator=(const PetscSystem&) = delete;

  int n_dof() const override { return 3 * static_cast<int>(mesh_.n_nodes()); }
  const LocalLayout& layout() const override { return layout_; }
  int n_qp() const override { return local_->n_qp(); }
  const std::vector<double>& point_volumes() const override { return local_->point_volumes(); }
  double roundoff_force() const override { return roundoff_; }
  void set_activation(const std::vector<double>& alpha) override;
  bool assemble(const Eigen::VectorXd& u, Eigen::VectorXd& f_int, bool tangent) override;
  Eigen::VectorXd tangent_times(const Eigen::VectorXd& x) const override;
  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveReport& report, double rtol) override;
  bool factorise() override;
  void invalidate() override { have_factor_ = false, stale_ = false; }
  bool has_factor() const override { return have_factor_; }
  bool stale() const override { return stale_; }
  void set_stale(bool s) override { stale_ = s; }
  int solver_mode() const override { return 0; }
  void set_solver_mode(int) override {}
  std::vector<PointState> point_states(const Eigen::VectorXd& u) const override;
  std::string redo_with_factor() override;
  bool is_root() const override { return rank_ == 0; }
  bool any(bool flag) const override;
  void sum(double* v, int n) const override;
  std::vector<double> gather(const std::vector<double>& owned, int width, bool cells) const override;
  json describe() const override;
  json counters() const override;

  // The convergence test that gives a solve up (krylov_tolerance.hpp): its state over one solve.
  struct GiveUp {
    GiveUpRule rule;  // parallel.give_up_from, give_up_recent (direct: newton.krylov_give_up_from)
    void* default_ctx = nullptr;    // PETSc's default test's context, called first
    std::vector<double> residuals;  // the solve's residual norm at every iteration so far
    bool gave_up = false;           // the last solve was given up
  };

  // Counters for the benchmark and the closing summary.
  double factor_seconds = 0, solve_seconds = 0;
  long factorisations = 0, solves = 0, krylov_iterations = 0;

 private:
  bool solve_in_frames(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveReport& rep, double rtol);
  // The local part's vector (owned and ghost nodes) of Newton's owned rows.
  Eigen::VectorXd ghosted(const Eigen::VectorXd& owned) const;
  // Newton's owned rows of a local part's vector (they are complete there).
  Eigen::VectorXd owned_rows(const Eigen::VectorXd& local) const;
  void load_rows(Mat M, const SparseMatrix& K);
  void load_in_frames(Mat M, const SparseMatrix& K);
  void load_matrix();
  Mat whole_matrix();
  bool set_up(KSP ksp, Mat op, const char* what);
  bool setup_preconditioner();
  bool krylov(KSP ksp, Mat op, bool split, const Eigen::VectorXd& b, Eigen::VectorXd& x, double rtol,
              PetscInt max_it, int& iterations);
  bool krylov(const Eigen::VectorXd& b, Eigen::VectorXd& x, double rtol, int& iterations);
  KSP fallback_ksp();
  bool solve_by_factor(const Eigen::VectorXd& b, Eigen::VectorXd& x, double rtol, SolveReport& rep);

  const Mesh& mesh_;
  ParallelOptions par_;
  KrylovOptions krylov_;
  double pivot_threshold_ = 0;  // newton.pivot_threshold, for the fallback's MUMPS
  PetscReal base_rtol_ = 0;     // the Krylov tolerance after the options: the tightest a solve gets
  int rank_ = 0, size_ = 1;
  Partition part_;
  LocalPart lp_;
  LocalLayout layout_;
  std::unique_ptr<Model> local_;
  double roundoff_ = 0;
  std::vector<char> constrained_;    // global dofs, in the sliding nodes' rotated frames
  NodeFrames frames_;                // sliding.hpp
  std::vector<int> frame_of_local_;  // per local node
  std::vector<int> frame_of_owned_;  // per owned node (Newton's rows)
  std::vector<int> owned_;           // local nodes this rank owns, in PETSc's (and Newton's) order
  std::vector<PetscInt> block_;      // local node -> PETSc block row
  SparseMatrix K_;                   // local tangent as assembled
  bool matrix_loaded_ = false;
  bool have_factor_ = false, stale_ = false;
  Mat A_ = nullptr;
  Vec b_ = nullptr, x_ = nullptr, owned_vec_ = nullptr, ghost_vec_ = nullptr;
  VecScatter to_ghost_ = nullptr;  // owned_vec_ (distributed) -> ghost_vec_ (this rank's local nodes)
  KSP ksp_ = nullptr;
  MatNullSpace near_null_ = nullptr;
  GiveUp give_up_;  // iterative, pressure_split
  // ---- parallel.fallback: the factorisation a system the iterative solver fails on goes to ----
  KSP fallback_ = nullptr;
  Mat whole_ = nullptr;  // pressure_split: the whole tangent (A_ holds K_uu)
  bool whole_loaded_ = false;
  bool fallback_active_ = false;   // this Newton attempt has needed it
  bool fallback_ready_ = false;    // its factor is of a tangent of this attempt
  bool iterative_solved_ = false;  // this Newton attempt has a system the iterative solver solved
  bool redo_ = false;              // the next attempt is a failed one's redo on the factor
  bool fallback_fits_ = true;      // false once its factorisation failed for memory
  long fallback_limit_mib_ = 0;    // the memory it may take per rank (0: no limit)
  long fallback_solves_ = 0, fallback_factorisations_ = 0, fallback_attempts_ = 0;
  // ---- parallel.solver "pressure_split" (pressure_split.hpp): null for the other solvers ----
  std::unique_ptr<PressureSplit> split_;
  Mat op() const { return split_ ? split_->matrix() : A_; }  // the matrix KSP solves with
  // ---- end pressure_split ----
};

}  // namespace mumodel::mechanics
