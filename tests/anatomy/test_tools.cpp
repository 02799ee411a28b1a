// SPDX-License-Identifier: GPL-3.0-or-later
// The real executables (innervate, homogenise, metrics territory / mesh-error) on tiny inputs:
// success, bad input (exit 2, one line naming the file and the problem, no output file),
// determinism (--seed -> byte-identical artefacts) and artefact round trips.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fixtures.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/kappa.hpp"
#include "mumodel/mesh.hpp"
#include "mumodel/scaffolds.hpp"
#include "run_tool.hpp"

using namespace mumodel;
using mumodel_test::bin;
using mumodel_test::exists;
using mumodel_test::run;
using mumodel_test::TempDir;

namespace {

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// A 2 mm square cross-section: 20 x 20 fibres (100 um) and a 5 x 5 quad4 mesh.
struct Inputs {
  TempDir dir{"anatomy-tools"};
  std::string sc = dir / "scaffolds.h5", mesh = dir / "mesh.h5", cfg = dir / "innervate.json";
  Inputs() {
    write_scaffolds(sc, anatomy_test::lattice(20, 20, 1e-4), Provenance::current());
    Mesh m = anatomy_test::quad_grid(5, 5, 2e-3, 2e-3);
    write_mesh(mesh, m, Provenance::current());
    write_text(cfg, R"({"n_units": 5, "ir_1": 1, "r_ir": 4, "R": 5e-4, "D": 5e-4, "delta_R": 5e-4, "delta_D": 5e-4})");
  }
  std::string innervate(const std::string& out, const std::string& extra = "") const {
    return bin("innervate") + " " + sc + " -c " + cfg + " -q -o " + out + " " + extra;
  }
};

void expect_input_error(const mumodel_test::RunResult& r, const std::string& out, const std::string& names) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << "message should name '" << names << "': " << r.err;
  EXPECT_FALSE(exists(out)) << out;
  EXPECT_TRUE(mumodel_test::temporaries_of(out).empty());
}

}  // namespace

TEST(Tools, HelpAndDefaults) {
  for (const char* t : {"innervate", "homogenise"}) {
    auto r = run(bin(t) + " --help");
    EXPECT_EQ(r.code, 0) << t;
    EXPECT_NE(r.out.find("SI"), std::string::npos);
    r = run(bin(t) + " --print-defaults");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NO_THROW(json::parse(r.out)) << r.out;
  }
  auto r = run(bin("innervate") + " --print-defaults");
  const json d = json::parse(r.out);
  EXPECT_EQ(d.at("n_units"), 50);
  EXPECT_EQ(d.at("anchor"), "centre");
  EXPECT_EQ(run(bin("metrics") + " territory --help").code, 0);
  EXPECT_EQ(run(bin("metrics") + " mesh-error --print-defaults").code, 0);
}

TEST(Tools, PipelineRoundTripsAndInvariants) {
  Inputs in;
  const std::string inn = in.dir / "inn.h5", kappa = in.dir / "kappa.h5";
  auto r = run(in.innervate(inn, "--seed 4"));
  ASSERT_EQ(r.code, 0) << r.err;
  const Innervation v = read_innervation(inn);
  ASSERT_EQ(v.unit.size(), 400u);
  // Eq. 9 with IR_1 = 1, r = 4, N = 5: IR_tot = sum 4^(i/5); targets ceil(400 4^(i/5) / IR_tot).
  double tot = 0;
  for (int i = 1; i <= 5; ++i) tot += std::pow(4.0, i / 5.0);
  std::int64_t sum = 0;
  for (int i = 1; i <= 5; ++i) {
    EXPECT_EQ(v.ratio_target[i - 1], static_cast<std::int64_t>(std::ceil(400 * std::pow(4.0, i / 5.0) / tot)));
    sum += v.ratio[i - 1];
  }
  EXPECT_EQ(sum, 400);
  r = run(bin("homogenise") + " " + in.mesh + " " + in.sc + " " + inn + " -q -o " + kappa);
  ASSERT_EQ(r.code, 0) << r.err;
  const Kappa k = read_kappa(kappa);
  EXPECT_EQ(k.rule, fe_quadrature_name());
  EXPECT_EQ(k.size(), 25 * k.points_per_cell);
  std::int64_t votes = 0;
  for (std::int64_t e = 0; e < k.size(); ++e) {
    double s = 0;
    for (auto j = k.offsets[e]; j < k.offsets[e + 1]; ++j) s += k.fraction[j];
    if (k.count[e] > 0) {
      EXPECT_NEAR(s, 1.0, 1e-12);
    }
    votes += k.count[e];
  }
  EXPECT_EQ(votes, 400);
  // The parameters record the effective config, including the solved Eq. 9 values.
  const json p = ArtefactReader(inn, kInnervationFormat, kInnervationVersion).parameters();
  EXPECT_NEAR(p.at("derived").at("ir_tot").get<double>(), tot, 1e-9);

  // metrics on the same artefacts.
  const std::string tj = in.dir / "t.json", units = in.dir / "units.csv";
  r = run(bin("metrics") + " territory " + in.sc + " " + inn + " --active 1,2 -q -o " + tj + " --units-csv " + units);
  ASSERT_EQ(r.code, 0) << r.err;
  const json t = json::parse(mumodel_test::slurp(tj));
  EXPECT_EQ(t.at("d_c").at("active_units"), 2);
  EXPECT_GT(t.at("muni").at("mean").get<double>(), 0);
  const std::string ej = in.dir / "e.json";
  r = run(bin("metrics") + " mesh-error " + kappa + " " + kappa + " --alpha 1,1,0,0,0 -q -o " + ej);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(mumodel_test::slurp(ej)).at("mean_error").get<double>(), 0.0);
}

