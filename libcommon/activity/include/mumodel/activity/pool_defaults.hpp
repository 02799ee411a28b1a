// SPDX-License-Identifier: GPL-3.0-or-later
// The masseter pool of Sect. 2.3.3, whose figures several defaults of mu-activity share: 50 units,
// Eq. 9's innervation ratios 8 (unit 1) and 53 (unit 50), 34 of 50 recruited at the ramp's peak
// drive 0.375 and 25 of 50 at the force calibration.
#pragma once
#include <algorithm>
#include <cmath>

namespace mumodel::activity {

inline constexpr int kMasseterUnits = 50;
inline constexpr double kMasseterFirstSize = 8.0, kMasseterLastSize = 53.0;  // scaffolds per unit
inline constexpr double kMasseterPeakDrive = 0.375;
inline constexpr double kRecruitedShare = 0.68;      // 34 of 50 at kMasseterPeakDrive
inline constexpr double kForceRecruitedShare = 0.5;  // 25 of 50 at 20 % of the maximal force

// The default of a count of units for a pool of n: round(share n), at least 1.
inline int units_share(int n, double share) { return static_cast<int>(std::max(1L, std::lround(share * n))); }

}  // namespace mumodel::activity
