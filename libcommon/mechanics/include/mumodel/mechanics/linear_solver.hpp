// SPDX-License-Identifier: GPL-3.0-or-later
// The one small interface behind which fe-solve's sparse direct solves sit (docs/design.md): a
// distributed backend (e.g. PETSc) would be one more implementation of it.
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mumodel/mechanics/model.hpp"

namespace mumodel::mechanics {

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  // The backend's name; for "auto", the one that did the last factorisation.
  virtual std::string name() const = 0;
  // Symbolic analysis (ordering, elimination tree) of the pattern, done once and reused.
  virtual void analyze(const SparseMatrix& A) = 0;
  // Numeric factorisation of a matrix with the analysed pattern. Returns false when the matrix
  // is singular (or, for a Cholesky backend, not positive definite).
  virtual bool factorize(const SparseMatrix& A) = 0;
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& b) = 0;
  // False when solve() is only an approximate inverse (a single-precision factor): every system
  // then goes through GMRES, also right after a factorisation.
  virtual bool exact() const { return true; }
  // What an adaptive backend ("auto") has learnt from the matrices it has seen, so that a
  // checkpoint can restore it; 0 for the others.
  virtual int mode() const { return 0; }
  virtual void set_mode(int) {}
};

// The sparse direct solver (newton.linear_solver): cholmod (supernodal Cholesky, SPD only), mumps
// (LDL^T, symmetric indefinite), umfpack (LU), or automatic ("auto": CHOLMOD until a matrix is
// indefinite, MUMPS from that one on).
enum class LinearBackend { automatic, cholmod, mumps, umfpack };
inline const std::vector<std::pair<std::string, LinearBackend>> kLinearBackends = {
    {"auto", LinearBackend::automatic},
    {"cholmod", LinearBackend::cholmod},
    {"mumps", LinearBackend::mumps},
    {"umfpack", LinearBackend::umfpack}};
// The precision of the factorisation (newton.factor_precision): single is MUMPS LDL^T in float, an
// inexact factor that only preconditions GMRES; automatic ("auto") is resolved after parsing
// (resolved_factor_precision in solver.hpp) and never reaches a solver.
enum class FactorPrecision { automatic, double_precision, single_precision };
inline const std::vector<std::pair<std::string, FactorPrecision>> kFactorPrecisions = {
    {"auto", FactorPrecision::automatic},
    {"double", FactorPrecision::double_precision},
    {"single", FactorPrecision::single_precision}};
// True for the backends with a single-precision factorisation (MUMPS, also behind automatic).
inline bool has_single_precision(LinearBackend b) {
  return b == LinearBackend::automatic || b == LinearBackend::mumps;
}

// pivot_threshold: MUMPS's relative threshold for numerical pivoting (CNTL(1)), 0 for none.
// InputError for single precision with a backend that has none; std::invalid_argument for an
// unresolved (automatic) precision.
std::unique_ptr<LinearSolver> make_linear_solver(
    LinearBackend backend, double pivot_threshold,
    FactorPrecision precision = FactorPrecision::double_precision);

// The fill-reducing order of a symmetric matrix from the pattern of its lower triangle, perm[k] =
// the row eliminated k-th: the better of AMD and METIS nested dissection (fewest nonzeros in L).
// Also for factors of more than 2^31 entries (about 1.3M dofs of a hex8 cuboid), where CHOLMOD's
// 32-bit supernodal analysis fails. RuntimeError when CHOLMOD cannot order it (out of memory).
std::vector<int> fill_reducing_order(const SparseMatrix& A);

// Sets the thread count of the BLAS the factorisations call, when it is OpenBLAS (looked up at
// run time, so any libblas.so.3 links); a no-op for other BLAS. OpenBLAS threads spin while they
// wait: on cores shared with other work a factorisation can take 10 times as long.
void set_blas_threads(int n);

// Sets the OpenMP thread count of the calling thread's parallel regions (SuperLU_dist, GAMG's
// libraries under mpirun), when an OpenMP runtime is loaded: one per rank by default, as ranks
// already fill the cores and idle OpenMP threads spin.
void set_openmp_threads(int n);

// This process's resident-memory high-water mark [MiB].
double peak_rss_mib();

}  // namespace mumodel::mechanics
