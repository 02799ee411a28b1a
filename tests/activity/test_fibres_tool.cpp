// SPDX-License-Identifier: GPL-3.0-or-later
// `mu-activity fibres` end to end on a small musculotendon bar: the point activation it writes is
// read by fe-solve (--activation), is the same with 1 or 2 threads, and is refused for another
// mesh; instantaneous stimulation maps the single-cell activation of the pool (mu-activity) onto
// the quadrature points as homogenise's kappa does (Eq. 7).
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "mumodel/kappa.hpp"
#include "mumodel/point_activation.hpp"
#include "run_tool.hpp"

using mumodel::json;
using mumodel_test::bin;
using mumodel_test::run;

namespace {
struct Bar {
  mumodel_test::TempDir dir{"fibres-tool"};
  std::string mesh, scaffolds, innervation, config, bc;
  json protocol;
  explicit Bar(const std::vector<int>& ratios = {1, 3}) {
    mesh = dir / "mesh.h5";
    scaffolds = dir / "scaffolds.h5";
    innervation = dir / "innervation.h5";
    const auto mcfg = activity_test::write_json(dir, "mesh.json",
                                                {{"cell_type", "hex8"},
                                                 {"size", {0.06, 0.02, 0.02}},
                                                 {"cells", {6, 2, 2}},
                                                 {"fibre_direction", {1, 0, 0}}});
    const auto fcfg = activity_test::write_json(
        dir, "fibre.json",
        {{"seeding", "lattice"}, {"spacing", 0.01}, {"lattice_offset", 0.5}, {"step", 0.002}});
    const auto icfg = activity_test::write_json(
        dir, "inn.json", {{"ratios", ratios}, {"R", 0.01}, {"D", 0.01}, {"anchor", "centre"}});
    for (const std::string& c :
         {bin("mesh") + " box -q --config " + mcfg + " -o " + mesh,
          bin("fibre-track") + " " + mesh + " -q --config " + fcfg + " -o " + scaffolds,
          bin("innervate") + " " + scaffolds + " -q --config " + icfg + " -o " + innervation}) {
      const auto r = run(c);
      EXPECT_EQ(r.code, 0) << c << "\n" << r.err;
    }
    protocol = {{"kind", "fixed-rates"},
                {"rates", std::vector<double>(ratios.size(), 50.0)},
                {"offset_step", 0.002},
                {"duration", 0.03}};
    config = activity_test::write_json(
        dir, "act.json",
        {{"protocol", protocol}, {"output", {{"time_step", 0.002}}}, {"fibres", {{"dx", 5e-4}}}});
    bc = activity_test::write_json(dir, "bc.json",
                                   {{"fixed",
                                     {{{"set", "xmin"}, {"components", {"x", "y", "z"}}},
                                      {{"set", "xmax"}, {"components", {"x", "y", "z"}}}}},
                                    {"reactions", {{{"set", "xmax"}, {"point", {0.06, 0.01, 0.01}}}}}});
  }
  mumodel_test::RunResult fibres(const std::string& out, const std::string& extra = "",
                                 std::string cfg = "") const {
    return run(activity_test::tool() + " fibres -q --mesh " + mesh + " --scaffolds " + scaffolds +
               " --innervation " + innervation + " --config " + (cfg.empty() ? config : cfg) + " -o " + out +
               " " + extra);
  }
};
}  // namespace