TEST(Tools, SameSeedSameBytes) {
  Inputs in;
  const std::string a = in.dir / "a.h5", b = in.dir / "b.h5", out = in.dir / "inn.h5";
  ASSERT_EQ(run(in.innervate(out, "--seed 9")).code, 0);
  std::filesystem::rename(out, a);
  ASSERT_EQ(run(in.innervate(out, "--seed 9")).code, 0);
  std::filesystem::rename(out, b);
  EXPECT_EQ(run("cmp -s " + a + " " + b).code, 0) << "same seed, different bytes";
  ASSERT_EQ(run(in.innervate(out, "--seed 10")).code, 0);
  EXPECT_NE(read_innervation(out).unit, read_innervation(a).unit);
  const std::string k = in.dir / "k.h5", k1 = in.dir / "k1.h5";
  const std::string hom = bin("homogenise") + " " + in.mesh + " " + in.sc + " " + a + " -q -o " + k;
  ASSERT_EQ(run(hom).code, 0);
  std::filesystem::rename(k, k1);
  ASSERT_EQ(run(hom).code, 0);
  EXPECT_EQ(run("cmp -s " + k + " " + k1).code, 0);
}

TEST(Tools, BadConfigs) {
  Inputs in;
  const std::string out = in.dir / "inn.h5", cfg = in.dir / "bad.json";
  write_text(cfg, R"({"n_units": 5, "R": )");
  expect_input_error(run(bin("innervate") + " " + in.sc + " -c " + cfg + " -o " + out), out, "bad.json");
  write_text(cfg, R"({"R": -0.001})");
  expect_input_error(run(bin("innervate") + " " + in.sc + " -c " + cfg + " -o " + out), out, "'R'");
  write_text(cfg, R"({"n_units": 500})");  // 400 scaffolds
  expect_input_error(run(bin("innervate") + " " + in.sc + " -c " + cfg + " -o " + out), out, "scaffolds.h5");
  write_text(cfg, R"({"ir_1": 5})");
  expect_input_error(run(bin("innervate") + " " + in.sc + " -c " + cfg + " -o " + out), out, "exactly two");
  write_text(cfg, R"({"W": [1, 2, 0, 2, 1, 0, 0, 0, 1]})");  // symmetric, not positive definite
  expect_input_error(run(bin("innervate") + " " + in.sc + " -c " + cfg + " -o " + out), out, "'W'");
  write_text(cfg, R"({"anchor": "middle"})");
  expect_input_error(run(bin("innervate") + " " + in.sc + " -c " + cfg + " -o " + out), out, "'anchor'");
  write_text(cfg, R"({"unknown_key": 1})");
  expect_input_error(run(bin("innervate") + " " + in.sc + " -c " + cfg + " -o " + out), out, "unknown_key");
}

