// SPDX-License-Identifier: GPL-3.0-or-later
// A default-constructed parameter struct is what parsing the empty config gives: the defaults
// live in the struct's initialisers, and no reader keeps a literal of its own.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "mumodel/config.hpp"
#include "mumodel/mechanics/fe_solve.hpp"
#include "mumodel/mechanics/material.hpp"
#include "mumodel/mechanics/model.hpp"
#include "mumodel/mechanics/parallel_options.hpp"
#include "mumodel/mechanics/solver.hpp"
#include "run_tool.hpp"

using namespace mumodel;
using namespace mumodel::mechanics;

namespace {

void expect_same(const TissueParams& a, const TissueParams& b, const char* which) {
  EXPECT_EQ(a.c1, b.c1) << which;
  EXPECT_EQ(a.c2, b.c2) << which;
  EXPECT_EQ(a.c3, b.c3) << which;
  EXPECT_EQ(a.c4, b.c4) << which;
  EXPECT_EQ(a.c5, b.c5) << which;
  EXPECT_EQ(a.c6, b.c6) << which;
}

// fe-solve's --print-defaults as JSON: the sections no public reader returns (element, output).
json printed_defaults() {
  std::ostringstream os;
  print_fe_solve_defaults(os, DefaultsFormat::json);
  return json::parse(os.str());
}

}  // namespace

TEST(ConfigDefaults, MaterialIsTheParsedDefaultMaterial) {
  Config c = Config::empty();
  const Material parsed = read_material(c), d;
  EXPECT_EQ(parsed.law, d.law);
  expect_same(parsed.muscle, d.muscle, "muscle");
  expect_same(parsed.tendon, d.tendon, "tendon");
  EXPECT_EQ(parsed.penalty, d.penalty);
  EXPECT_EQ(parsed.s_max, d.s_max);
  EXPECT_EQ(parsed.lambda_opt, d.lambda_opt);
  EXPECT_EQ(parsed.w_asc, d.w_asc);
  EXPECT_EQ(parsed.w_dsc, d.w_dsc);
  EXPECT_EQ(parsed.v_asc, d.v_asc);
  EXPECT_EQ(parsed.v_dsc, d.v_dsc);
  // The values docs/mechanics.md gives with their sources.
  EXPECT_EQ(d.penalty, 1e8);
  EXPECT_EQ(d.s_max, 3e5);
  EXPECT_EQ(d.muscle.c1, 3.56e4);
  EXPECT_EQ(d.tendon.c1, 3.56e7);
}

TEST(ConfigDefaults, BoneIsTheParsedDefaultBone) {
  Config c = Config::empty();
  const Material parsed = read_bone(c), d;
  EXPECT_EQ(parsed.law, Law::bone);
  EXPECT_EQ(parsed.E, d.E);
  EXPECT_EQ(parsed.nu, d.nu);
  EXPECT_EQ(d.E, 1.5e10);
  EXPECT_EQ(d.nu, 0.3);
  EXPECT_EQ(parsed.penalty, 0.0);  // the bone law has no penalty and no active stress
  EXPECT_EQ(parsed.s_max, 0.0);
}

TEST(ConfigDefaults, NewtonOptionsAreTheParsedDefaults) {
  Config c = Config::empty();
  const NewtonOptions p = read_newton(c), d;
  EXPECT_EQ(p.max_iterations, d.max_iterations);
  EXPECT_EQ(p.residual_rtol, d.residual_rtol);
  EXPECT_EQ(p.residual_atol, d.residual_atol);
  EXPECT_EQ(p.energy_rtol, d.energy_rtol);
  EXPECT_EQ(p.stall_rtol, d.stall_rtol);
  EXPECT_EQ(p.divergence, d.divergence);
  EXPECT_EQ(p.rises_allowed, d.rises_allowed);
  EXPECT_EQ(p.chord_factor, d.chord_factor);
  EXPECT_EQ(p.extrapolate, d.extrapolate);
  EXPECT_EQ(p.predictor_order, d.predictor_order);
  EXPECT_EQ(p.adapt_substeps, d.adapt_substeps);
  EXPECT_EQ(p.max_cutbacks, d.max_cutbacks);
  EXPECT_EQ(p.linear_solver, d.linear_solver);
  EXPECT_EQ(p.pivot_threshold, d.pivot_threshold);
  // The struct's default is the schema's "auto"; parsing resolves it after reading, as the
  // derive step resolves the struct's own.
  EXPECT_EQ(d.factor_precision, FactorPrecision::automatic);
  EXPECT_EQ(p.factor_precision, resolved_factor_precision(d));
  EXPECT_EQ(p.factor_precision, FactorPrecision::single_precision);
  EXPECT_EQ(p.blas_threads, d.blas_threads);
  EXPECT_EQ(p.krylov.reuse, d.krylov.reuse);
  EXPECT_EQ(p.krylov.rtol, d.krylov.rtol);
  EXPECT_EQ(p.krylov.forcing, d.krylov.forcing);
  EXPECT_EQ(p.krylov.tighten, d.krylov.tighten);
  EXPECT_EQ(p.krylov.max_iterations, d.krylov.max_iterations);
  EXPECT_EQ(p.krylov.give_up_from, d.krylov.give_up_from);
  EXPECT_EQ(p.krylov.refactor_iterations, d.krylov.refactor_iterations);
}

