// SPDX-License-Identifier: GPL-3.0-or-later
// Backends of the LinearSolver interface: CHOLMOD and UMFPACK (SuiteSparse, through Eigen's
// CholmodSupport and UmfPackSupport) and MUMPS (symmetric indefinite LDL^T with pivoting);
// symbolic analysis once per pattern, numeric factorisation per call.
#include "mumodel/mechanics/linear_solver.hpp"

#include <dmumps_c.h>
#include <smumps_c.h>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/errors.hpp"

namespace mumodel::mechanics {
namespace {

// Eigen's supernodal LL^T with the analysed factor's fill-reducing permutation made visible.
class SupernodalLLT : public Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> {
 public:
  // False when CHOLMOD's analysis failed (Eigen does not say): with 32-bit indices a factor of
  // more than 2^31 entries cannot be analysed.
  bool analysed() const { return m_cholmodFactor != nullptr; }
  // perm[k] = the row of A eliminated k-th.
  std::vector<int> permutation() const {
    const int* p = static_cast<const int*>(m_cholmodFactor->Perm);
    return std::vector<int>(p, p + m_cholmodFactor->n);
  }
};

// The better of AMD and METIS nested dissection (fewest nonzeros in L): on 3D meshes METIS has
// about a third of AMD's flops (64x16x16 hex8 cuboid: 3.5e10 against 9.5e10).
void amd_or_metis(cholmod_common& c) {
  c.nmethods = 2;
  c.method[0].ordering = CHOLMOD_AMD;
  c.method[1].ordering = CHOLMOD_METIS;
}

class Cholmod : public LinearSolver {
 public:
  Cholmod() {
    // An indefinite matrix is an expected outcome here (the caller falls back or cuts back):
    // no warning on stderr, and stop at the first non-positive pivot.
    llt_.cholmod().print = 0;
    llt_.cholmod().quick_return_if_not_posdef = 1;
    amd_or_metis(llt_.cholmod());
  }
  std::string name() const override { return "cholmod"; }
  void analyze(const SparseMatrix& A) override {
    llt_.analyzePattern(A);
    if (!llt_.analysed())
      throw RuntimeError("CHOLMOD's supernodal analysis failed for " + std::to_string(A.rows()) +
                         " unknowns (status " + std::to_string(llt_.cholmod().status) +
                         "; -3: the factor needs more than 32-bit indices, -2: out of memory); "
                         "newton.linear_solver mumps factorises this size");
  }
  bool factorize(const SparseMatrix& A) override {
    llt_.factorize(A);
    return llt_.info() == Eigen::Success;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) override { return llt_.solve(b); }
  std::vector<int> permutation() const { return llt_.permutation(); }

 private:
  SupernodalLLT llt_;
};

class Umfpack : public LinearSolver {
 public:
  std::string name() const override { return "umfpack"; }
  void analyze(const SparseMatrix& A) override { lu_.analyzePattern(A); }
  bool factorize(const SparseMatrix& A) override {
    lu_.factorize(A);
    return lu_.info() == Eigen::Success;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) override { return lu_.solve(b); }