TEST(FibresTool, WritesAnActivationThatFeSolveReads) {
  Bar b;
  const std::string out = b.dir / "activation.h5", one = b.dir / "one.h5";
  auto r = b.fibres(out, "--stimulation central");
  ASSERT_EQ(r.code, 0) << r.err;
  r = b.fibres(one, "--stimulation central",
               activity_test::write_json(b.dir, "t1.json",
                                         {{"fibres", {{"dx", 5e-4}, {"threads", 1}}},
                                          {"protocol", b.protocol},
                                          {"output", {{"time_step", 0.002}}}}));
  ASSERT_EQ(r.code, 0) << r.err;
  const mumodel::PointActivation a = mumodel::read_point_activation(out),
                                 a1 = mumodel::read_point_activation(one);
  EXPECT_EQ(a.stimulation, "central");
  EXPECT_EQ(a.n_points(), 6 * 2 * 2 * 8);
  EXPECT_EQ(a.alpha, a1.alpha);  // the threads do not change the result
  double peak = 0;
  for (double v : a.alpha) peak = std::max(peak, v);
  EXPECT_GT(peak, 0.01);
  const std::string res = b.dir / "result.h5";
  const auto fe = activity_test::write_json(b.dir, "fe.json", {{"output", {{"every", 100}, {"vtk", false}}}});
  r = run(bin("fe-solve") + " -q --mesh " + b.mesh + " --activation " + out + " --bc " + b.bc + " --config " +
          fe + " -o " + res);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(mumodel_test::exists(res));
  // Given beside kappa and activity, or for another mesh: refused.
  r = run(bin("fe-solve") + " -q --mesh " + b.mesh + " --activation " + out + " --kappa " + out + " --bc " +
          b.bc + " -o " + (b.dir / "no.h5"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  const std::string other = b.dir / "other.h5";
  const auto ocfg = activity_test::write_json(b.dir, "other.json",
                                              {{"cell_type", "hex8"},
                                               {"size", {0.06, 0.02, 0.02}},
                                               {"cells", {3, 2, 2}},
                                               {"fibre_direction", {1, 0, 0}}});
  ASSERT_EQ(run(bin("mesh") + " box -q --config " + ocfg + " -o " + other).code, 0);
  r = run(bin("fe-solve") + " -q --mesh " + other + " --activation " + out + " --bc " + b.bc + " -o " +
          (b.dir / "no.h5"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("another mesh"), std::string::npos) << r.err;
  EXPECT_FALSE(mumodel_test::exists(b.dir / "no.h5"));
}

TEST(FibresTool, InstantaneousVotesThePoolActivationAsKappaDoes) {
  // Every node of an instantaneously stimulated fibre follows the single-cell model of its unit,
  // and the fibres vote at their scaffold points as homogenise does: alpha_m at every point is
  // sum_i kappa_i alpha_i of the pool run and homogenise's kappa (Eq. 7), to the cell model's
  // solver tolerance, and every point has kappa's number of voters.
  Bar b({1, 3});
  const std::string out = b.dir / "inst.h5", pool = b.dir / "activity.h5", kappa = b.dir / "kappa.h5";
  auto r = b.fibres(out, "--stimulation instantaneous");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto pool_cfg = activity_test::write_json(
      b.dir, "pool.json", {{"protocol", b.protocol}, {"output", {{"time_step", 0.002}}}});
  r = activity_test::run_config(pool_cfg, pool, "--innervation " + b.innervation);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto hcfg = activity_test::write_json(b.dir, "hom.json", {{"fill_empty", true}});
  r = run(bin("homogenise") + " -q " + b.mesh + " " + b.scaffolds + " " + b.innervation + " --config " +
          hcfg + " -o " + kappa);
  ASSERT_EQ(r.code, 0) << r.err;
  const mumodel::PointActivation a = mumodel::read_point_activation(out);
  const mumodel::Activity act = mumodel::read_activity(pool);
  const mumodel::Kappa k = mumodel::read_kappa(kappa);
  ASSERT_EQ(a.time, act.time);
  const auto np = static_cast<size_t>(a.n_points());
  ASSERT_EQ(k.size(), a.n_points());
  EXPECT_EQ(a.count, k.count);
  std::vector<double> peak(2, 0.0);
  for (size_t t = 0; t < a.time.size(); ++t) {
    for (int i = 0; i < 2; ++i) peak[i] = std::max(peak[i], act.alpha(static_cast<Eigen::Index>(t), i));
    for (size_t e = 0; e < np; ++e) {
      double expected = 0.0;
      for (std::int64_t j = k.offsets[e]; j < k.offsets[e + 1]; ++j)
        expected += k.fraction[j] * act.alpha(static_cast<Eigen::Index>(t), k.unit[j]);
      EXPECT_NEAR(a.alpha[t * np + e], expected, 1e-5) << "time " << a.time[t] << ", point " << e;
    }
  }
  EXPECT_GT(peak[0], 0.05);
  EXPECT_GT(peak[1], 0.05);
}

TEST(FibresTool, OneFibrePerUnitOfAlikeFibresGivesTheAllFibreActivation) {
  // The bar's fibres are straight, equally long and seeded at its middle: a copy along the arc
  // from the innervation zone is the fibre's own solution, so per_unit 1 changes only rounding.
  Bar b;
  const std::string all = b.dir / "all.h5", one = b.dir / "one.h5";
  ASSERT_EQ(b.fibres(all).code, 0);
  const auto cfg = activity_test::write_json(b.dir, "one.json",
                                             {{"protocol", b.protocol},
                                              {"output", {{"time_step", 0.002}}},
                                              {"fibres", {{"dx", 5e-4}, {"per_unit", 1}}}});
  const auto r = run(activity_test::tool() + " fibres --mesh " + b.mesh + " --scaffolds " + b.scaffolds +
                     " --innervation " + b.innervation + " --config " + cfg + " -o " + one);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("4 fibres (central, 2 simulated)"), std::string::npos) << r.err;
  const auto a = mumodel::read_point_activation(all), o = mumodel::read_point_activation(one);
  ASSERT_EQ(a.alpha.size(), o.alpha.size());
  double peak = 0;
  for (size_t i = 0; i < a.alpha.size(); ++i) {
    EXPECT_NEAR(o.alpha[i], a.alpha[i], 1e-12) << i;
    peak = std::max(peak, a.alpha[i]);
  }
  EXPECT_GT(peak, 0.01);
}

TEST(FibresTool, OnePartOverTheWholeMeshIsTheSingleMuscleRun) {
  // --part with no cell set is the whole mesh: the same voting, so the same activation as
  // --scaffolds/--innervation (fixed rates: the pool's sizes, here the config's, do not enter).
  Bar b;
  const std::string single = b.dir / "single.h5", part = b.dir / "part.h5";
  const auto cfg = activity_test::write_json(b.dir, "two.json",
                                             {{"protocol", b.protocol},
                                              {"pool", {{"units", 2}}},
                                              {"output", {{"time_step", 0.002}}},
                                              {"fibres", {{"dx", 5e-4}}}});
  ASSERT_EQ(b.fibres(single, "", cfg).code, 0);
  const auto r = run(activity_test::tool() + " fibres -q --mesh " + b.mesh + " --part '' " + b.scaffolds +
                     " " + b.innervation + " --config " + cfg + " -o " + part);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto a = mumodel::read_point_activation(single), p = mumodel::read_point_activation(part);
  EXPECT_EQ(a.alpha, p.alpha);
  EXPECT_EQ(a.count, p.count);
}
