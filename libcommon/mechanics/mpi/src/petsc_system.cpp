// SPDX-License-Identifier: GPL-3.0-or-later
// PETSc assembly and solves of the Newton systems of Eq. 1 over MPI ranks (see the header). Every
// sum of the assembly is done on one rank in a fixed order and shared by reduce + broadcast, so
// every rank takes the same decisions; the parallel factorisations (MUMPS, SuperLU_dist) schedule
// their work dynamically, so repeated runs on 2 or more ranks agree to round-off, not to the bit.
#include "mumodel/mechanics/petsc_system.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "mumodel/errors.hpp"
#include "mumodel/mechanics/fallback_memory.hpp"
#include "mumodel/mechanics/krylov_tolerance.hpp"
#include "mumodel/mechanics/linear_solver.hpp"
#include "mumodel/mechanics/near_null_space.hpp"
#include "mumodel/mechanics/penalty_split.hpp"
#include "mumodel/mechanics/petsc_check.hpp"
#include "mumodel/progress.hpp"

namespace mumodel::mechanics {
namespace {

using petsc::check;

// Entries contributed by one rank each (zeros elsewhere) summed on rank 0 and sent to all: every
// rank holds the same bits (an all-reduce may round differently on different ranks).
void sum_to_all(double* v, int n) {
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (rank == 0)
    MPI_Reduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, 0, PETSC_COMM_WORLD);
  else
    MPI_Reduce(v, nullptr, n, MPI_DOUBLE, MPI_SUM, 0, PETSC_COMM_WORLD);
  MPI_Bcast(v, n, MPI_DOUBLE, 0, PETSC_COMM_WORLD);
}

// PETSc's default test, then the give-up rule (parallel.give_up_from and give_up_recent; direct:
// newton.krylov_give_up_from): a solve projected to miss its tolerance at max_iterations stops as
// one that reached it (rnorm is the same on every rank: GMRES's least-squares residual from
// reduced inner products, so every rank takes the same decision).
PetscErrorCode give_up_test(KSP ksp, PetscInt n, PetscReal rnorm, KSPConvergedReason* reason, void* ctx) {
  auto* g = static_cast<PetscSystem::GiveUp*>(ctx);
  PetscCall(KSPConvergedDefault(ksp, n, rnorm, reason, g->default_ctx));
  if (n == 0) g->residuals.clear(), g->gave_up = false;
  // A restarted GMRES tests its restart iteration twice: the later value stands.
  g->residuals.resize(static_cast<size_t>(n) + 1, rnorm);
  g->residuals[static_cast<size_t>(n)] = rnorm;
  if (*reason != KSP_CONVERGED_ITERATING) return 0;
  PetscReal rtol = 0, abstol = 0, dtol = 0;
  PetscInt max_it = 0;
  PetscCall(KSPGetTolerances(ksp, &rtol, &abstol, &dtol, &max_it));
  if (give_up(g->rule, g->residuals, static_cast<int>(max_it), rtol)) {
    *reason = KSP_DIVERGED_ITS;
    g->gave_up = true;
  }
  return 0;
}

bool all_true(bool flag) {
  int v = flag ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_LAND, PETSC_COMM_WORLD);
  return v != 0;
}

}  // namespace

std::unique_ptr<NewtonSystem> make_newton_system(const Mesh& mesh, const MaterialMap& mat,
                                                 const ElementOptions& el, const Boundary& bc,
                                                 const NewtonOptions& newton, const ParallelOptions& par) {
  return std::make_unique<PetscSystem>(mesh, mat, el, bc, newton, par);
}