 private:
  Eigen::UmfPackLU<SparseMatrix> lu_;
};

// The two precisions of MUMPS's C interface: the same structure and driver, one per arithmetic.
template <typename T>
struct MumpsArithmetic;
template <>
struct MumpsArithmetic<double> {
  using Struc = DMUMPS_STRUC_C;
  static void call(Struc* id) { dmumps_c(id); }
  static constexpr const char* name = "mumps";
};
template <>
struct MumpsArithmetic<float> {
  using Struc = SMUMPS_STRUC_C;
  static void call(Struc* id) { smumps_c(id); }
  static constexpr const char* name = "mumps (single)";
};

// Multifrontal LDL^T of the lower triangle (MUMPS, sequential build, SYM = 2: symmetric,
// possibly indefinite, with threshold pivoting). For an active muscle past the peak of its
// nominal stress the tangent is indefinite; SuiteSparse has no supernodal LDL^T and UMFPACK's LU
// costs 4-5 times as much. The pivot order is CHOLMOD's (METIS or AMD, the better): MUMPS's own
// (SCOTCH/METIS on the compressed graph) had 1.6 times the entries and twice the flops on the
// 64x16x16 hex8 cuboid (5.2e7 and 7.4e10).
// Scalar T: the factor's precision. With float the factor takes half the memory and every
// triangular solve reads half the bytes; it is then only a preconditioner (exact() false), the
// double-precision answer coming from GMRES on the double-precision tangent.
template <typename T>
class Mumps : public LinearSolver {
 public:
  explicit Mumps(double pivot_threshold) {
    id_.comm_fortran = kUseCommWorld;
    id_.par = 1;
    id_.sym = 2;
    run(-1);
    id_.icntl[0] = id_.icntl[1] = id_.icntl[2] = -1;  // no messages: failures are reported by the caller
    id_.icntl[3] = 0;
    // Null-pivot detection: a singular matrix is rarely exactly singular in floating point, and
    // its tiny pivots would give a meaningless solve rather than a failure.
    id_.icntl[23] = 1;
    // Threshold pivoting keeps |pivot| >= CNTL(1) times its column; MUMPS's 0.01 delays many
    // pivots of these tangents and costs 1.8 times a factorisation with 0.001 (2.3 s against
    // 1.3 s at 56k dofs), and every solve is checked by GMRES on the true residual anyway.
    id_.cntl[0] = pivot_threshold;
  }
  ~Mumps() override { run(-2); }
  Mumps(const Mumps&) = delete;
  Mumps& operator=(const Mumps&) = delete;
  std::string name() const override { return MumpsArithmetic<T>::name; }
  bool exact() const override { return std::is_same_v<T, double>; }
  void analyze(const SparseMatrix& A) override {
    irn_.clear(), jcn_.clear(), index_.clear();
    for (int j = 0; j < A.cols(); ++j)
      for (int k = A.outerIndexPtr()[j]; k < A.outerIndexPtr()[j + 1]; ++k)
        if (A.innerIndexPtr()[k] >= j) {
          irn_.push_back(A.innerIndexPtr()[k] + 1);
          jcn_.push_back(j + 1);
          index_.push_back(k);
        }
    values_.assign(index_.size(), 0.0);
    std::vector<int> perm = std::move(ordering_);
    if (perm.size() != static_cast<size_t>(A.rows())) perm = fill_reducing_order(A);
    perm_in_.assign(perm.size(), 0);
    for (size_t k = 0; k < perm.size(); ++k)
      perm_in_[static_cast<size_t>(perm[k])] = static_cast<MUMPS_INT>(k + 1);
    id_.perm_in = perm_in_.data();
    id_.icntl[6] = 1;  // the given pivot order
    id_.n = static_cast<MUMPS_INT>(A.rows());
    id_.nnz = static_cast<MUMPS_INT8>(index_.size());
    id_.irn = irn_.data();
    id_.jcn = jcn_.data();
    id_.a = values_.data();
    run(1);
    analysed_ = id_.infog[0] >= 0;
  }
  bool factorize(const SparseMatrix& A) override {
    if (!analysed_) return false;
    for (size_t i = 0; i < index_.size(); ++i) values_[i] = static_cast<T>(A.valuePtr()[index_[i]]);
    // Too little workspace for the delayed pivots (INFOG(1) = -8, -9): more, and again.
    for (int attempt = 0; attempt < 4; ++attempt) {
      run(2);
      if (id_.infog[0] != -8 && id_.infog[0] != -9) break;
      id_.icntl[13] *= 2;
    }
    return id_.infog[0] >= 0 && id_.infog[27] == 0;  // INFOG(28): null pivots found
  }
  // The pivot order of the next analyze (perm[k] = the row eliminated k-th), when a CHOLMOD
  // analysis of the same pattern has one already.
  void use_ordering(std::vector<int> perm) { ordering_ = std::move(perm); }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) override {
    rhs_ = b.cast<T>();
    id_.rhs = rhs_.data();
    id_.nrhs = 1;
    id_.lrhs = id_.n;
    run(3);
    if (id_.infog[0] < 0)
      return Eigen::VectorXd::Constant(b.size(), std::numeric_limits<double>::quiet_NaN());
    return rhs_.template cast<double>();
  }

 private:
  static constexpr MUMPS_INT kUseCommWorld = -987654;
  void run(int job) {
    id_.job = job;
    MumpsArithmetic<T>::call(&id_);
  }
  typename MumpsArithmetic<T>::Struc id_{};
  std::vector<MUMPS_INT> irn_, jcn_, perm_in_;
  std::vector<int> ordering_;
  std::vector<int> index_;
  std::vector<T> values_;
  Eigen::Matrix<T, Eigen::Dynamic, 1> rhs_;
  bool analysed_ = false;
};

// Cholesky while the tangent is positive definite (a passive or lightly active muscle); MUMPS
// LDL^T from the first matrix that is not (active fibres on the falling branch of their nominal
// stress, nearly incompressible states far from equilibrium) on, since later tangents of the run
// are mostly indefinite too and a failed Cholesky costs about as much as a successful one. The
// LDL^T symbolic analysis is done once, when first needed.
class Auto : public LinearSolver {
 public:
  explicit Auto(double pivot_threshold) : ldlt_(pivot_threshold) {}
  std::string name() const override { return use_ldlt_ ? "auto: mumps" : "auto: cholmod"; }
  void analyze(const SparseMatrix& A) override {
    pattern_ = A;
    ldlt_ready_ = false;
    // A factor too large for CHOLMOD's 32-bit indices leaves MUMPS (64-bit) for every matrix.
    try {
      chol_.analyze(A);
      chol_fits_ = true;
    } catch (const RuntimeError&) {
      chol_fits_ = false;
    }
  }
  bool factorize(const SparseMatrix& A) override {
    if (!indefinite_seen_ && chol_fits_) {
      use_ldlt_ = false;
      if (chol_.factorize(A)) return true;
      indefinite_seen_ = true;
    }
    use_ldlt_ = true;
    if (!ldlt_ready_) {
      if (chol_fits_) ldlt_.use_ordering(chol_.permutation());
      ldlt_.analyze(pattern_);
      ldlt_ready_ = true;
    }
    return ldlt_.factorize(A);
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) override {
    return use_ldlt_ ? ldlt_.solve(b) : chol_.solve(b);
  }
  int mode() const override { return indefinite_seen_ ? 1 : 0; }
  void set_mode(int m) override { indefinite_seen_ = m != 0; }

