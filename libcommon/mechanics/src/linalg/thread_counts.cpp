// SPDX-License-Identifier: GPL-3.0-or-later
// The factorisations' thread counts and this process's memory high-water mark, for the
// one-process and the distributed fe-solve alike (the heap tuning is the executable's:
// tools/fe-solve/process_tuning.cpp).
#include <dlfcn.h>
#include <sys/resource.h>

#include "mumodel/mechanics/linear_solver.hpp"

namespace mumodel::mechanics {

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
