// SPDX-License-Identifier: GPL-3.0-or-later
// What several masseter test files share: the study's folder and the degree per radian (one
// definition each, as the test folders compile in unity batches).
#pragma once
#include <string>

namespace masseter_test {

inline const std::string kPipe = std::string(MUMODEL_SOURCE) + "/pipelines/masseter";
inline constexpr double kDeg = 180.0 / 3.14159265358979323846;

}  // namespace masseter_test