PetscSystem::PetscSystem(const Mesh& mesh, const MaterialMap& mat, const ElementOptions& el,
                         const Boundary& bc, const NewtonOptions& newton, const ParallelOptions& par)
    : mesh_(mesh), par_(par), krylov_(newton.krylov), pivot_threshold_(newton.pivot_threshold) {
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank_);
  MPI_Comm_size(PETSC_COMM_WORLD, &size_);
  set_blas_threads(newton.blas_threads);
  set_openmp_threads(newton.blas_threads);
  const Patches patches = volume_patches(mesh, el, &mat);
  part_ = partition_patches(mesh, patches, size_);
  lp_ = local_part(mesh, patches, part_, rank_);
  layout_ = layout_of(lp_, owned_by(part_, patches, rank_));
  // Ranks on one machine share its cores: assembly threads are capped at cores / ranks there,
  // as a rank waiting in a collective call spins and would take the core of another's thread.
  MPI_Comm node = MPI_COMM_NULL;
  int on_node = 1;
  MPI_Comm_split_type(PETSC_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &on_node);
  MPI_Comm_free(&node);
  ElementOptions local_el = el;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  local_el.threads = std::max(1, std::min(el.threads, cores / on_node));
  local_ = std::make_unique<Model>(lp_.mesh, mat.restricted(lp_.global_cell), local_el, &lp_.patches);
  {
    // The round-off estimate needs every point's volume once, at the start only.
    const int nq = local_->n_qp();
    std::vector<double> wv(static_cast<size_t>(mesh.n_cells() * nq), 0.0);
    for (std::int64_t i : layout_.owned_at)
      for (int q = 0; q < nq; ++q) wv[lp_.global_cell[i] * nq + q] = local_->point_volumes()[i * nq + q];
    sum_to_all(wv.data(), static_cast<int>(wv.size()));
    roundoff_ = mechanics::roundoff_force(mesh, mat, wv);
  }
  constrained_ = rotated_constrained_dofs(bc, n_dof());
  frames_ = bc.frames;
  frame_of_local_ = frame_index(frames_, lp_.global_node);
  frame_of_owned_ = frame_index(frames_, layout_.own.nodes);

  const std::int64_t first = part_.rank_first[rank_], n_owned = part_.rank_first[rank_ + 1] - first;
  block_.resize(lp_.global_node.size());
  for (size_t l = 0; l < lp_.global_node.size(); ++l) {
    block_[l] = static_cast<PetscInt>(part_.node_index[lp_.global_node[l]]);
    if (part_.node_rank[lp_.global_node[l]] == rank_) owned_.push_back(static_cast<int>(l));
  }
  // Local nodes are in mesh order and a rank's block rows number its nodes in mesh order, so
  // the owned local nodes, the owned mesh nodes and the rank's block rows line up one to one.
  for (size_t i = 0; i < owned_.size(); ++i)
    if (block_[owned_[i]] != first + static_cast<PetscInt>(i) ||
        lp_.global_node[owned_[i]] != layout_.own.nodes[i])
      throw std::logic_error("PetscSystem: owned nodes out of PETSc's order");

  // Preallocation from the local pattern: the columns of an owned node's block row.
  K_ = local_->pattern();
  std::vector<PetscInt> dnnz(static_cast<size_t>(n_owned), 0), onnz(static_cast<size_t>(n_owned), 0);
  for (int l : owned_) {
    const int* rows = K_.innerIndexPtr();
    const int lo = K_.outerIndexPtr()[3 * l], hi = K_.outerIndexPtr()[3 * l + 1];
    const auto r = static_cast<size_t>(block_[l] - first);
    for (int k = lo; k < hi; k += 3)
      (part_.node_rank[lp_.global_node[rows[k] / 3]] == rank_ ? dnnz : onnz)[r]++;
  }
  const PetscInt n_local = static_cast<PetscInt>(3 * n_owned), n_global = static_cast<PetscInt>(n_dof());
  check(MatCreate(PETSC_COMM_WORLD, &A_), "MatCreate");
  check(MatSetSizes(A_, n_local, n_local, n_global, n_global), "MatSetSizes");
  check(MatSetType(A_, MATAIJ), "MatSetType");
  check(MatSetBlockSize(A_, 3), "MatSetBlockSize");
  check(MatXAIJSetPreallocation(A_, 3, dnnz.data(), onnz.data(), nullptr, nullptr),
        "MatXAIJSetPreallocation");
  check(MatSetOption(A_, MAT_SYMMETRIC, PETSC_TRUE), "MatSetOption");
  check(MatSetOption(A_, MAT_SYMMETRY_ETERNAL, PETSC_TRUE), "MatSetOption");
  check(MatSetOption(A_, MAT_NO_OFF_PROC_ENTRIES, PETSC_TRUE), "MatSetOption");
  check(MatSetOption(A_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), "MatSetOption");
  check(MatCreateVecs(A_, &x_, &b_), "MatCreateVecs");
  // The ghost exchange: every local node's block row, owned or not, from the distributed vector.
  check(VecDuplicate(x_, &owned_vec_), "VecDuplicate");
  check(VecCreateSeq(PETSC_COMM_SELF, static_cast<PetscInt>(3 * lp_.global_node.size()), &ghost_vec_),
        "VecCreateSeq");
  IS rows = nullptr;
  check(ISCreateBlock(PETSC_COMM_SELF, 3, static_cast<PetscInt>(block_.size()), block_.data(),
                      PETSC_COPY_VALUES, &rows),
        "ISCreateBlock");
  check(VecScatterCreate(owned_vec_, rows, ghost_vec_, nullptr, &to_ghost_), "VecScatterCreate");
  check(ISDestroy(&rows), "ISDestroy");

  check(KSPCreate(PETSC_COMM_WORLD, &ksp_), "KSPCreate");
  PC pc = nullptr;
  check(KSPGetPC(ksp_, &pc), "KSPGetPC");
  check(KSPSetType(ksp_, KSPGMRES), "KSPSetType");
  // Right preconditioning: the Krylov residual is the true residual of K x = b, as in one process.
  check(KSPSetPCSide(ksp_, PC_RIGHT), "KSPSetPCSide");
  check(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
  if (par.solver == ParallelSolver::direct) {
    check(KSPGMRESSetRestart(ksp_, krylov_.max_iterations), "KSPGMRESSetRestart");
    check(KSPSetTolerances(ksp_, krylov_.rtol, 0.0, PETSC_DEFAULT, krylov_.max_iterations),
          "KSPSetTolerances");
    const bool mumps = par.factor_package == FactorPackage::mumps;
    check(PCSetType(pc, mumps ? PCCHOLESKY : PCLU), "PCSetType");
    check(PCFactorSetMatSolverType(pc, mumps ? MATSOLVERMUMPS : MATSOLVERSUPERLU_DIST),
          "PCFactorSetMatSolverType");
    PetscBool given = PETSC_FALSE;
    check(PetscOptionsHasName(nullptr, nullptr, "-mat_mumps_cntl_1", &given), "PetscOptionsHasName");
    if (mumps && !given) {
      // The one-process MUMPS threshold (newton.pivot_threshold), for the same pivoting, unless
      // PETSC_OPTIONS sets one.
      check(
          PetscOptionsSetValue(nullptr, "-mat_mumps_cntl_1", std::to_string(newton.pivot_threshold).c_str()),
          "PetscOptionsSetValue");
    }
  } else {
    check(KSPGMRESSetRestart(ksp_, 200), "KSPGMRESSetRestart");
    check(KSPSetTolerances(ksp_, par.rtol, 0.0, PETSC_DEFAULT, par.max_iterations), "KSPSetTolerances");
    if (par.solver != ParallelSolver::pressure_split) check(PCSetType(pc, PCGAMG), "PCSetType");
    // Rigid-body modes at the reference coordinates, of the mesh or of each material: the
    // near-null space of the elastic tangent (near_null_space.hpp).
    near_null_ = near_null_space(x_, mesh, mat, layout_.own.nodes, par.near_null, frames_, frame_of_owned_,
                                 [this](double* v, int n) { sum(v, n); });
    check(MatSetNearNullSpace(A_, near_null_), "MatSetNearNullSpace");
    // ---- pressure_split: PCFIELDSPLIT over [u; q], A_ its displacement block ----
    if (par.solver == ParallelSolver::pressure_split) {
      require_input(el.volumetric == Volumetric::fbar,
                    "parallel.solver \"pressure_split\" needs element.volumetric \"fbar\" "
                    "(one pressure per F-bar patch)");
      // Several materials: pressures only where a law has a penalty (penalty_split.hpp); none at all
      // leaves nothing to split.
      require_input(has_penalty(mat, mesh.n_cells()),
                    "parallel.solver \"pressure_split\" needs a muscle material with a penalty above 0 in "
                    "some cell (the pressures carry the penalty); use \"iterative\" or the default solver");
      split_ = std::make_unique<PressureSplit>(*local_, lp_, block_, constrained_, frames_, frame_of_local_,
                                               A_, near_null_, pc, par.split_keep);
    }
    // ---- end pressure_split ----
  }
  // The user's options are input: every rank reads the same ones, so a refusal is the same on all
  // and is reported once as bad input (PETSc's own traceback silenced).
  check(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr), "PetscPushErrorHandler");
  PetscErrorCode e =
      par.petsc_options.empty() ? 0 : PetscOptionsInsertString(nullptr, par.petsc_options.c_str());
  if (e == 0) e = KSPSetFromOptions(ksp_);
  check(PetscPopErrorHandler(), "PetscPopErrorHandler");
  if (e != 0) {
    const char* why = nullptr;
    PetscErrorMessage(e, &why, nullptr);
    throw InputError("parallel.petsc_options (or PETSC_OPTIONS): PETSc refused the options '" +
                     par.petsc_options +
                     "': " + (why ? why : "error " + std::to_string(static_cast<int>(e))));
  }
  // direct: the reused factor's GMRES as in one process (reused_factorisation.cpp), a hopeless
  // reuse refactorised at once instead of after krylov_max_iterations.
  give_up_.rule = par.solver == ParallelSolver::direct ? GiveUpRule{krylov_.give_up_from, 1.0}
                                                       : GiveUpRule{par.give_up_from, par.give_up_recent};
  check(KSPConvergedDefaultCreate(&give_up_.default_ctx), "KSPConvergedDefaultCreate");
  check(KSPSetConvergenceTest(ksp_, give_up_test, &give_up_, nullptr), "KSPSetConvergenceTest");
  // The tightest tolerance any solve gets: the options' (or the user's -ksp_rtol).
  check(KSPGetTolerances(ksp_, &base_rtol_, nullptr, nullptr, nullptr), "KSPGetTolerances");
  // CG, CR and MINRES precondition from the left only: a -ksp_type naming one without a side.
  KSPType type = nullptr;
  PetscBool side_given = PETSC_FALSE;
  check(KSPGetType(ksp_, &type), "KSPGetType");
  check(PetscOptionsHasName(nullptr, nullptr, "-ksp_pc_side", &side_given), "PetscOptionsHasName");
  const std::string t = type ? type : "";
  if (!side_given && (t == KSPCG || t == KSPCR || t == KSPMINRES))
    check(KSPSetPCSide(ksp_, PC_LEFT), "KSPSetPCSide");
}

