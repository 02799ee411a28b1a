// SPDX-License-Identifier: GPL-3.0-or-later
// Heap tuning of the executables that factorise (see process_tuning.hpp).
#include "process_tuning.hpp"

#include <malloc.h>

#include <limits>

namespace mumodel::fe_solve {

void keep_freed_memory() {
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
}

}  // namespace mumodel::fe_solve
