// SPDX-License-Identifier: GPL-3.0-or-later
// mesh masseter: block volumes, cross-section, a0 along the lines of action, aponeurosis
// layers, mirrored right side, separating-axis overlap test and the tool's bad-input paths.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "masseter_laplace.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/geometry/cell_geometry.hpp"
#include "mumodel/geometry/fibre_track.hpp"
#include "mumodel/geometry/point_locator.hpp"
#include "mumodel/geometry/surface_mesh.hpp"
#include "mumodel/masseter/geometry.hpp"
#include "run_tool.hpp"

using namespace mumodel;
using namespace mumodel::masseter;
using namespace mumodel::geometry;

namespace {

MasseterSpec default_spec(const std::string& side = "left") {
  Config cfg = Config::empty();
  return masseter_spec_from_config(cfg, side);
}

// The dynjaw-line variant: untwisted boxes along the lines, a0 along the blocks.
MasseterSpec lines_spec(json extra = json::object()) {
  extra["architecture"] = "dynjaw_lines";
  extra["fibres"] = "blocks";
  Config cfg(extra, "test");
  return masseter_spec_from_config(cfg);
}

// Occlusal plane from the dynjaw landmarks, independently of the config default: the lower
// incisor marker (0.0194, -46.9584, 41.7642) mm and the bite points (+-24.8, -20.4, 47.0) mm.
double landmark_occlusal_slope_deg() {
  return std::atan2(47.0 - 41.7642, -20.4 + 46.9584) * 180.0 / M_PI;
}

// Sagittal angle of a direction to that plane: 0 anterior (-y), 90 cranial, 180 posterior.
double angle_to_occlusal(const Vec3& a) { return std::atan2(a[2], -a[1]) * 180.0 / M_PI + landmark_occlusal_slope_deg(); }

HeadBlock box(Vec3 centre, double angle_z) {
  const Mat3 R = Eigen::AngleAxisd(angle_z, Vec3::UnitZ()).toRotationMatrix();
  HeadBlock b;
  b.centre = centre;
  b.across = R.col(0);
  b.lateral = R.col(1);
  b.axis = R.col(2);
  b.length = b.width = b.thickness = 1.0;
  return b;
}

}  // namespace

TEST(MasseterGeometry, DefaultCrossSectionIsThePapers626mm2) {
  EXPECT_NEAR(total_cross_section(default_spec()) * 1e6, 626.0, 1.0);
}

TEST(MasseterGeometry, VolumeIsTheSumOfTheHeadBlocks) {
  const MasseterSpec s = lines_spec();
  const Mesh m = make_masseter(s, {});
  double expected = 0;
  for (const auto& h : s.heads) expected += h.width * h.thickness * (h.origin - h.insertion).norm();
  EXPECT_NEAR(mesh_volume(m), expected, 1e-12 * expected + 1e-15);
}

TEST(MasseterGeometry, DynjawLinesVariantRunsAlongEachLineOfAction) {
  const MasseterSpec s = lines_spec();
  const Mesh m = make_masseter(s, {});
  for (const auto& h : s.heads) {
    const Vec3 dir = (h.origin - h.insertion).normalized();
    for (auto c : m.cell_sets.at(h.name)) EXPECT_NEAR(m.fibre_direction.row(c).dot(dir), 1.0, 1e-12);
    // Every origin node lies one line length above the insertion face along the line.
    const Vec3 ins = m.nodes.row(m.node_sets.at(h.name + "_insertion").front()).transpose();
    for (auto n : m.node_sets.at(h.name + "_origin"))
      EXPECT_NEAR((m.nodes.row(n).transpose() - ins).dot(dir), (h.origin - h.insertion).norm(), 1e-12);
  }
  EXPECT_EQ(m.node_sets.at("origin").size(),
            m.node_sets.at("superficial_origin").size() + m.node_sets.at("deep_origin").size());
  EXPECT_EQ(m.cell_sets.at("superficial").size() + m.cell_sets.at("deep").size(), size_t(m.n_cells()));
}