TEST(Tools, BadArtefacts) {
  Inputs in;
  const std::string out = in.dir / "inn.h5";
  // Truncated HDF5.
  const std::string trunc = in.dir / "trunc.h5";
  std::filesystem::copy_file(in.sc, trunc);
  std::filesystem::resize_file(trunc, std::filesystem::file_size(trunc) / 2);
  expect_input_error(run(in.innervate(out).replace(in.innervate(out).find(in.sc), in.sc.size(), trunc)), out, "trunc.h5");
  // Not HDF5 at all.
  const std::string text = in.dir / "text.h5";
  write_text(text, "hello\n");
  expect_input_error(run(bin("innervate") + " " + text + " -o " + out), out, "text.h5");
  // The wrong kind of artefact (a mesh given as scaffolds).
  expect_input_error(run(bin("innervate") + " " + in.mesh + " -o " + out), out, "mumodel.scaffolds");
  // NaN seed coordinates.
  Scaffolds sc = anatomy_test::lattice(4, 4, 1e-4);
  sc.seeds(3, 1) = std::nan("");
  sc.points = sc.seeds;
  const std::string nan_sc = in.dir / "nan.h5";
  {
    ArtefactWriter w(nan_sc, kScaffoldsFormat, kScaffoldsVersion, Provenance::current());
    w.write("seeds", sc.seeds.data(), {16, 3}, "m");
    w.write("points", sc.points.data(), {16, 3}, "m");
    w.write("offsets", sc.offsets, {17});
    w.write("seed_index", sc.seed_index, {16});
    w.attribute("/", "dim", std::int64_t{2});
    w.commit();
  }
  expect_input_error(run(bin("innervate") + " " + nan_sc + " -o " + out), out, "nan.h5");
  // Missing dataset and wrong shape.
  const std::string missing = in.dir / "missing.h5", shape = in.dir / "shape.h5";
  {
    ArtefactWriter w(missing, kScaffoldsFormat, kScaffoldsVersion, Provenance::current());
    w.write("offsets", sc.offsets, {17});
    w.attribute("/", "dim", std::int64_t{2});
    w.commit();
    ArtefactWriter s2(shape, kScaffoldsFormat, kScaffoldsVersion, Provenance::current());
    std::vector<double> flat(32, 0.0);
    s2.write("seeds", flat, {16, 2}, "m");
    s2.write("points", flat, {16, 2}, "m");
    s2.write("offsets", sc.offsets, {17});
    s2.write("seed_index", sc.seed_index, {16});
    s2.attribute("/", "dim", std::int64_t{2});
    s2.commit();
  }
  expect_input_error(run(bin("innervate") + " " + missing + " -o " + out), out, "missing.h5");
  expect_input_error(run(bin("innervate") + " " + shape + " -o " + out), out, "shape.h5");

  // homogenise: an innervation of other scaffolds.
  const std::string inn = in.dir / "inn-ok.h5", kappa = in.dir / "kappa.h5", other = in.dir / "other.h5";
  ASSERT_EQ(run(in.innervate(inn)).code, 0);
  write_scaffolds(other, anatomy_test::lattice(5, 5, 1e-4), Provenance::current());
  expect_input_error(run(bin("homogenise") + " " + in.mesh + " " + other + " " + inn + " -o " + kappa), kappa,
                     "inn-ok.h5");
  // metrics: bad unit numbers and a too short activity vector.
  const std::string tj = in.dir / "t.json";
  expect_input_error(run(bin("metrics") + " territory " + in.sc + " " + inn + " --active 0,9 -o " + tj), tj, "--active");
  ASSERT_EQ(run(bin("homogenise") + " " + in.mesh + " " + in.sc + " " + inn + " -q -o " + kappa).code, 0);
  expect_input_error(run(bin("metrics") + " mesh-error " + kappa + " " + kappa + " --alpha 1,1 -o " + tj), tj, "kappa.h5");
}

// mesh box -> fibre-track -> innervate -> homogenise -> metrics, through the real executables.
TEST(Tools, IntegrationFromMeshToMetrics) {
  MUMODEL_NEEDS(exists(bin("mesh")) && exists(bin("fibre-track")), "mesh / fibre-track not built");
  TempDir d("anatomy-integration");
  const std::string box = d / "box.h5", sc = d / "sc.h5", inn = d / "inn.h5", kappa = d / "kappa.h5";
  auto r = run(bin("mesh") + " box --cell-type hex8 --cells 8 2 2 --size 0.04 0.01 0.01 -q -o " + box);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run(bin("fibre-track") + " " + box + " --spacing 0.002 -q -o " + sc);
  ASSERT_EQ(r.code, 0) << r.err;
  const Scaffolds s = read_scaffolds(sc);
  ASSERT_GT(s.size(), 4);
  const std::string cfg = d / "inn.json";
  write_text(cfg, R"({"n_units": 4, "ir_1": 1, "r_ir": 3, "R": 0.004, "D": 0.004, "delta_R": 0.002, "delta_D": 0.002})");
  r = run(bin("innervate") + " " + sc + " -c " + cfg + " -q -o " + inn);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run(bin("homogenise") + " " + box + " " + sc + " " + inn + " -q -o " + kappa);
  ASSERT_EQ(r.code, 0) << r.err;
  const Kappa k = read_kappa(kappa);
  std::int64_t votes = 0;
  for (auto c : k.count) votes += c;
  EXPECT_EQ(votes, s.points.rows());  // every micro point of every (innervated) scaffold voted
  ASSERT_FALSE(k.arc_distance.empty());
  // Fibres run along x over 40 mm from seeds in the middle: arc distances up to ~20 mm.
  EXPECT_LE(*std::max_element(k.arc_distance.begin(), k.arc_distance.end()), 0.0205);
  const std::string tj = d / "t.json";
  r = run(bin("metrics") + " territory " + sc + " " + inn + " -q -o " + tj);
  ASSERT_EQ(r.code, 0) << r.err;
  const json t = json::parse(mumodel_test::slurp(tj));
  EXPECT_NEAR(t.at("cross_section").at("normal")[0].get<double>(), 1.0, 1e-9);  // seeds on x = const
}
