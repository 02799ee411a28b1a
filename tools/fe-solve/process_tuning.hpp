// SPDX-License-Identifier: GPL-3.0-or-later
// Heap tuning of the executables that factorise (fe-solve, fe-solve-mpi, the mechanics benchmark):
// a process-wide setting, so it belongs to the program, not to the library its tests also link.
#pragma once

namespace mumodel::fe_solve {

// Keeps freed memory in the process's heap (glibc: no mmap for large blocks, no trimming).
// Each factorisation allocates and frees its factor and workspace (hundreds of MB at 56k dofs);
// returned to the system, they are page-faulted in again every time: 2 s of 30 in the 64x16x16
// cuboid benchmark. Peak memory stays the same; the process just does not give it back early.
void keep_freed_memory();

}  // namespace mumodel::fe_solve