TEST(MasseterGeometry, AponeurosisLayersHaveTendonGamma) {
  const MasseterSpec s = lines_spec();
  const Mesh m = make_masseter(s, {});
  ASSERT_FALSE(m.cell_sets.at("tendon").empty());
  for (int h = 0; h < 2; ++h) {
    const HeadBlock b = head_block(s.heads[h], s.side, 0.0);
    for (auto c : m.cell_sets.at(s.heads[h].name)) {
      const double along = (m.centroid(c) - b.insertion_centre()).dot(b.axis);
      const bool tendon = along < s.tendon_insertion || along > b.length - s.tendon_origin;
      EXPECT_DOUBLE_EQ(m.gamma[c], tendon ? s.tendon_gamma : s.muscle_gamma) << "cell " << c;
    }
  }
}

TEST(MasseterGeometry, RightSideMirrorsTheLeft) {
  const Mesh l = mumodel_test::masseter_mesh(default_spec("left")),
             r = mumodel_test::masseter_mesh(default_spec("right"));
  ASSERT_EQ(l.n_nodes(), r.n_nodes());
  auto sorted = [](const Mesh& m, double sx) {
    std::vector<std::array<double, 3>> p;
    for (std::int64_t n = 0; n < m.n_nodes(); ++n)
      p.push_back({std::round(sx * m.nodes(n, 0) * 1e9), std::round(m.nodes(n, 1) * 1e9), std::round(m.nodes(n, 2) * 1e9)});
    std::sort(p.begin(), p.end());
    return p;
  };
  EXPECT_EQ(sorted(l, 1.0), sorted(r, -1.0));
}

TEST(MasseterGeometry, DeepTiltTurnsTheDeepHeadInTheSagittalPlane) {
  const MasseterSpec s = lines_spec(json{{"deep", {{"tilt_deg", 20.0}}}});
  const Mesh m = make_masseter(s, {});
  const Vec3 d0 = (s.heads[1].origin - s.heads[1].insertion).normalized();
  const Vec3 d = m.fibre_direction.row(m.cell_sets.at("deep").front()).transpose();
  // The sagittal (y, z) projection turns by the tilt.
  const double a0 = std::atan2(d0[1], d0[2]), a1 = std::atan2(d[1], d[2]);
  EXPECT_NEAR((a1 - a0) * 180 / M_PI, 20.0, 1e-9);
  EXPECT_NEAR(d[0], d0[0], 1e-12);  // a rotation about x keeps the mediolateral part
  EXPECT_GT(d[1], d0[1]);  // + tilt moves the origin posteriorly (+y)
}

TEST(MasseterGeometry, CrossedHeadsHaveTheDissectedFibreAngles) {
  // Gaudy et al. 2000: superficial layers about 60 deg to the occlusal plane; the deep head from
  // 90 deg (its lateral, intermediate layer) to 110 deg (its deepest, medial layer).
  const MasseterSpec s = default_spec();
  ASSERT_EQ(s.architecture, Architecture::crossed);
  const Mesh m = mumodel_test::masseter_mesh(s);
  auto stats = [&](const std::string& head, double& lo, double& hi, double& mean) {
    lo = 1e9, hi = -1e9, mean = 0;
    double vol = 0;
    for (auto c : m.cell_sets.at(head)) {
      if (m.gamma[c] < 0.5) continue;  // aponeurosis
      const double a = angle_to_occlusal(m.fibre_direction.row(c).transpose()), v = cell_measure(m, c);
      lo = std::min(lo, a), hi = std::max(hi, a), mean += v * a, vol += v;
    }
    mean /= vol;
  };
  double lo, hi, mean, sup_hi;
  stats("superficial", lo, sup_hi, mean);
  EXPECT_NEAR(lo, 60.0, 0.5);  // an untwisted box: the Laplace field is its axis
  EXPECT_NEAR(sup_hi, 60.0, 0.5);
  stats("deep", lo, hi, mean);
  EXPECT_NEAR(mean, 100.0, 1.0);
  EXPECT_NEAR(lo, 90.0, 3.0);   // cells' centres lie half a cell inside the faces
  EXPECT_NEAR(hi, 110.0, 3.0);
  // Anterio-cranial superficial fibres (< 90 deg) against posterio-cranial deep ones: an 'x'
  // of about 40 deg in the sagittal plane.
  EXPECT_GT(mean - sup_hi, 35.0);
  // The deep head's fibres turn through its thickness: lateral cells steeper than medial ones.
  const Vec3 lateral = Vec3::UnitX();
  double a_lat = 0, a_med = 0, x_lat = -1e9, x_med = 1e9;
  for (auto c : m.cell_sets.at("deep")) {
    if (m.gamma[c] < 0.5) continue;
    const double x = m.centroid(c).dot(lateral), a = angle_to_occlusal(m.fibre_direction.row(c).transpose());
    if (x > x_lat) x_lat = x, a_lat = a;
    if (x < x_med) x_med = x, a_med = a;
  }
  EXPECT_LT(a_lat, a_med);
}