TEST(ConfigDefaults, ParallelOptionsAreTheParsedDefaults) {
  Config c = Config::empty();
  const ParallelOptions p = read_parallel(c), d;
  EXPECT_EQ(p.solver, d.solver);
  EXPECT_EQ(p.factor_package, d.factor_package);
  EXPECT_EQ(p.rtol, d.rtol);
  EXPECT_EQ(p.max_iterations, d.max_iterations);
  EXPECT_EQ(p.give_up_from, d.give_up_from);
  EXPECT_EQ(p.give_up_recent, d.give_up_recent);
  EXPECT_EQ(p.split_keep, d.split_keep);
  EXPECT_EQ(p.fallback, d.fallback);
  EXPECT_EQ(p.petsc_options, d.petsc_options);
  EXPECT_EQ(c.effective()["solver"], json("direct"));
}

TEST(ConfigDefaults, ElementAndOutputOptionsAreThePrintedDefaults) {
  const json j = printed_defaults();
  const ElementOptions e;
  EXPECT_EQ(j["config"]["element"]["volumetric"], json(name_of(e.volumetric, kVolumetrics)));
  EXPECT_EQ(j["config"]["element"]["hex_patch"], json(name_of(e.hex_patch, kHexPatches)));
  EXPECT_EQ(j["config"]["element"]["tet_patch_size"], json(e.tet_patch_size));
  EXPECT_EQ(j["config"]["threads"], json(e.threads));
  EXPECT_EQ(j["config"]["output"]["every"], json(OutputOptions{}.every));
  EXPECT_EQ(j["material"]["penalty"], json(Material{}.penalty));
}

// The element's choices are enums read through Config::choice: a name outside the table is refused
// by the reader, naming the key and the names it takes (the config is read before the inputs).
TEST(ConfigDefaults, ElementChoicesAreRefusedByName) {
  mumodel_test::TempDir d{"element-choice"};
  const std::string rest = " --mesh " + d / "none.h5" + " --bc " + d / "none.json" + " -o " + d / "r.h5";
  std::ofstream(d / "patch.json") << R"({"element": {"hex_patch": "3x3x3"}})";
  std::ofstream(d / "volumetric.json") << R"({"element": {"volumetric": "mixed"}})";
  const auto patch =
      mumodel_test::run(mumodel_test::bin("fe-solve") + " --config " + d / "patch.json" + rest);
  EXPECT_EQ(patch.code, 2);
  EXPECT_NE(patch.err.find("key 'element.hex_patch': expected one of \"cell\", \"2x2x2\""), std::string::npos)
      << patch.err;
  const auto vol =
      mumodel_test::run(mumodel_test::bin("fe-solve") + " --config " + d / "volumetric.json" + rest);
  EXPECT_EQ(vol.code, 2);
  EXPECT_NE(vol.err.find("key 'element.volumetric': expected one of \"fbar\", \"standard\""),
            std::string::npos)
      << vol.err;
}

// The hand-over under mpirun reads `parallel` with the reader the run uses: an invalid section
// is left to the run, which names the key.
TEST(ConfigDefaults, PeekParallelReadsTheSectionOrNothing) {
  mumodel_test::TempDir d{"peek-parallel"};
  std::ofstream(d / "none.json") << R"({"newton": {"max_iterations": 3}})";
  std::ofstream(d / "split.json") << R"({"parallel": {"solver": "pressure_split", "fallback": "none"}})";
  std::ofstream(d / "bad.json") << R"({"parallel": {"solver": "gamg"}})";
  std::ofstream(d / "junk.json") << "{";
  ASSERT_TRUE(peek_parallel(d / "none.json").has_value());
  EXPECT_EQ(peek_parallel(d / "none.json")->solver, ParallelSolver::direct);
  const auto split = peek_parallel(d / "split.json");
  ASSERT_TRUE(split.has_value());
  EXPECT_EQ(split->solver, ParallelSolver::pressure_split);
  EXPECT_EQ(split->fallback, FactorPackage::none);
  EXPECT_FALSE(peek_parallel(d / "bad.json").has_value());
  EXPECT_FALSE(peek_parallel(d / "junk.json").has_value());
  EXPECT_FALSE(peek_parallel(d / "missing.json").has_value());
}
