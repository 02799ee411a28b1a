// SPDX-License-Identifier: GPL-3.0-or-later
// docs/own-muscle.md and pipelines/own-muscle: the page shows every command of the study's
// Makefile, and its whole session (every `$ ` command, in order, in a copy of the study) runs and
// prints what the page shows. Then the results are checked against the geometry: fibres run tip
// to tip, every unit has scaffolds, the two attachments hold the muscle with equal and opposite
// forces along its axis, bounded by S_max times the largest cross-section.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "mumodel/artefact.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/mesh.hpp"
#include "mumodel/scaffolds.hpp"
#include "run_tool.hpp"

namespace fs = std::filesystem;
using namespace mumodel;

namespace {

const std::string kPipe = std::string(MUMODEL_SOURCE) + "/pipelines/own-muscle";
const std::string kDoc = std::string(MUMODEL_SOURCE) + "/docs/own-muscle.md";

struct Step {
  std::string command;
  std::vector<std::string> shown;  // output lines the page shows after it
};

std::string squeeze(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == ' ' || c == '\t') {
      if (!o.empty() && o.back() != ' ') o += ' ';
    } else {
      o += c;
    }
  }
  while (!o.empty() && o.back() == ' ') o.pop_back();
  return o;
}

// The `$ ` commands of the page's ```sh blocks (a trailing backslash continues a command on the
// next line) and the output lines shown under each.
std::vector<Step> doc_session() {
  std::ifstream in(kDoc);
  std::vector<Step> steps;
  std::string line;
  bool in_block = false, continued = false;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      in_block = !in_block && line == "```sh";
      continued = false;
      continue;
    }
    if (!in_block) continue;
    if (continued) {
      steps.back().command += " " + line;
    } else if (line.rfind("$ ", 0) == 0) {
      steps.push_back({line.substr(2), {}});
    } else if (!steps.empty() && !squeeze(line).empty()) {
      steps.back().shown.push_back(line);
      continue;
    } else {
      continue;
    }
    continued = !steps.back().command.empty() && steps.back().command.back() == '\\';
    if (continued) steps.back().command.pop_back();
  }
  for (auto& s : steps) s.command = squeeze(s.command);
  return steps;
}

// A shown line matches a printed one when its words are the same, `...` standing for any text,
// and its numbers agree within rtol (CGAL's mesh and the solvers' last digits move with the
// compiler's flags).
bool same_line(const std::string& shown, const std::string& actual, double rtol) {
  static const std::regex token(R"((\.\.\.)|([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?))");
  static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
  const std::string want = squeeze(shown);
  std::string pattern;
  std::vector<double> numbers;
  std::string::const_iterator from = want.begin();
  for (std::sregex_iterator it(want.begin(), want.end(), token), end; it != end; ++it) {
    pattern += std::regex_replace(std::string(from, (*it)[0].first), special, "\\$&");
    if ((*it)[1].matched) {
      pattern += ".*";
    } else {
      pattern += R"(([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?))";
      numbers.push_back(std::stod((*it)[0].str()));
    }
    from = (*it)[0].second;
  }
  pattern += std::regex_replace(std::string(from, want.end()), special, "\\$&");
  std::smatch m;
  const std::string got = squeeze(actual);
  if (!std::regex_match(got, m, std::regex(pattern))) return false;
  for (size_t i = 0; i < numbers.size(); ++i) {
    const double a = numbers[i], b = std::stod(m[i + 1].str());
    if (std::abs(a - b) > rtol * std::max(std::abs(a), std::abs(b)) + 1e-12) return false;
  }
  return true;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::stringstream ss(text);
  std::string l;
  while (std::getline(ss, l)) v.push_back(l);
  return v;
}

std::vector<std::vector<double>> read_csv(const std::string& path, std::vector<std::string>* header) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (first) {
      if (header) *header = cells;
      first = false;
      continue;
    }
    std::vector<double> r;
    for (const auto& c : cells) r.push_back(std::stod(c));
    rows.push_back(r);
  }
  return rows;
}

int column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

}  // namespace

TEST(OwnMuscle, PageShowsEveryCommandOfTheMakefile) {
  const auto steps = doc_session();
  ASSERT_GT(steps.size(), 10u) << kDoc;
  std::set<std::string> shown;
  for (const auto& s : steps) shown.insert(s.command);
  // The Makefile's commands for a fresh out/ with the tools on PATH (BIN stripped).
  const auto r =
      mumodel_test::run("make -n -B --no-print-directory -C " + kPipe + " BIN=/mumodel-bin OUT=out all bone");
  ASSERT_EQ(r.code, 0) << r.err;
  std::string text = std::regex_replace(r.out, std::regex("\\\\\n"), " ");
  int n = 0;
  for (const auto& l : lines_of(text)) {
    const std::string c = squeeze(std::regex_replace(l, std::regex("/mumodel-bin/"), ""));
    if (c.empty() || c.rfind("echo ", 0) == 0) continue;
    ++n;
    EXPECT_TRUE(shown.count(c)) << "the Makefile runs a command the page does not show:\n  " << c;
  }
  EXPECT_GE(n, 12);
}

