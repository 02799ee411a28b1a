// SPDX-License-Identifier: GPL-3.0-or-later
// Process-wide settings of the factorisations' environment (BLAS threads, heap trimming), for
// the one-process and the distributed fe-solve alike.
#include <dlfcn.h>
#include <malloc.h>
#include <sys/resource.h>

#include <limits>

#include "mumodel/mechanics/linear_solver.hpp"

namespace mumodel::mechanics {

void keep_freed_memory() {
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
}

void set_blas_threads(int n) {
  using SetThreads = void (*)(int);
  if (auto f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(n);
}

void set_openmp_threads(int n) {
  using SetThreads = void (*)(int);
  if (auto f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "omp_set_num_threads"))) f(n);
}

double peak_rss_mib() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux: kB
}

}  // namespace mumodel::mechanics
