// SPDX-License-Identifier: GPL-3.0-or-later
// How much memory the fallback factorisation of Eq. 1's Newton systems may take on each rank, and
// whether a factorisation failed for want of it: the scalable paths are used where the factor
// does not fit, so their last resort must fail cleanly there instead of being killed.
#pragma once
#include <petscksp.h>

#include <string>

namespace mumodel::mechanics {

// MiB each rank's MUMPS factorisation may allocate (its ICNTL(23)): `configured` when above 0,
// else the available memory of each rank's machine (MemAvailable of /proc/meminfo) shared by the
// ranks on it; the least over all ranks, so that MUMPS has one limit. 0 when it is unknown.
long fallback_memory_limit_mib(double configured);

// Non-empty when the factorisation of `pc` failed for memory (MUMPS's INFOG(1) -8, -9, -11, -13,
// -19): what it needed against `limit_mib` (INFOG(16), the largest estimate over the ranks).
std::string factor_memory_failure(PC pc, long limit_mib);

}  // namespace mumodel::mechanics