TEST(MasseterGeometry, CrossedHeadsKeepTheirCrossSectionsAndDoNotOverlap) {
  const MasseterSpec s = default_spec();
  const Mesh m = mumodel_test::masseter_mesh(s);
  // Head cross-sections in the ratio of the dynjaw maximal forces 190.4 : 81.6 (70 : 30).
  const double a_s = s.heads[0].width * s.heads[0].thickness, a_d = s.heads[1].width * s.heads[1].thickness;
  EXPECT_NEAR(a_s / (a_s + a_d), 190.4 / 272.0, 1e-3);
  // The untwisted superficial head is a box: width x thickness x length. The deep head's faces
  // are the box turned by -+10 deg about x and its sections in between are linear blends, which
  // shrink to cos^2(10 deg) of the area at mid-thickness: its volume lies between the two.
  for (const auto& h : s.heads) {
    double v = 0;
    for (auto c : m.cell_sets.at(h.name)) v += cell_measure(m, c);
    const double block = h.width * h.thickness * (h.origin - h.insertion).norm();
    if (h.name == "superficial") {
      EXPECT_NEAR(v, block, 1e-9 * block);
    } else {
      const double c = std::cos(10.0 * M_PI / 180.0);
      EXPECT_GT(v, c * c * block);
      EXPECT_LT(v, block);
    }
  }
}

TEST(MasseterGeometry, EachHeadIsSeededOnItsOwnMidCrossSection) {
  const MasseterSpec spec = default_spec();
  const Mesh m = mumodel_test::masseter_mesh(spec);
  Config cfg(json{{"planes", {{{"cell_set", "superficial"}}, {{"cell_set", "deep"}}}}, {"spacing", 0.001}}, "test");
  const FibreTrackOptions o = fibre_track_options_from_config(cfg, 1);
  const Scaffolds sc = track_fibres(m, o);
  ASSERT_EQ(sc.seed_plane_names, (std::vector<std::string>{"superficial", "deep"}));
  ASSERT_EQ(sc.seed_plane.size(), size_t(sc.size()));
  const PointLocator loc(m);
  for (int h = 0; h < 2; ++h) {
    const auto& cells = m.cell_sets.at(spec.heads[h].name);
    const std::set<std::int64_t> in_head(cells.begin(), cells.end());
    std::int64_t n = 0;
    for (std::int64_t k = 0; k < sc.size(); ++k) {
      if (sc.seed_plane[k] != h) continue;
      ++n;
      const auto l = loc.locate(sc.seeds.row(k).transpose());
      ASSERT_TRUE(l.has_value());
      EXPECT_TRUE(in_head.count(l->cell)) << spec.heads[h].name << " seed " << k;
    }
    // A section normal to the head's fibres through its middle: its area over the lattice cell.
    const double expected = spec.heads[h].width * spec.heads[h].thickness / 1e-6;
    EXPECT_NEAR(double(n), expected, 0.15 * expected) << spec.heads[h].name;
  }
  // The seeds of plane 0 come first.
  EXPECT_TRUE(std::is_sorted(sc.seed_plane.begin(), sc.seed_plane.end()));
}

TEST(MasseterGeometry, SeparatingAxisTestOfTwoBoxes) {
  // A unit cube and one turned 45 deg about z: they touch when the centres are 0.5 + sqrt(2)/2 apart.
  const double touch = 0.5 + std::sqrt(0.5);
  EXPECT_TRUE(blocks_overlap(box(Vec3::Zero(), 0), box(Vec3(touch - 0.01, 0, 0), M_PI / 4)));
  EXPECT_FALSE(blocks_overlap(box(Vec3::Zero(), 0), box(Vec3(touch + 0.01, 0, 0), M_PI / 4)));
  double gap = 0;
  EXPECT_FALSE(blocks_overlap(box(Vec3::Zero(), 0), box(Vec3(1.5, 0, 0), 0), &gap));
  EXPECT_NEAR(gap, 0.5, 1e-12);
  EXPECT_TRUE(blocks_overlap(box(Vec3::Zero(), 0), box(Vec3(0.9, 0.9, 0.9), 0)));
}

