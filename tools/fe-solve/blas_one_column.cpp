// SPDX-License-Identifier: GPL-3.0-or-later
// GEMM with a single right-hand column handed to GEMV: the same product, C = alpha op(A) b + beta C.
// MUMPS's solve phase calls GEMM once per front with NRHS = 1; OpenBLAS 0.3.21 (Debian 12) packs
// op(A) into a buffer before any GEMM, so every triangular solve read the factor three times
// (a perf profile of the 64x16x16 cuboid: a third of the run in sgemm_incopy / sgemm_itcopy).
// These definitions take precedence over the BLAS library's for MUMPS (dynamic symbol lookup
// finds the executable's first) and forward every other shape to the library's own GEMM.
#include <dlfcn.h>

#include <cstdlib>

namespace {

template <typename T>
using Gemm = void (*)(const char*, const char*, const int*, const int*, const int*, const T*, const T*,
                      const int*, const T*, const int*, const T*, T*, const int*);
template <typename T>
using Gemv = void (*)(const char*, const int*, const int*, const T*, const T*, const int*, const T*,
                      const int*, const T*, T*, const int*);

template <typename F>
F next_symbol(const char* name) {
  auto f = reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
  if (!f) std::abort();  // a BLAS without GEMM/GEMV cannot have linked
  return f;
}

bool transposed(const char* t) { return *t == 'T' || *t == 't' || *t == 'C' || *t == 'c'; }

template <typename T>
void gemm(const char* gemm_name, const char* gemv_name, const char* ta, const char* tb, const int* m,
          const int* n, const int* k, const T* alpha, const T* a, const int* lda, const T* b, const int* ldb,
          const T* beta, T* c, const int* ldc) {
  static const Gemm<T> library_gemm = next_symbol<Gemm<T>>(gemm_name);
  if (*n != 1 || *m <= 0 || *k <= 0)
    return library_gemm(ta, tb, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
  static const Gemv<T> library_gemv = next_symbol<Gemv<T>>(gemv_name);
  // op(B) is the column b (K x 1): contiguous, or a row of B (1 x K) with stride ldb.
  const int incx = transposed(tb) ? *ldb : 1, one = 1;
  if (transposed(ta))  // A is K x M
    library_gemv("T", k, m, alpha, a, lda, b, &incx, beta, c, &one);
  else  // A is M x K
    library_gemv("N", m, k, alpha, a, lda, b, &incx, beta, c, &one);
}

}  // namespace

extern "C" {
void sgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k, const float* alpha,
            const float* a, const int* lda, const float* b, const int* ldb, const float* beta, float* c,
            const int* ldc) {
  gemm<float>("sgemm_", "sgemv_", ta, tb, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
}
void dgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
            const int* ldc) {
  gemm<double>("dgemm_", "dgemv_", ta, tb, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
}
}
