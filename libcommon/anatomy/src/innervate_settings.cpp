// SPDX-License-Identifier: GPL-3.0-or-later
// The innervate config: Eq. 9 pool (any two of IR_1, IR_tot, r_IR) or explicit ratios, and the
// Step 3 parameters {c_a, R, D, Delta_R, Delta_D, W} (Eqs. 10-12), all in SI units.
#include <cmath>

#include "mumodel/anatomy/innervate.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/kdtree.hpp"

namespace mumodel::anatomy {
namespace {

// Sect. 2.3.1's pool, used when none of ir_1, ir_tot, r_ir is given.
constexpr double kDefaultIr1 = 100.0;
constexpr double kDefaultIrTot = 10000.0;

}  // namespace

InnervateSettings read_innervate_settings(Config& cfg) {
  const InnervateSettings d;  // the defaults
  InnervateSettings s;
  s.pool.n_units =
      static_cast<int>(cfg.integer("n_units", d.pool.n_units, 1, 1000000, "number of motor units N_MU"));
  s.pool.ir_1 = cfg.number_optional("ir_1", Range::positive(), "1", "innervation ratio of the smallest unit IR_1 (Eq. 9)");
  s.pool.ir_tot = cfg.number_optional("ir_tot", Range::positive(), "1", "total innervation IR_tot (Eq. 9)");
  s.pool.r_ir = cfg.number_optional("r_ir", Range::positive(), "1", "ratio of largest to smallest innervation ratio r_IR (Eq. 9)");
  auto ratios = cfg.numbers_optional("ratios", 0, Range::at_least(1), "1",
                                     "explicit innervation ratios (scaffolds per unit, smallest first); replaces Eq. 9");
  if (ratios) {
    if (s.pool.ir_1 || s.pool.ir_tot || s.pool.r_ir)
      cfg.fail("ratios", "either explicit ratios or Eq. 9 parameters (ir_1, ir_tot, r_ir), not both");
    if (ratios->empty()) cfg.fail("ratios", "a non-empty list");
    for (double r : *ratios) {
      if (r != std::floor(r)) cfg.fail("ratios", "whole numbers of scaffolds");
      s.explicit_ratios.push_back(static_cast<std::int64_t>(r));
    }
    if (cfg.has("n_units") && static_cast<std::size_t>(s.pool.n_units) != ratios->size())
      cfg.fail("n_units", "the length of 'ratios' (" + std::to_string(ratios->size()) + ")");
    s.pool.n_units = static_cast<int>(ratios->size());
    cfg.record("n_units", s.pool.n_units);
  } else if (!s.pool.ir_1 && !s.pool.ir_tot && !s.pool.r_ir) {
    s.pool.ir_1 = kDefaultIr1;
    s.pool.ir_tot = kDefaultIrTot;
    cfg.record("ir_1", kDefaultIr1);
    cfg.record("ir_tot", kDefaultIrTot);
  } else {
    const int given = s.pool.ir_1.has_value() + s.pool.ir_tot.has_value() + s.pool.r_ir.has_value();
    if (given != 2) cfg.fail(!s.pool.ir_1 ? "ir_1" : (!s.pool.ir_tot ? "ir_tot" : "r_ir"),
                             "exactly two of ir_1, ir_tot and r_ir (" + std::to_string(given) + " given)");
  }

  s.R = cfg.number("R", d.R, Range::positive(), "m", "search radius about the reference seed c_i (Eq. 10)");
  s.D = cfg.number("D", d.D, Range::positive(), "m", "search radius about the anchor c_a (Eq. 11)");
  s.delta_R =
      cfg.number("delta_R", d.delta_R, Range::positive(), "m", "growth of R when no free seed is within R");
  s.delta_D =
      cfg.number("delta_D", d.delta_D, Range::positive(), "m", "growth of D when no free seed is within D");

  // One key of three forms, each read with its form's read.
  const std::string forms =
      "\"centre\", [x, y, z] in m or {\"cell_set\": ..., \"toward\": [x, y, z], \"offset\": m}";
  const std::string doc =
      "anchor c_a of Eq. 11, snapped to the nearest seed: \"centre\" (the mean of all seeds), a point "
      "[x, y, z] in m, or {\"cell_set\", \"toward\", \"offset\"} (that set's seed centroid "
      "moved offset m along toward)";
  switch (cfg.form("anchor", forms, "m", doc)) {
    case Config::Form::absent:
      cfg.record("anchor", "centre");
      break;
    case Config::Form::string:
      if (cfg.string_optional("anchor", forms, doc) != "centre") cfg.fail("anchor", forms);
      break;
    case Config::Form::array: {
      const auto p = cfg.numbers_optional("anchor", 3, Range::any(), "m", doc);
      s.anchor = Vec3((*p)[0], (*p)[1], (*p)[2]);
      break;
    }
    case Config::Form::object: {
      Config r = cfg.child("anchor");
      InnervateSettings::AnchorRule rule;
      rule.cell_set = r.string("cell_set", "", {}, "cell set (seed_set of the scaffolds) the anchor lies in");
      if (rule.cell_set.empty()) r.fail("cell_set", "the name of a cell set the scaffolds were seeded in");
      auto t = r.numbers_optional("toward", 3, Range::any(), "1",
                                  "direction the anchor is moved from the set's seed centroid");
      const double offset =
          r.number("offset", rule.offset, Range::at_least(0.0), "m", "distance moved along 'toward'");
      if (offset > 0 || t) {
        if (!t) r.fail("toward", "a direction [x, y, z] (needed with a non-zero 'offset')");
        rule.toward = Vec3((*t)[0], (*t)[1], (*t)[2]);
        if (!(rule.toward.norm() > 0)) r.fail("toward", "a non-zero vector");
        rule.toward.normalize();
      }
      rule.offset = offset;
      s.anchor_rule = rule;
      break;
    }
    default:
      cfg.fail("anchor", forms);
  }

  auto W = cfg.numbers_optional("W", 9, Range::any(), "1/1", "Eq. 12 weighting matrix, 9 numbers row by row (SPD)");
  auto lam = cfg.numbers_optional("W_eigenvalues", 3, Range::positive(), "1", "eigenvalues lambda_1..3 of W (Eq. 12)");
  auto vec = cfg.numbers_optional("W_eigenvectors", 9, Range::any(), "1", "eigenvectors w_1, w_2, w_3 of W, 3 numbers each");
  if (W && (lam || vec)) cfg.fail("W", "either W or W_eigenvalues + W_eigenvectors, not both");
  if (lam.has_value() != vec.has_value())
    cfg.fail(lam ? "W_eigenvectors" : "W_eigenvalues", "W_eigenvalues and W_eigenvectors together");
  if (W) {
    Mat3 m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = (*W)[3 * i + j];
    try {
      spd_sqrt(m);  // checks symmetry and positive definiteness
    } catch (const InputError&) {
      cfg.fail("W", "a symmetric positive definite matrix");
    }
    s.W = m;
  } else if (lam) {
    Mat3 V;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) V(i, j) = (*vec)[3 * j + i];
    try {
      s.W = metric_from_eigen(Vec3((*lam)[0], (*lam)[1], (*lam)[2]), V);
    } catch (const InputError&) {
      cfg.fail("W_eigenvectors", "three linearly independent vectors");
    }
  } else {
    cfg.record("W", json::array({1, 0, 0, 0, 1, 0, 0, 0, 1}));
  }
  return s;
}

}  // namespace mumodel::anatomy
