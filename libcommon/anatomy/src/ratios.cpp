// SPDX-License-Identifier: GPL-3.0-or-later
// Eq. 9: exponential innervation ratios, N_SC scaling, ceiling rounding and what it leaves over;
// when a unit would get no scaffold, the settings that would fit.
#include "mumodel/anatomy/ratios.hpp"

#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>

#include "mumodel/errors.hpp"

namespace mumodel::anatomy {
namespace {

// exp(i ln r / n) is evaluated in floating point: a product that should be an integer may come
// out a few ulps above it, and ceil() would then add a whole scaffold. Values within this
// relative distance of an integer are taken as that integer.
constexpr double kIntegerTolerance = 1e-9;
// The searches for settings that fit: doublings of r_IR before giving up, and halvings
// of the r_IR bracket (its ratio shrinks to 2^(2^-50), far below any printed digit).
constexpr int kMaxDoublings = 60;
constexpr int kBisections = 50;
// Units' ceilings evaluated, in all, when n_units are checked one by one.
constexpr std::int64_t kMaxScanWork = 10000000;

std::int64_t ceil_tolerant(double x) {
  const double r = std::round(x);
  if (std::abs(x - r) <= kIntegerTolerance * std::max(1.0, std::abs(x))) return static_cast<std::int64_t>(r);
  return static_cast<std::int64_t>(std::ceil(x));
}

// 0-based index of the first unit that gets no scaffold when the units are served smallest first
// and the last ones take what is left (docs/parameters.md reading 2); -1 when every unit gets one.
int first_starved(const std::vector<std::int64_t>& target, std::int64_t n_scaffolds) {
  std::int64_t left = n_scaffolds;
  for (std::size_t i = 0; i < target.size(); ++i) {
    const std::int64_t a = std::min(target[i], left);
    if (a < 1) return static_cast<int>(i);
    left -= a;
  }
  return -1;
}

// advice() says which settings would fit; it is only asked when a unit would get none.
PoolRatios distribute(std::vector<std::int64_t> target, std::int64_t n_scaffolds,
                      const std::function<std::string()>& advice) {
  const int n = static_cast<int>(target.size());
  require_input(n > 0, "the motor-unit pool is empty (n_units must be at least 1)");
  require_input(n <= n_scaffolds, "more motor units (" + std::to_string(n) + ") than scaffolds (" +
                                      std::to_string(n_scaffolds) + ")");
  const int starved = first_starved(target, n_scaffolds);
  if (starved >= 0)
    throw InputError("innervation ratios exceed the " + std::to_string(n_scaffolds) + " scaffolds: motor unit " +
                     std::to_string(starved + 1) + " of " + std::to_string(n) + " would get none; " + advice());
  PoolRatios out;
  out.target = std::move(target);
  out.assigned.resize(n);
  std::int64_t left = n_scaffolds;
  for (int i = 0; i < n; ++i) {
    out.assigned[i] = std::min(out.target[i], left);
    left -= out.assigned[i];
  }
  const std::int64_t total = std::accumulate(out.target.begin(), out.target.end(), std::int64_t{0});
  out.uninnervated = left;
  out.shortfall = total > n_scaffolds ? total - n_scaffolds : 0;
  return out;
}

struct Solved {
  double ir_1 = 0, ir_tot = 0, r_ir = 0;
};

// The third of {IR_1, IR_tot, r_IR} from the two given.
Solved solve(const PoolSpec& spec) {
  const int given = spec.ir_1.has_value() + spec.ir_tot.has_value() + spec.r_ir.has_value();
  require_input(given == 2, "Eq. 9 needs exactly two of ir_1, ir_tot and r_ir (" + std::to_string(given) + " given)");
  require_input(spec.n_units >= 1, "n_units must be at least 1");
  Solved q;
  if (!spec.r_ir) {
    q.ir_1 = *spec.ir_1;
    q.ir_tot = *spec.ir_tot;
    q.r_ir = solve_r_ir(q.ir_1, q.ir_tot, spec.n_units);
  } else if (!spec.ir_1) {
    q.ir_tot = *spec.ir_tot;
    q.r_ir = *spec.r_ir;
    q.ir_1 = solve_ir_1(q.ir_tot, q.r_ir, spec.n_units);
  } else {
    q.ir_1 = *spec.ir_1;
    q.r_ir = *spec.r_ir;
    q.ir_tot = ratio_sum(q.ir_1, q.r_ir, spec.n_units);
  }
  require_input(q.ir_1 > 0 && q.ir_tot > 0 && q.r_ir > 0, "IR_1, IR_tot and r_IR must be positive");
  return q;
}

std::vector<std::int64_t> eq9_targets(const Solved& q, int n_units, std::int64_t n_scaffolds) {
  std::vector<std::int64_t> target(n_units);
  const double scale = static_cast<double>(n_scaffolds) * q.ir_1 / q.ir_tot;
  const double g = std::log(q.r_ir) / n_units;
  for (int i = 1; i <= n_units; ++i) target[i - 1] = ceil_tolerant(scale * std::exp(i * g));
  return target;
}

bool fits(const PoolSpec& spec, std::int64_t n_scaffolds) {
  if (spec.n_units < 1 || spec.n_units > n_scaffolds) return false;
  try {
    return first_starved(eq9_targets(solve(spec), spec.n_units, n_scaffolds), n_scaffolds) < 0;
  } catch (const InputError&) {
    return false;  // no r_IR for these values
  }
}

// x rounded to `digits` significant digits, up or down.
double round_sig(double x, int digits, bool up) {
  const double e = std::pow(10.0, digits - 1 - std::floor(std::log10(x)));
  return (up ? std::ceil(x * e) : std::floor(x * e)) / e;
}

std::string num(double x) {
  std::ostringstream o;
  o << std::setprecision(12) << x;
  return o.str();
}

// The shortest rounding of x (up or down) that still fits, or nullopt.
std::optional<double> rounded_fit(double x, bool up, const std::function<bool(double)>& ok) {
  for (int digits = 2; digits <= 12; ++digits) {
    const double v = round_sig(x, digits, up);
    if (ok(v)) return v;
  }
  return ok(x) ? std::optional<double>(x) : std::nullopt;
}

// Settings that fit n_scaffolds: fewer units (the same two given quantities), or a steeper pool at
// the same n_units (only r_IR matters: ir_tot / ir_1 = ratio_sum(1, r_IR, n)), whose largest unit
// takes more; each is checked. Whether the ceilings fit jumps back and forth with r_IR and N_SC
// (316 scaffolds, 50 units, 100 / 10,000: 700 and 702 fit, 701 and 725 do not), so the steeper
// pool is one that fits, found by bisection, and more scaffolds are not offered.
std::string pool_advice(const PoolSpec& spec, const Solved& q, std::int64_t n_scaffolds) {
  std::vector<std::string> ways;
  {
    // Fewer units: every n up to n_safe fits, since there the largest unit's unrounded share
    // exceeds n - 1, and the other n - 1 ceilings, each less than one above its share, then
    // leave it at least one scaffold; that share only grows as n falls. Above n_safe the
    // ceilings are checked one n at a time (within a work limit) up to the first that fails.
    PoolSpec t = spec;
    auto safe = [&](int n) {
      t.n_units = n;
      try {
        const Solved s = solve(t);
        return static_cast<double>(n_scaffolds) * s.ir_1 / s.ir_tot * s.r_ir > n - 1;
      } catch (const InputError&) {
        return false;
      }
    };
    int lo = 1, hi = spec.n_units;  // one unit always fits: it takes every scaffold
    while (hi - lo > 1) {
      const int mid = lo + (hi - lo) / 2;
      (safe(mid) ? lo : hi) = mid;
    }
    std::int64_t work = 0;
    for (t.n_units = lo + 1; t.n_units < spec.n_units && work < kMaxScanWork; ++t.n_units, work += t.n_units) {
      if (!fits(t, n_scaffolds)) break;
      lo = t.n_units;
    }
    ways.push_back("n_units <= " + std::to_string(lo));
  }
  auto fits_r = [&](double r) {
    PoolSpec t;
    t.n_units = spec.n_units;
    t.ir_1 = 1.0;
    t.r_ir = r;
    return fits(t, n_scaffolds);
  };
  double lo = q.r_ir, hi = q.r_ir;
  bool found = false;
  for (int k = 0; k < kMaxDoublings && !found && std::isfinite(ratio_sum(1.0, 2 * hi, spec.n_units)); ++k) {
    lo = hi;
    hi *= 2;
    found = fits_r(hi);
  }
  if (found) {
    for (int k = 0; k < kBisections; ++k) {
      const double mid = std::sqrt(lo * hi);
      (fits_r(mid) ? hi : lo) = mid;
    }
    if (spec.r_ir) {
      if (auto r = rounded_fit(hi, true, fits_r)) ways.push_back("r_ir = " + num(*r));
    } else {
      // ir_1 and ir_tot given: keep ir_tot, lower ir_1 (a larger share for the largest unit).
      auto ok = [&](double ir_1) {
        PoolSpec t = spec;
        t.ir_1 = ir_1;
        return fits(t, n_scaffolds);
      };
      if (auto i1 = rounded_fit(q.ir_tot / ratio_sum(1.0, hi, spec.n_units), false, ok))
        ways.push_back("ir_1 = " + num(*i1) + " with ir_tot = " + num(q.ir_tot));
    }
  }
  std::string s = "these would fit: ";
  for (std::size_t i = 0; i < ways.size(); ++i) s += (i ? ", or " : "") + ways[i];
  return s;
}

}  // namespace

double ratio_sum(double ir_1, double r_ir, int n_units) {
  double s = 0.0;
  const double g = std::log(r_ir) / n_units;
  for (int i = 1; i <= n_units; ++i) s += std::exp(i * g);
  return ir_1 * s;
}

double solve_r_ir(double ir_1, double ir_tot, int n_units) {
  require_input(ir_1 > 0 && ir_tot > 0 && n_units > 0, "IR_1, IR_tot and n_units must be positive");
  auto f = [&](double r) { return ratio_sum(ir_1, r, n_units) - ir_tot; };
  // ratio_sum grows strictly with r from 0 (r -> 0) to infinity, so one root exists; bracket it.
  double lo = 1.0, hi = 1.0;
  while (f(lo) > 0) lo *= 0.5;
  while (f(hi) < 0) {
    hi *= 2.0;
    if (!std::isfinite(f(hi))) throw InputError("r_IR not found: IR_tot / IR_1 is too large");
  }
  if (f(lo) == 0) return lo;
  if (f(hi) == 0) return hi;
  boost::uintmax_t iters = 200;
  auto r = boost::math::tools::toms748_solve(f, lo, hi, boost::math::tools::eps_tolerance<double>(52), iters);
  return 0.5 * (r.first + r.second);
}

double solve_ir_1(double ir_tot, double r_ir, int n_units) { return ir_tot / ratio_sum(1.0, r_ir, n_units); }

PoolRatios pool_ratios(const PoolSpec& spec, std::int64_t n_scaffolds) {
  const Solved q = solve(spec);
  PoolRatios out = distribute(eq9_targets(q, spec.n_units, n_scaffolds), n_scaffolds,
                              [&] { return pool_advice(spec, q, n_scaffolds); });
  out.ir_1 = q.ir_1;
  out.ir_tot = q.ir_tot;
  out.r_ir = q.r_ir;
  return out;
}

PoolRatios explicit_ratios(const std::vector<std::int64_t>& ratios, std::int64_t n_scaffolds) {
  for (std::size_t i = 0; i < ratios.size(); ++i)
    require_input(ratios[i] >= 1, "ratio of motor unit " + std::to_string(i + 1) + " must be at least 1");
  auto advice = [&] {
    // Unit i starves when units 1..i-1 take every scaffold: the first i-1 ratios fit, and all of
    // them fit when the scaffolds outnumber the sum of all ratios but the last.
    const int i = first_starved(ratios, n_scaffolds);
    const std::int64_t need = std::accumulate(ratios.begin(), ratios.end() - 1, std::int64_t{0}) + 1;
    return "these would fit: the first " + std::to_string(i) + " ratios, or " + std::to_string(need) + " scaffolds";
  };
  PoolRatios out = distribute(ratios, n_scaffolds, advice);
  out.ir_1 = static_cast<double>(ratios.front());
  out.ir_tot = static_cast<double>(std::accumulate(ratios.begin(), ratios.end(), std::int64_t{0}));
  out.r_ir = static_cast<double>(ratios.back()) / ratios.front();
  return out;
}

}  // namespace mumodel::anatomy