 private:
  Cholmod chol_;
  Mumps<double> ldlt_;
  SparseMatrix pattern_;
  bool use_ldlt_ = false, ldlt_ready_ = false, indefinite_seen_ = false, chol_fits_ = true;
};

}  // namespace

// CHOLMOD's choice through its 64-bit interface and a simplicial analysis, which forms only the
// column counts: an order is found also where the 32-bit supernodal analysis cannot hold the
// factor's pattern, and without the memory of that pattern.
std::vector<int> fill_reducing_order(const SparseMatrix& A) {
  using Long = SuiteSparse_long;
  std::vector<Long> col(static_cast<size_t>(A.cols()) + 1, 0), row;
  row.reserve(static_cast<size_t>(A.nonZeros() / 2 + A.cols()));
  for (int j = 0; j < A.cols(); ++j) {
    for (int k = A.outerIndexPtr()[j]; k < A.outerIndexPtr()[j + 1]; ++k)
      if (A.innerIndexPtr()[k] >= j) row.push_back(A.innerIndexPtr()[k]);
    col[static_cast<size_t>(j) + 1] = static_cast<Long>(row.size());
  }
  cholmod_sparse S{};
  S.nrow = S.ncol = static_cast<size_t>(A.rows());
  S.nzmax = row.size();
  S.p = col.data();
  S.i = row.data();
  S.stype = -1;  // the lower triangle stands for the symmetric matrix
  S.itype = CHOLMOD_LONG;
  S.xtype = CHOLMOD_PATTERN;
  S.dtype = CHOLMOD_DOUBLE;
  S.sorted = 1;
  S.packed = 1;
  cholmod_common c;
  cholmod_l_start(&c);
  c.print = 0;
  c.supernodal = CHOLMOD_SIMPLICIAL;
  amd_or_metis(c);
  cholmod_factor* L = cholmod_l_analyze(&S, &c);
  const int status = c.status;
  std::vector<int> perm;
  if (L) {
    const Long* p = static_cast<const Long*>(L->Perm);
    perm.assign(p, p + L->n);
    cholmod_l_free_factor(&L, &c);
  }
  cholmod_l_finish(&c);
  if (perm.size() != static_cast<size_t>(A.rows()))
    throw RuntimeError("CHOLMOD could not order the tangent's " + std::to_string(A.rows()) +
                       " unknowns (status " + std::to_string(status) + ", -2: out of memory)");
  return perm;
}

std::unique_ptr<LinearSolver> make_linear_solver(LinearBackend backend, double pivot_threshold,
                                                 FactorPrecision precision) {
  if (precision == FactorPrecision::automatic)
    throw std::invalid_argument("make_linear_solver: an unresolved factor precision (resolve 'auto' first)");
  if (precision == FactorPrecision::single_precision) {
    // MUMPS is the only backend here with a single-precision factorisation (SuiteSparse 5 has
    // none), and its LDL^T serves SPD and indefinite tangents alike.
    if (has_single_precision(backend)) return std::make_unique<Mumps<float>>(pivot_threshold);
    throw InputError("newton.factor_precision 'single' needs newton.linear_solver 'auto' or 'mumps' (got '" +
                     name_of(backend, kLinearBackends) +
                     "': CHOLMOD and UMFPACK have no single-precision factorisation)");
  }
  switch (backend) {
    case LinearBackend::cholmod:
      return std::make_unique<Cholmod>();
    case LinearBackend::umfpack:
      return std::make_unique<Umfpack>();
    case LinearBackend::mumps:
      return std::make_unique<Mumps<double>>(pivot_threshold);
    case LinearBackend::automatic:
      break;
  }
  return std::make_unique<Auto>(pivot_threshold);
}

}  // namespace mumodel::mechanics
