// SPDX-License-Identifier: GPL-3.0-or-later
// Innervation ratios of Eq. 9 (Step 2): IR_s,i = ceil(N_SC IR_1 / IR_tot exp(i ln r_IR / N_MU)),
// with the third of {IR_1, IR_tot, r_IR} solved from the other two (docs/parameters.md reading 2).
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

namespace mumodel::anatomy {

// sum_{i=1..n} IR_1 exp(i ln r / n): the total the pool's ratios add up to (Eq. 9 unscaled).
double ratio_sum(double ir_1, double r_ir, int n_units);
// r_IR > 0 solving ratio_sum(ir_1, r, n) = ir_tot (scalar root find; InputError when none).
double solve_r_ir(double ir_1, double ir_tot, int n_units);
double solve_ir_1(double ir_tot, double r_ir, int n_units);

struct PoolSpec {
  int n_units = 50;
  std::optional<double> ir_1, ir_tot, r_ir;  // exactly two given
};

struct PoolRatios {
  double ir_1 = 0, ir_tot = 0, r_ir = 0;   // all three, after solving
  std::vector<std::int64_t> target;        // IR_s,i of Eq. 9 (ceiling)
  std::vector<std::int64_t> assigned;      // what each unit gets: the last units take what is left
  std::int64_t uninnervated = 0;           // scaffolds left over when sum(target) < N_SC
  std::int64_t shortfall = 0;              // sum(target) - sum(assigned) when sum(target) > N_SC
};

// Eq. 9 for n_scaffolds scaffolds. InputError when fewer than two of the three are given, when
// all three are, when a unit would get no scaffold, or when n_units > n_scaffolds.
PoolRatios pool_ratios(const PoolSpec& spec, std::int64_t n_scaffolds);
// Explicit ratios (e.g. Sect. 2.3.2's 2, 2, 2, 4, 5) with the same leftover rule.
PoolRatios explicit_ratios(const std::vector<std::int64_t>& ratios, std::int64_t n_scaffolds);

}  // namespace mumodel::anatomy