// The masseter area solves no field: with fibres 'laplace' a0 is what the passed potential returns
// for the insertions -> origins, and without one it refuses rather than fall back to the blocks.
TEST(MasseterGeometry, LaplaceFibresComeFromThePotentialPassedIn) {
  MasseterSpec s = lines_spec();
  s.fibres = FibreSource::laplace;
  std::string from, to;
  const Mesh m = make_masseter(s, [&](const Mesh& b, const std::string& f, const std::string& t) {
    from = f, to = t;
    return MatX3(MatX3::Constant(b.n_cells(), 3, 1.0 / std::sqrt(3.0)));
  });
  EXPECT_EQ(from, "insertion");
  EXPECT_EQ(to, "origin");
  for (std::int64_t c = 0; c < m.n_cells(); ++c)
    EXPECT_DOUBLE_EQ(m.fibre_direction(c, 1), 1.0 / std::sqrt(3.0));
  EXPECT_THROW(make_masseter(s, {}), std::invalid_argument);
}

TEST(MasseterGeometry, OverlappingHeadsAndZeroLinesAreInputErrors) {
  Config c1(json{{"superficial", {{"lateral_offset", 0.0}}}, {"deep", {{"lateral_offset", 0.0}}}}, "test");
  EXPECT_THROW(mumodel_test::masseter_mesh(masseter_spec_from_config(c1)), InputError);
  Config c2(json{{"deep", {{"origin", {0.05, 0.01, 0.06}}, {"insertion", {0.05, 0.01, 0.06}}}}}, "test");
  EXPECT_THROW(mumodel_test::masseter_mesh(masseter_spec_from_config(c2)), InputError);
}

namespace {
void expect_bad_input(const std::string& name, const json& cfg, const std::string& words) {
  mumodel_test::TempDir dir("masseter-bad");
  std::ofstream(dir / "cfg.json") << cfg.dump();
  const auto r = mumodel_test::run(mumodel_test::bin("mesh") + " masseter --config " + (dir / "cfg.json") + " -o " +
                                   (dir / "out.h5"));
  EXPECT_EQ(r.code, 2) << name << ": " << r.err;
  EXPECT_EQ(r.err_lines(), 1) << name << ": " << r.err;
  EXPECT_NE(r.err.find("mesh: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << name << ": " << r.err;
  EXPECT_FALSE(mumodel_test::exists(dir / "out.h5")) << name;
  EXPECT_TRUE(mumodel_test::temporaries_of(dir / "out.h5").empty()) << name;
}
}  // namespace

TEST(MeshMasseterTool, BadInputExitsTwoWithOneLineAndWritesNothing) {
  expect_bad_input("zero-length line", {{"superficial", {{"origin", {0.047, 0.018, 0.031}}, {"insertion", {0.047, 0.018, 0.031}}}}},
                   "zero length");
  expect_bad_input("overlapping heads", {{"superficial", {{"lateral_offset", 0.0}}}, {"deep", {{"lateral_offset", 0.0}}}},
                   "overlap");
  expect_bad_input("unknown key", {{"superficial", {{"widht", 0.02}}}}, "widht");
}

TEST(MeshMasseterTool, WritesAMeshWithTheNamedSets) {
  mumodel_test::TempDir dir("masseter-ok");
  const auto r = mumodel_test::run(mumodel_test::bin("mesh") + " masseter --side right --cell-size 0.004 -o " + (dir / "m.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  const Mesh m = read_mesh(dir / "m.h5");
  for (const char* s : {"origin", "insertion", "superficial_origin", "superficial_insertion", "deep_origin", "deep_insertion"}) {
    EXPECT_FALSE(m.node_sets.at(s).empty()) << s;
    EXPECT_FALSE(m.side_sets.at(s).empty()) << s;
  }
  for (std::int64_t n = 0; n < m.n_nodes(); ++n) EXPECT_LT(m.nodes(n, 0), 0.0);  // right side: x < 0
}
