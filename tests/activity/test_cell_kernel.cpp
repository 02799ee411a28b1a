// SPDX-License-Identifier: GPL-3.0-or-later
// The fibres' vectorised cell step against the classical Runge-Kutta step written over unit_rhs
// (model.hpp) node by node: the same bits for every node, with and without the discharge current,
// for the plain rate scaling and the slow-to-fast kCa_on span, whatever the SIMD clone, with or
// without precompiled headers (cell_kernel.cpp skips them: libcommon/activity/CMakeLists.txt).
#include <gtest/gtest.h>

#include <random>

#include "mumodel/activity/cell_kernel.hpp"
#include "mumodel/activity/model.hpp"

using namespace mumodel::activity;

namespace {
void reference_rk4(const UnitModel& m, double s, bool stim, double h, double* y) {
  double k1[kNumStates], k2[kNumStates], k3[kNumStates], k4[kNumStates], w[kNumStates];
  unit_rhs(m, s, stim, y, k1);
  for (int i = 0; i < kNumStates; ++i) w[i] = y[i] + 0.5 * h * k1[i];
  unit_rhs(m, s, stim, w, k2);
  for (int i = 0; i < kNumStates; ++i) w[i] = y[i] + 0.5 * h * k2[i];
  unit_rhs(m, s, stim, w, k3);
  for (int i = 0; i < kNumStates; ++i) w[i] = y[i] + h * k3[i];
  unit_rhs(m, s, stim, w, k4);
  for (int i = 0; i < kNumStates; ++i) y[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}
}  // namespace

TEST(CellKernel, EqualsTheRungeKuttaStepOverUnitRhsBitForBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uv(-0.1, 1.1), x(0.0, 0.3);
  for (const double kca_on_fast : {1.0, 35.0}) {
    UnitModel m;
    m.bridges.span = {0.5, 2.0, kca_on_fast};
    for (const double s : {0.486, 1.0, 2.06}) {
      const CellCoefficients c(m, s);
      for (const bool stim : {false, true}) {
        const std::size_t n = 37;  // not a multiple of any lane count: the remainder loop too
        NodeStates y(n);
        std::vector<State> ref(n);
        for (std::size_t i = 0; i < n; ++i) {
          ref[i] = {uv(rng), uv(rng), x(rng), x(rng), x(rng)};
          y.u[i] = ref[i][kU];
          y.v[i] = ref[i][kV];
          y.d[i] = ref[i][kD];
          y.a1[i] = ref[i][kA1];
          y.a2[i] = ref[i][kA2];
        }
        for (int step = 0; step < 3; ++step) {
          rk4_nodes(c, stim, 7.3e-6, y, 0, n);
          for (State& r : ref) reference_rk4(m, s, stim, 7.3e-6, r.data());
        }
        for (std::size_t i = 0; i < n; ++i) {
          EXPECT_EQ(y.u[i], ref[i][kU]) << "node " << i << " s " << s << " stim " << stim;
          EXPECT_EQ(y.v[i], ref[i][kV]) << "node " << i;
          EXPECT_EQ(y.d[i], ref[i][kD]) << "node " << i;
          EXPECT_EQ(y.a1[i], ref[i][kA1]) << "node " << i;
          EXPECT_EQ(y.a2[i], ref[i][kA2]) << "node " << i;
        }
      }
    }
  }
}

TEST(CellKernel, StepsOnlyTheGivenRange) {
  UnitModel m;
  const CellCoefficients c(m, 1.0);
  NodeStates y(10);
  rk4_nodes(c, true, 1e-5, y, 3, 6);
  for (std::size_t i = 0; i < 10; ++i) {
    if (i >= 3 && i < 6)
      EXPECT_GT(y.u[i], 0.0) << i;  // the current raised u
    else
      EXPECT_EQ(y.u[i], 0.0) << i;
  }
}