TEST(OwnMuscle, PageSessionRunsAndTheMuscleIsSane) {
  MUMODEL_NEEDS(!mumodel_test::run("command -v gmsh").out.empty(), "gmsh is not installed (make deps)");
  mumodel_test::TempDir dir("own-muscle");
  const fs::path work = dir.path / "my-muscle";
  fs::copy(kPipe, work, fs::copy_options::recursive);
  fs::remove_all(work / "out");
  // Sanitizer-sized: config/small/ (coarser mesh, shorter activity) in place of config/, the
  // same commands; the page's numbers are then of the other case, so only its words must match.
  if (mumodel_test::kSanitized)
    for (const auto& f : fs::directory_iterator(work / "config" / "small"))
      fs::copy_file(f.path(), work / "config" / f.path().filename(), fs::copy_options::overwrite_existing);
  const double rtol = mumodel_test::kSanitized ? HUGE_VAL : 0.05;
  const std::string env = "cd " + work.string() + " && PATH=" + MUMODEL_BIN + ":$PATH && export PATH && ";
  for (const auto& s : doc_session()) {
    // Braces: run() redirects the whole command line, not only its last command.
    const auto r = mumodel_test::run(env + "{ " + s.command + "; }");
    ASSERT_EQ(r.code, 0) << "$ " << s.command << "\n" << r.out << r.err;
    const auto actual = lines_of(r.out + r.err);
    size_t at = 0;  // shown lines appear in this order
    for (const auto& want : s.shown) {
      while (at < actual.size() && !same_line(want, actual[at], rtol)) ++at;
      EXPECT_LT(at, actual.size()) << "$ " << s.command << "\nshown:  " << want << "\nprinted:\n"
                                   << r.out << r.err;
      if (at == actual.size()) break;
      ++at;
    }
  }
  const fs::path out = work / "out";

  // Fibres: a0 runs along the spindle (z). The surface's slope at the cut (|dr/dz| = a^2 z / (c^2 r)
  // = 0.45 at z = 35 mm) bends it by up to 25 degrees there, and within the boxes' 0.5 mm band of
  // the side it turns towards the set's normal, so: |a0_z| > 0.9 (26 degrees) at every node
  // farther than 1.5 mm from both faces.
  const Mesh m = read_mesh((out / "mesh.h5").string());
  ASSERT_EQ(m.fibre_location, FieldLocation::node);
  for (std::int64_t n = 0; n < m.n_nodes(); ++n)
    if (std::abs(m.nodes(n, 2)) < 0.0335) {
      EXPECT_GT(std::abs(m.fibre_direction(n, 2)), 0.9) << "node " << n;
    }
  const json derived =
      ArtefactReader((out / "mesh.h5").string(), "mumodel.mesh", 1).parameters().at("derived");
  EXPECT_GT(derived.at("cells_from_neighbours").get<int>(), 0)
      << "set boxes 0.5 mm deep leave cells without micro points";

  // Scaffolds: a 1 mm lattice over the 10 mm radius mid-section, pi 10^2 = 314 seeds (the faceted
  // section is slightly smaller). Each should run from one flat end (z = -35 mm) to the other:
  // every one seeded more than 0.5 mm inside the surface ends within 1 mm of both faces, and so
  // do 95 % of all (seeds within 0.2 mm of the surface may leave through the side).
  const Scaffolds sc = read_scaffolds((out / "scaffolds.h5").string());
  EXPECT_NEAR(static_cast<double>(sc.size()), 314.0, 10.0);
  int tip_to_tip = 0;
  for (std::int64_t k = 0; k < sc.size(); ++k) {
    const double z0 = sc.points(sc.offsets[k], 2), z1 = sc.points(sc.offsets[k + 1] - 1, 2);
    const bool spans = std::abs(std::min(z0, z1) + 0.035) < 1e-3 && std::abs(std::max(z0, z1) - 0.035) < 1e-3;
    tip_to_tip += spans;
    if (std::hypot(sc.seeds(k, 0), sc.seeds(k, 1)) < 0.0095) {
      EXPECT_TRUE(spans) << "scaffold " << k << " ends at z = " << z0 << ", " << z1 << " m";
    }
  }
  EXPECT_GE(tip_to_tip, 0.95 * static_cast<double>(sc.size()));

  // Every unit of the config has scaffolds, every scaffold a unit.
  const Innervation inn = read_innervation((out / "innervation.h5").string());
  std::ifstream icfg(work / "config" / "innervate.json");
  EXPECT_EQ(inn.n_units, json::parse(icfg).at("n_units").get<int>());
  for (auto r : inn.ratio) EXPECT_GE(r, 1);
  for (auto u : inn.unit) EXPECT_GE(u, 0);

  // Forces: both attachments fixed, no load but the muscle's own, so the two reactions balance
  // (equilibrium); the muscle pulls its ends together, so the insertion's support pushes +z.
  // Active nominal stress is at most S_max (alpha <= 1, f_l <= 1), so the axial force through
  // the widest section (radius 10 mm) is at most S_max pi r^2 = 3e5 * pi * 1e-4 = 94 N.
  std::vector<std::string> h;
  const auto rows = read_csv((out / "result.forces.csv").string(), &h);
  ASSERT_GT(rows.size(), 10u);
  const int fz = column(h, "insertion_fz_N");
  double peak = 0;
  for (const auto& r : rows) {
    for (const char* c : {"fx_N", "fy_N", "fz_N"})
      EXPECT_NEAR(r[column(h, std::string("insertion_") + c)], -r[column(h, std::string("origin_") + c)],
                  1e-6 * std::abs(r[fz]) + 1e-9);
    EXPECT_LE(std::hypot(r[column(h, "insertion_fx_N")], r[column(h, "insertion_fy_N")]),
              0.05 * std::abs(r[fz]) + 1e-9);
    peak = std::max(peak, r[fz]);
  }
  EXPECT_GT(peak, 1.0);
  EXPECT_LT(peak, 3e5 * M_PI * 1e-4);
  for (const char* f : {"force.png", "territory.png", "activity.png", "result.pvd", "force.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;

  // The muscle on its bone: the origin and the bone's support are the only supports, so their
  // reactions balance (global equilibrium) to the solver's tolerance, 1e-8 of their size (the
  // largest force of the run: Newton's residual tolerance is one for the whole run, so the early,
  // small forces balance to the same absolute error); the muscle pulls the bone towards the
  // origin, so the support pushes +z, bounded as above.
  std::vector<std::string> hb;
  const auto bone_rows = read_csv((out / "bone" / "result.forces.csv").string(), &hb);
  ASSERT_GT(bone_rows.size(), 3u);
  double bone_peak = 0;
  for (const auto& r : bone_rows)
    bone_peak = std::max(bone_peak, std::hypot(r[column(hb, "support_fx_N")], r[column(hb, "support_fy_N")],
                                               r[column(hb, "support_fz_N")]));
  double worst = 0;
  for (const auto& r : bone_rows) {
    for (const char* c : {"fx_N", "fy_N", "fz_N"}) {
      const double sum =
          r[column(hb, std::string("support_") + c)] + r[column(hb, std::string("origin_") + c)];
      EXPECT_LE(std::abs(sum), 1e-8 * bone_peak) << "t = " << r[0] << " s, " << c;
      worst = std::max(worst, std::abs(sum));
    }
    EXPECT_GE(r[column(hb, "support_fz_N")], -1e-8 * bone_peak) << "t = " << r[0] << " s";
  }
  std::printf("muscle on bone: support + origin reactions at most %.2e N (%.2e of the largest, %.4g N)\n",
              worst, worst / bone_peak, bone_peak);
  EXPECT_GT(bone_peak, 1.0);
  EXPECT_LT(bone_peak, 3e5 * M_PI * 1e-4);
  // The bone (E 15 GPa) is about 1e5 times stiffer than the muscle (shear modulus of order 1e5
  // Pa), so under the same force it strains about 1e5 times less: its largest displacement is
  // 1e-6 to 1e-3 of the muscle's.
  const Mesh bm = read_mesh((out / "bone" / "mesh.h5").string());
  ArtefactReader res((out / "bone" / "result.h5").string(), "mumodel.result",
                     1);  // fe-solve's result (docs/artefacts.md)
  const auto shape = res.shape("snapshots/displacement");
  ASSERT_EQ(shape.size(), 3u);
  const auto u = res.doubles("snapshots/displacement");
  const size_t last = (shape[0] - 1) * shape[1] * 3;
  std::vector<char> in_muscle(bm.n_nodes(), 0), in_bone(bm.n_nodes(), 0);
  for (const auto& [set, flag] : {std::pair{"muscle", &in_muscle}, std::pair{"bone", &in_bone}})
    for (auto c : bm.cell_sets.at(set))
      for (int k = 0; k < bm.cells.cols(); ++k) (*flag)[bm.cells(c, k)] = 1;
  double u_muscle = 0, u_bone = 0;
  for (std::int64_t n = 0; n < bm.n_nodes(); ++n) {
    const double un = std::hypot(u[last + 3 * n], u[last + 3 * n + 1], u[last + 3 * n + 2]);
    if (in_muscle[n]) u_muscle = std::max(u_muscle, un);
    if (in_bone[n]) u_bone = std::max(u_bone, un);
  }
  std::printf(
      "muscle on bone: reaction %.4g N, largest displacement muscle %.3e m, bone %.3e m (ratio %.2e)\n",
      bone_peak, u_muscle, u_bone, u_bone / u_muscle);
  EXPECT_GT(u_muscle, 1e-5);
  EXPECT_LT(u_bone, 1e-3 * u_muscle);
  EXPECT_GT(u_bone, 1e-6 * u_muscle);
}