PetscSystem::~PetscSystem() {
  KSPDestroy(&ksp_);
  if (give_up_.default_ctx) KSPConvergedDefaultDestroy(give_up_.default_ctx);
  KSPDestroy(&fallback_);
  MatDestroy(&whole_);
  MatNullSpaceDestroy(&near_null_);
  VecScatterDestroy(&to_ghost_);
  VecDestroy(&ghost_vec_);
  VecDestroy(&owned_vec_);
  VecDestroy(&b_);
  VecDestroy(&x_);
  MatDestroy(&A_);
}

Eigen::VectorXd PetscSystem::ghosted(const Eigen::VectorXd& owned) const {
  PetscScalar* o = nullptr;
  check(VecGetArray(owned_vec_, &o), "VecGetArray");
  std::copy(owned.data(), owned.data() + owned.size(), o);
  check(VecRestoreArray(owned_vec_, &o), "VecRestoreArray");
  check(VecScatterBegin(to_ghost_, owned_vec_, ghost_vec_, INSERT_VALUES, SCATTER_FORWARD),
        "VecScatterBegin");
  check(VecScatterEnd(to_ghost_, owned_vec_, ghost_vec_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
  Eigen::VectorXd v(3 * static_cast<Eigen::Index>(lp_.global_node.size()));
  const PetscScalar* g = nullptr;
  check(VecGetArrayRead(ghost_vec_, &g), "VecGetArrayRead");
  std::copy(g, g + v.size(), v.data());
  check(VecRestoreArrayRead(ghost_vec_, &g), "VecRestoreArrayRead");
  return v;
}

Eigen::VectorXd PetscSystem::owned_rows(const Eigen::VectorXd& local) const {
  Eigen::VectorXd v(n_local());
  for (size_t i = 0; i < owned_.size(); ++i)
    v.segment<3>(3 * static_cast<Eigen::Index>(i)) = local.segment<3>(3 * owned_[i]);
  return v;
}

// A Newton attempt starts here: it tries the iterative solver again, unless it redoes a failed
// attempt on the factor (redo_with_factor), whose first system then gets a factor of its own.
void PetscSystem::set_activation(const std::vector<double>& alpha) {
  local_->set_activation(alpha);
  fallback_active_ = redo_;
  if (redo_) fallback_ready_ = false;
  redo_ = false;
  iterative_solved_ = false;
}

// Near a limit point an attempt can fail on the iterative solver's solutions alone, each within
// its tolerance (Newton follows the soft mode, and solutions that differ from the factor's by a
// loose tolerance or by GAMG's run-to-run round-off on 3 ranks send it elsewhere): an attempt that
// failed still on the iterative solver is redone as the direct path would do it. One that the
// fallback served when it failed is not: its last corrections were the factor's already, and its
// redo repeated its residuals to 6 digits (48x12x12 at alpha 0.9, docs/parallel.md); it is cut
// back, as the direct path's would be.
std::string PetscSystem::redo_with_factor() {
  if (par_.solver == ParallelSolver::direct || par_.fallback == FactorPackage::none || !par_.fallback_retry ||
      !fallback_fits_ || fallback_active_ || !iterative_solved_)
    return {};
  redo_ = true;
  ++fallback_attempts_;
  return "GMRES + the parallel factorisation (parallel.fallback " + name_of(par_.fallback, kFallbacks) + ")";
}

bool PetscSystem::assemble(const Eigen::VectorXd& u, Eigen::VectorXd& f_int, bool tangent) {
  Eigen::VectorXd f;
  const bool ok = all_true(local_->assemble(ghosted(u), f, tangent ? &K_ : nullptr,
                                            split_ && tangent ? &split_->volumes() : nullptr));
  if (tangent) matrix_loaded_ = whole_loaded_ = false;
  if (!ok) return false;
  f_int = owned_rows(f);
  return true;
}

Eigen::VectorXd PetscSystem::tangent_times(const Eigen::VectorXd& x) const {
  return owned_rows(K_ * ghosted(x));
}

// The owned block rows of a local tangent into M, with identity rows and columns on the
// constrained dofs scaled to the mean free diagonal (as the one-process system does). The local
// matrix is symmetric, so column 3l+k is row 3l+k: three consecutive columns are one block row.
void PetscSystem::load_rows(Mat M, const SparseMatrix& K) {
  const int* ptr = K.outerIndexPtr();
  const int* rows = K.innerIndexPtr();
  const double* val = K.valuePtr();
  double sums[2] = {0, 0};  // sum |K_ii| and count over free owned dofs
  for (int l : owned_)
    for (int k = 0; k < 3; ++k) {
      const int j = 3 * l + k;
      if (constrained_[3 * lp_.global_node[l] + k]) continue;
      for (int p = ptr[j]; p < ptr[j + 1]; ++p)
        if (rows[p] == j) sums[0] += std::abs(val[p]), sums[1] += 1;
    }
  sum_to_all(sums, 2);
  const double diag = dirichlet_diagonal(sums[0], sums[1]);
  std::vector<PetscInt> cols;
  std::vector<PetscScalar> vals;
  for (int l : owned_) {
    const int lo = ptr[3 * l], len = (ptr[3 * l + 1] - lo) / 3;
    cols.resize(static_cast<size_t>(len));
    vals.assign(val + lo, val + lo + 9 * len);
    for (int s = 0; s < len; ++s) cols[s] = block_[rows[lo + 3 * s] / 3];
    for (int k = 0; k < 3; ++k) {
      const bool row_fixed = constrained_[3 * lp_.global_node[l] + k];
      for (int s = 0; s < len; ++s) {
        const int node = rows[lo + 3 * s] / 3;
        for (int i = 0; i < 3; ++i) {
          double& v = vals[static_cast<size_t>(k) * 3 * len + 3 * s + i];
          if (row_fixed || constrained_[3 * lp_.global_node[node] + i])
            v = (node == l && i == k) ? diag : 0.0;
        }
      }
    }
    const PetscInt row = block_[l];
    check(MatSetValuesBlocked(M, 1, &row, len, cols.data(), vals.data(), INSERT_VALUES),
          "MatSetValuesBlocked");
  }
  check(MatAssemblyBegin(M, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(M, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
}

// load_rows of the local tangent in the sliding nodes' frames (K' = T^T K T; K itself without them).
void PetscSystem::load_in_frames(Mat M, const SparseMatrix& K) {
  if (frames_.empty()) return load_rows(M, K);
  SparseMatrix rotated = K;
  rotate_tangent(rotated, frame_of_local_, frames_);
  load_rows(M, rotated);
}

void PetscSystem::load_matrix() {
  if (matrix_loaded_) return;
  if (split_) {
    load_rows(A_, split_->displacement_block(K_));  // pressure_split: K_uu, in the frames
    split_->load();                                 // and the coupling and pressure blocks
  } else {
    load_in_frames(A_, K_);
  }
  matrix_loaded_ = true;
}

// The whole tangent as one matrix, for the fallback factorisation: A itself, except under the
// pressure split, where A holds K_uu and a second matrix of A's pattern (made at the first
// fallback) takes the tangent with its penalty.
Mat PetscSystem::whole_matrix() {
  load_matrix();
  if (!split_) return A_;
  if (!whole_) check(MatDuplicate(A_, MAT_DO_NOT_COPY_VALUES, &whole_), "MatDuplicate");
  if (!whole_loaded_) load_in_frames(whole_, K_);
  whole_loaded_ = true;
  return whole_;
}

// Builds ksp's preconditioner of `op` (a factorisation, or GAMG's hierarchy) and keeps it for the
// next solves; false on every rank when it failed on any.
bool PetscSystem::set_up(KSP ksp, Mat op, const char* what) {
  const auto t0 = std::chrono::steady_clock::now();
  check(KSPSetReusePreconditioner(ksp, PETSC_FALSE), "KSPSetReusePreconditioner");
  check(KSPSetOperators(ksp, op, op), "KSPSetOperators");
  check(KSPSetUp(ksp), what);
  PC pc = nullptr;
  check(KSPGetPC(ksp, &pc), "KSPGetPC");
  PCFailedReason why = PC_NOERROR;
  check(PCGetFailedReason(pc, &why), "PCGetFailedReason");
  check(KSPSetReusePreconditioner(ksp, PETSC_TRUE), "KSPSetReusePreconditioner");
  factor_seconds += seconds_since(t0);
  ++factorisations;
  return all_true(why == PC_NOERROR);
}

bool PetscSystem::setup_preconditioner() {
  have_factor_ = set_up(ksp_, op(), "KSPSetUp (parallel.solver, parallel.petsc_options, PETSC_OPTIONS)");
  stale_ = false;
  return have_factor_;
}

bool PetscSystem::factorise() {
  load_matrix();
  return setup_preconditioner();
}

bool PetscSystem::krylov(KSP ksp, Mat op, bool split, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                         double rtol, PetscInt max_it, int& iterations) {
  const auto t0 = std::chrono::steady_clock::now();
  // PETSc takes rtol below 1 only; the forcing tolerance reaches 1 when Newton is all but converged.
  check(KSPSetTolerances(ksp, std::min(rtol, std::nextafter(1.0, 0.0)), PETSC_DEFAULT, PETSC_DEFAULT, max_it),
        "KSPSetTolerances");
  PetscScalar* bb = nullptr;
  check(VecGetArray(b_, &bb), "VecGetArray");
  std::copy(b.data(), b.data() + b.size(), bb);
  check(VecRestoreArray(b_, &bb), "VecRestoreArray");
  check(KSPSetOperators(ksp, op, op), "KSPSetOperators");
  check(KSPSolve(ksp, split ? split_->rhs(b_) : b_, split ? split_->solution() : x_), "KSPSolve");
  PetscInt its = 0;
  KSPConvergedReason reason;
  check(KSPGetIterationNumber(ksp, &its), "KSPGetIterationNumber");
  check(KSPGetConvergedReason(ksp, &reason), "KSPGetConvergedReason");
  iterations = static_cast<int>(its);
  krylov_iterations += its;
  ++solves;
  if (reason > 0) {
    if (split) split_->displacement(x_);  // pressure_split
    const PetscScalar* a = nullptr;
    check(VecGetArrayRead(x_, &a), "VecGetArrayRead");
    x = Eigen::Map<const Eigen::VectorXd>(a, n_local());
    check(VecRestoreArrayRead(x_, &a), "VecRestoreArrayRead");
  }
  solve_seconds += seconds_since(t0);
  return reason > 0;
}

bool PetscSystem::krylov(const Eigen::VectorXd& b, Eigen::VectorXd& x, double rtol, int& iterations) {
  return krylov(ksp_, op(), split_ != nullptr, b, x, rtol, PETSC_DEFAULT, iterations);
}

// GMRES + the parallel factorisation (parallel.fallback) of the whole tangent, made on first use.
KSP PetscSystem::fallback_ksp() {
  if (fallback_) return fallback_;
  check(KSPCreate(PETSC_COMM_WORLD, &fallback_), "KSPCreate");
  // Its own prefix: the iterative solver's -ksp_* and -pc_* options in parallel.petsc_options do
  // not reach it ("-fallback_..." do).
  check(KSPSetOptionsPrefix(fallback_, "fallback_"), "KSPSetOptionsPrefix");
  check(KSPSetType(fallback_, KSPGMRES), "KSPSetType");
  check(KSPSetPCSide(fallback_, PC_RIGHT), "KSPSetPCSide");
  check(KSPSetNormType(fallback_, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
  check(KSPGMRESSetRestart(fallback_, par_.max_iterations), "KSPGMRESSetRestart");
  PC pc = nullptr;
  check(KSPGetPC(fallback_, &pc), "KSPGetPC");
  const bool mumps = par_.fallback == FactorPackage::mumps;
  check(PCSetType(pc, mumps ? PCCHOLESKY : PCLU), "PCSetType");
  check(PCFactorSetMatSolverType(pc, mumps ? MATSOLVERMUMPS : MATSOLVERSUPERLU_DIST),
        "PCFactorSetMatSolverType");
  PetscBool given = PETSC_FALSE;
  check(PetscOptionsHasName(nullptr, nullptr, "-fallback_mat_mumps_cntl_1", &given), "PetscOptionsHasName");
  if (mumps && !given)  // the direct solver's pivoting (newton.pivot_threshold)
    check(
        PetscOptionsSetValue(nullptr, "-fallback_mat_mumps_cntl_1", std::to_string(pivot_threshold_).c_str()),
        "PetscOptionsSetValue");
  check(PetscOptionsHasName(nullptr, nullptr, "-fallback_mat_mumps_icntl_23", &given), "PetscOptionsHasName");
  if (mumps && !given) {
    // The scalable paths serve where the factor may not fit: one that does not should fail, not
    // have the ranks killed for want of memory (parallel.fallback_memory).
    fallback_limit_mib_ = fallback_memory_limit_mib(par_.fallback_memory);
    if (fallback_limit_mib_ > 0)
      check(PetscOptionsSetValue(nullptr, "-fallback_mat_mumps_icntl_23",
                                 std::to_string(fallback_limit_mib_).c_str()),
            "PetscOptionsSetValue");
  }
  check(KSPSetFromOptions(fallback_), "KSPSetFromOptions (parallel.fallback)");
  return fallback_;
}

// The system by the fallback factorisation: the one of this Newton attempt reused while GMRES
// converges with it within newton.krylov_max_iterations, else a new one of this tangent.
bool PetscSystem::solve_by_factor(const Eigen::VectorXd& b, Eigen::VectorXd& x, double rtol,
                                  SolveReport& rep) {
  KSP ksp = fallback_ksp();
  int its = 0;
  if (fallback_ready_ && krylov(ksp, whole_matrix(), false, b, x, rtol, krylov_.max_iterations, its)) {
    rep.krylov_iterations = its;
    return true;
  }
  rep.failed_iterations += its;
  ++fallback_factorisations_;
  rep.refactorised = true;
  rep.backend = name_of(par_.fallback, kFallbacks);
  fallback_ready_ = set_up(ksp, whole_matrix(), "KSPSetUp (parallel.fallback)");
  if (!fallback_ready_) {
    PC pc = nullptr;
    check(KSPGetPC(ksp, &pc), "KSPGetPC");
    const std::string why = factor_memory_failure(pc, fallback_limit_mib_);
    if (!why.empty()) {
      // Without a fallback a solve given up early only ends its attempt: the iterative solver may
      // as well spend its whole budget.
      fallback_fits_ = false;
      give_up_.rule.from = 0;
      rep.fallback += (rep.fallback.empty() ? "" : "; but ") + why +
                      ": the fallback is off for the rest of the run (and no solve is given up before "
                      "parallel.max_iterations), this attempt fails";
    }
    return false;
  }
  const bool ok = krylov(ksp, whole_matrix(), false, b, x, rtol, par_.max_iterations, its);
  rep.krylov_iterations = its;
  return ok;
}

// With sliding nodes the matrix is in their rotated frames, so are b and x.
bool PetscSystem::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveReport& rep, double rtol) {
  if (frames_.empty()) return solve_in_frames(b, x, rep, rtol);
  Eigen::VectorXd local = b;
  rotate_vector(local, frame_of_owned_, frames_, true);
  const bool ok = solve_in_frames(local, x, rep, rtol);
  if (ok) rotate_vector(x, frame_of_owned_, frames_, false);
  return ok;
}

bool PetscSystem::solve_in_frames(const Eigen::VectorXd& b, Eigen::VectorXd& x, SolveReport& rep,
                                  double rtol) {
  load_matrix();
  rep = SolveReport{};
  // The fallback's floor is parallel.rtol: the iterative solver's -ksp_rtol does not reach it
  // (its options take the prefix -fallback_).
  const double factor_rtol = std::max(rtol, par_.rtol);
  rtol = std::max(rtol, base_rtol_);
  const bool reuse = par_.solver == ParallelSolver::direct && krylov_.reuse;
  if (reuse && have_factor_ && !stale_) {
    int its = 0;
    if (krylov(b, x, rtol, its)) {
      rep.krylov_iterations = its;
      stale_ = its > krylov_.refactor_iterations;
      return true;
    }
    rep.failed_iterations = its;
  }
  const bool iterative = par_.solver != ParallelSolver::direct;
  // This Newton attempt already needed the factorisation: it serves the rest of it.
  if (iterative && fallback_active_) {
    const bool solved = solve_by_factor(b, x, factor_rtol, rep);
    if (solved) ++fallback_solves_;
    return solved;
  }
  rep.refactorised = true;
  rep.backend = par_.solver == ParallelSolver::direct ? name_of(par_.factor_package, kFactorPackages)
                : split_                              ? "fieldsplit"
                                                      : "gamg";
  int its = 0;
  const bool ok = setup_preconditioner() && krylov(b, x, rtol, its);
  rep.krylov_iterations = its;
  if (ok && iterative) iterative_solved_ = true;
  if (ok || !iterative || par_.fallback == FactorPackage::none || !fallback_fits_) return ok;
  // The last resort (parallel.fallback): this system, and the rest of the attempt, by the factor.
  rep.failed_iterations = its;
  rep.fallback = "the iterative solver failed (" +
                 (give_up_.gave_up ? "given up after " + std::to_string(its) +
                                         " Krylov iterations, projected to miss its tolerance"
                                   : std::to_string(its) + " Krylov iterations") +
                 "): this Newton attempt goes on with GMRES + the parallel factorisation "
                 "(parallel.fallback " +
                 name_of(par_.fallback, kFallbacks) + ")";
  fallback_active_ = true;
  fallback_ready_ = false;
  const bool solved = solve_by_factor(b, x, factor_rtol, rep);
  if (solved) ++fallback_solves_;
  return solved;
}

std::vector<PointState> PetscSystem::point_states(const Eigen::VectorXd& u) const {
  return local_->point_states(ghosted(u));
}

bool PetscSystem::any(bool flag) const {
  int v = flag ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_LOR, PETSC_COMM_WORLD);
  return v != 0;
}

void PetscSystem::sum(double* v, int n) const { sum_to_all(v, n); }

std::vector<double> PetscSystem::gather(const std::vector<double>& owned, int width, bool cells) const {
  const std::vector<std::int64_t>& rows = cells ? layout_.own.cells : layout_.own.nodes;
  const int n = static_cast<int>(rows.size());
  std::vector<int> counts(static_cast<size_t>(size_)), at(static_cast<size_t>(size_), 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, PETSC_COMM_WORLD);
  int total = 0;
  for (int r = 0; r < size_; ++r) at[r] = total, total += counts[r];
  std::vector<std::int64_t> all_rows(rank_ == 0 ? static_cast<size_t>(total) : 0);
  MPI_Gatherv(rows.data(), n, MPI_INT64_T, all_rows.data(), counts.data(), at.data(), MPI_INT64_T, 0,
              PETSC_COMM_WORLD);
  for (int r = 0; r < size_; ++r) counts[r] *= width, at[r] *= width;
  std::vector<double> values(rank_ == 0 ? static_cast<size_t>(total) * width : 0);
  MPI_Gatherv(owned.data(), n * width, MPI_DOUBLE, values.data(), counts.data(), at.data(), MPI_DOUBLE, 0,
              PETSC_COMM_WORLD);
  std::vector<double> whole(values.size());
  for (size_t i = 0; i < all_rows.size(); ++i)
    std::copy(values.begin() + i * width, values.begin() + (i + 1) * width,
              whole.begin() + all_rows[i] * width);
  return whole;
}

json PetscSystem::describe() const {
  KSPType kt = nullptr;
  PCType pt = nullptr;
  PC pc = nullptr;
  KSPGetType(ksp_, &kt);
  KSPGetPC(ksp_, &pc);
  PCGetType(pc, &pt);
  json j{{"ranks", size_},
         {"solver", name_of(par_.solver, kParallelSolvers)},
         {"ksp", kt ? kt : ""},
         {"pc", pt ? pt : ""},
         {"petsc_options", par_.petsc_options}};
  MatSolverType st = nullptr;
  if (pt && (std::string(pt) == PCLU || std::string(pt) == PCCHOLESKY) &&
      PCFactorGetMatSolverType(pc, &st) == 0 && st)
    j["factor_package"] = st;
  if (split_) j["pressure_split"] = split_->describe(pc);
  if (par_.solver != ParallelSolver::direct)
    j["fallback"] = json{{"package", name_of(par_.fallback, kFallbacks)},
                         {"systems", fallback_solves_},
                         {"factorisations", fallback_factorisations_},
                         {"attempts", fallback_attempts_}};
  return j;
}

json PetscSystem::counters() const {
  double peak = peak_rss_mib();
  MPI_Allreduce(MPI_IN_PLACE, &peak, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  return json{{"factorisations", factorisations},
              {"linear_solves", solves},
              {"krylov_iterations", krylov_iterations},
              {"peak_memory_mib_per_rank", peak}};
}

}  // namespace mumodel::mechanics
