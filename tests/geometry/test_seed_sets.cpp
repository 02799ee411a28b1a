// SPDX-License-Identifier: GPL-3.0-or-later
// Seeding on one cross-section through several cell sets (e.g. both heads of a muscle): seed
// counts, positions and the cell set recorded per seed, checked by hand on two boxes side by side.
#include <gtest/gtest.h>

#include <cmath>

#include "mumodel/errors.hpp"
#include "mumodel/geometry/box.hpp"
#include "mumodel/geometry/fibre_track.hpp"

using namespace mumodel;
using namespace mumodel::geometry;

namespace {

// 40 x 20 x 20 mm in 4 mm hex8 cells. "left" (x < 20 mm, z < 16 mm) and "right" (x > 20 mm)
// with fibres tilted 30 deg from z in opposite senses (the heads cross like an x); the cells of
// x < 20 mm, z > 16 mm are "cap" (left's fibres), in no plane.
Mesh two_heads() {
  BoxSpec b = box_spec(CellType::hex8, Vec3(0.04, 0.02, 0.02), {10, 5, 5});
  const double s = std::sin(M_PI / 6), c = std::cos(M_PI / 6);
  Region left, right, cap;
  left.name = "left";
  left.max = Vec3(0.02, 1, 0.016);
  left.fibre_direction = Vec3(0, s, c);
  right.name = "right";
  right.min = Vec3(0.02, -1, -1);
  right.fibre_direction = Vec3(0, -s, c);
  cap.name = "cap";
  cap.min = Vec3(-1, -1, 0.016);
  cap.max = Vec3(0.02, 1, 1);
  cap.fibre_direction = left.fibre_direction;  // left's scaffolds run on through it
  b.fields.regions = {left, right, cap};
  return make_box(b);
}

FibreTrackOptions options(const json& cfg_json) {
  Config cfg(cfg_json, "test");
  auto o = fibre_track_options_from_config(cfg, 1);
  cfg.finish();
  return o;
}

}  // namespace

TEST(SeedSets, HorizontalPlaneAtMidHeightThroughTwoSets) {
  const Mesh m = two_heads();
  ASSERT_EQ(m.cell_sets.at("left").size(), 5u * 5u * 4u);
  ASSERT_EQ(m.cell_sets.at("right").size(), 5u * 5u * 5u);
  const auto o = options(
      {{"planes", {{{"cell_sets", {"left", "right"}}, {"axis", {0, 0, 1}}, {"centre", "mid_height"}}}},
       {"spacing", 0.003}});
  ASSERT_EQ(o.planes.size(), 1u);
  // Volume centroid of the two sets (volumes 16 : 20 in units of 20 x 20 x 1 mm^3):
  // x = (16 * 10 + 20 * 30) / 36 mm, y = 10 mm; mid-height of their extent [0, 20] mm: z = 10 mm
  // (the centroid's z is (16 * 8 + 20 * 10) / 36 = 9.11 mm).
  const CrossSection cs = cross_section(m, o.planes[0]);
  EXPECT_LT((cs.centre - Vec3(0.76 / 36, 0.01, 0.01)).norm(), 1e-15);
  EXPECT_LT((cs.axis - Vec3::UnitZ()).norm(), 1e-15);
  const Scaffolds s = track_fibres(m, o);
  // u = x, v = y; lattice x = 21.11 + 1.5 + 3 i mm in (0, 40): i = -7..5, 7 of them below 20 mm;
  // y = 10 + 1.5 + 3 j mm in (0, 20): j = -3..2, 6 values. 13 x 6 seeds, 42 left, 36 right.
  ASSERT_EQ(s.size(), 78);
  ASSERT_EQ(s.seed_plane_names, (std::vector<std::string>{"left+right"}));
  ASSERT_EQ(s.seed_set_names, (std::vector<std::string>{"left", "right"}));
  ASSERT_EQ(s.seed_set.size(), 78u);
  int n_left = 0;
  for (std::int64_t k = 0; k < s.size(); ++k) {
    const Vec3 x = s.seeds.row(k).transpose();
    EXPECT_NEAR(x.z(), 0.01, 1e-15);
    const double i = (x.x() - 0.76 / 36 - 0.0015) / 0.003, j = (x.y() - 0.0115) / 0.003;
    EXPECT_NEAR(i, std::round(i), 1e-9);
    EXPECT_NEAR(j, std::round(j), 1e-9);
    EXPECT_EQ(s.seed_set[k], x.x() < 0.02 ? 0 : 1) << "seed " << k;
    EXPECT_EQ(s.set_of(k), s.seed_set[k]);
    n_left += s.seed_set[k] == 0;
    // Each scaffold follows its set's fibres: 30 deg from z, opposite senses in y.
    const Vec3 d = (s.points.row(s.offsets[k + 1] - 1) - s.points.row(s.offsets[k])).transpose().normalized();
    EXPECT_NEAR(std::abs(d.z()), std::cos(M_PI / 6), 1e-9);
    EXPECT_NEAR(d.y() * d.z(), (x.x() < 0.02 ? 1 : -1) * std::sin(M_PI / 6) * std::cos(M_PI / 6), 1e-9);
  }
  EXPECT_EQ(n_left, 42);
}

TEST(SeedSets, CentroidRuleAndNamedPlanes) {
  const Mesh m = two_heads();
  // "centroid" (the default) keeps the volume centroid: z = 82 / 9 mm.
  auto o = options(
      {{"planes", {{{"cell_sets", {"left", "right"}}, {"axis", {0, 0, 1}}, {"centre", "centroid"}}}}});
  EXPECT_NEAR(cross_section(m, o.planes[0]).centre.z(), 0.082 / 9, 1e-15);
  // A plane per set, one by `cell_sets` and one by `cell_set`: the sets in plane order.
  o = options({{"planes",
                {{{"cell_set", "right"}, {"axis", {0, 0, 1}}},
                 {{"cell_sets", {"left"}}, {"name", "L"}, {"axis", {0, 0, 1}}, {"centre", "mid_height"}}}},
               {"spacing", 0.003}});
  const Scaffolds s = track_fibres(m, o);
  EXPECT_EQ(s.seed_plane_names, (std::vector<std::string>{"right", "L"}));
  EXPECT_EQ(s.seed_set_names, (std::vector<std::string>{"right", "left"}));
  for (std::int64_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(s.seed_set[k], s.seed_plane[k]);
    EXPECT_EQ(s.seeds(k, 0) < 0.02, s.seed_set[k] == 1);
  }
  // The left set alone spans z in [0, 16] mm: its mid-height plane is z = 8 mm.
  for (std::int64_t k = 0; k < s.size(); ++k)
    if (s.seed_set[k] == 1) {
      EXPECT_NEAR(s.seeds(k, 2), 0.008, 1e-15);
    }
}

TEST(SeedSets, OnePlanePerSetWritesNoSeedSets) {
  // Configs with `cell_set` only keep their artefact as before: no seed_set dataset.
  const Mesh m = two_heads();
  const auto o = options({{"planes", {{{"cell_set", "left"}}, {{"cell_set", "right"}}}}, {"spacing", 0.004}});
  const Scaffolds s = track_fibres(m, o);
  EXPECT_TRUE(s.seed_set.empty() && s.seed_set_names.empty());
  EXPECT_EQ(s.seed_plane_names, (std::vector<std::string>{"left", "right"}));
  EXPECT_TRUE(s.has_seed_sets());
  EXPECT_EQ(s.set_names(), s.seed_plane_names);
}

TEST(SeedSets, Refusals) {
  const Mesh m = two_heads();
  auto refused = [&](const json& cfg, const std::string& what) {
    try {
      const auto o = options(cfg);
      track_fibres(m, o);
      ADD_FAILURE() << "accepted " << cfg.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused({{"planes", {{{"cell_sets", {"left", "nope"}}}}}}, "no cell set 'nope'");
  refused({{"planes", {{{"cell_sets", json::array()}}}}}, "'planes[0].cell_sets'");
  refused({{"planes", {{{"cell_sets", {"left", "left"}}}}}}, "distinct");
  refused({{"planes", {{{"cell_sets", {"left"}}, {"cell_set", "right"}}}}}, "not both");
  refused({{"planes", {{{"cell_sets", {"left", "right"}}}, {{"cell_set", "right"}}}}},
          "not seeded by another plane");
  refused({{"planes", {{{"cell_sets", {"left", "right"}}, {"axis", {0, 0, 0}}}}}}, "non-zero");
  refused({{"planes", {{{"cell_sets", {"left", "right"}}, {"centre", "middle"}}}}}, "'planes[0].centre'");
  refused({{"planes", {{{"cell_sets", {"left"}}, {"name", "a,b"}}}}}, "'planes[0].name'");
  // Sets of one plane that share a cell: a seed there would belong to both.
  Mesh overlap = m;
  overlap.cell_sets["both"] = {0, 1};
  try {
    track_fibres(overlap, options({{"planes", {{{"cell_sets", {"left", "both"}}}}}}));
    ADD_FAILURE() << "accepted overlapping sets";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("share cell 0"), std::string::npos) << e.what();
  }
}

TEST(SeedSets, TopLevelMidHeight) {
  // Without planes: the whole muscle's mid-height; fibres of the two sets average to about z, so
  // the normal is given.
  const Mesh m = two_heads();
  const auto o = options({{"axis", {0, 0, 1}}, {"centre", "mid_height"}, {"spacing", 0.004}});
  const auto cs = cross_section(m, o.seeds);
  EXPECT_NEAR(cs.centre.z(), 0.01, 1e-15);
  EXPECT_NEAR(cs.centre.x(), 0.02, 1e-15);
}

// Each set seeded on its own plane, the seeds recorded on one layout section (the method's
// section through both heads while each head is seeded where its fibres all cross): the right
// set between a node set below (z <= 8 mm) and one above (z >= 16 mm), i.e. at z = 12 mm; the left
// set at its mid-height, z = 8 mm; the layout at the mid-height of both, z = 10 mm. Every seed is
// traced from its own plane and recorded at z = 10 mm with its x and y.
TEST(SeedSets, PlaneBetweenNodeSetsAndALayoutSection) {
  Mesh m = two_heads();
  for (std::int64_t n = 0; n < m.n_nodes(); ++n) {
    if (m.nodes(n, 2) <= 0.008 + 1e-12) m.node_sets["below"].push_back(n);
    if (m.nodes(n, 2) >= 0.016 - 1e-12) m.node_sets["above"].push_back(n);
  }
  const json planes = {
      {{"cell_sets", {"left"}}, {"axis", {0, 0, 1}}, {"centre", "mid_height"}},
      {{"cell_sets", {"right"}}, {"axis", {0, 0, 1}}, {"centre", {{"between", {"below", "above"}}}}}};
  const json layout = {{"cell_sets", {"left", "right"}}, {"axis", {0, 0, 1}}, {"centre", "mid_height"}};
  const auto plain = options({{"planes", planes}, {"spacing", 0.003}});
  EXPECT_NEAR(cross_section(m, plain.planes[1]).centre.z(), 0.012, 1e-15);
  const auto o = options({{"planes", planes}, {"layout", layout}, {"spacing", 0.003}});
  ASSERT_TRUE(o.layout.has_value());
  const Scaffolds a = track_fibres(m, plain), s = track_fibres(m, o);
  ASSERT_EQ(s.size(), a.size());
  EXPECT_EQ(s.points, a.points);  // the same traces
  EXPECT_EQ(s.seed_set_names, (std::vector<std::string>{"left", "right"}));
  for (std::int64_t k = 0; k < s.size(); ++k) {
    const Vec3 traced = s.points.row(s.offsets[k] + s.seed_index[k]).transpose();
    EXPECT_NEAR(traced.z(), s.seed_set[k] == 0 ? 0.008 : 0.012, 1e-15) << k;
    EXPECT_NEAR(s.seeds(k, 2), 0.01, 1e-15) << k;
    EXPECT_EQ(s.seeds(k, 0), traced.x());
    EXPECT_EQ(s.seeds(k, 1), traced.y());
  }
  auto refused = [&](const json& cfg, const std::string& what) {
    try {
      track_fibres(m, options(cfg));
      ADD_FAILURE() << "accepted " << cfg.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  json tilted = planes;
  tilted[0]["axis"] = {0, 1, 1};
  refused({{"planes", tilted}, {"layout", layout}}, "not parallel to the layout section");
  refused({{"layout", layout}}, "only together with 'planes'");
  json crossed = planes;
  crossed[1]["centre"] = {{"between", {"above", "below"}}};
  refused({{"planes", crossed}}, "no plane lies between them");
  crossed[1]["centre"] = {{"between", {"below", "nowhere"}}};
  refused({{"planes", crossed}}, "no (non-empty) node set 'nowhere'");
  crossed[1]["centre"] = {{"between", {"below"}}};
  refused({{"planes", crossed}}, "'planes[1].centre.between'");
}

// within_sets: a muscle bonded to a second body in one mesh (every cell gamma 1, so
// stop_outside_muscle cannot tell them apart). 40 x 20 x 20 mm, 4 mm hex8 cells: "muscle" x < 16 mm,
// "bone" x > 16 mm, straight fibres 20 deg from x towards +z everywhere. Seeds on the plane
// x = 8 mm; each scaffold is a straight line, so its ends are where that line leaves the box
// [0, 16] x [0, 20] x [0, 20] mm (with within_sets) or [0, 40] x ... (without): a ray-box
// intersection computed here, not by the tracer.
TEST(SeedSets, WithinSetsEndsTracesAtTheSetBoundary) {
  BoxSpec b = box_spec(CellType::hex8, Vec3(0.04, 0.02, 0.02), {10, 5, 5});
  const double th = 20.0 * M_PI / 180.0;
  const Vec3 dir(std::cos(th), 0, std::sin(th));
  Region muscle, bone;
  muscle.name = "muscle";
  muscle.max = Vec3(0.016, 1, 1);
  muscle.fibre_direction = dir;
  bone.name = "bone";
  bone.min = Vec3(0.016, -1, -1);
  bone.fibre_direction = dir;
  b.fields.regions = {muscle, bone};
  const Mesh m = make_box(b);
  ASSERT_EQ(m.cell_sets.at("muscle").size(), 4u * 5u * 5u);
  // Distance from x along +-dir to the boundary of the box [0, xmax] x [0, 20 mm] x [0, 20 mm].
  auto exit_distance = [&](const Vec3& x, const Vec3& d, double xmax) {
    double t = 1e9;
    const Vec3 hi(xmax, 0.02, 0.02);
    for (int a = 0; a < 3; ++a) {
      if (d[a] > 0) t = std::min(t, (hi[a] - x[a]) / d[a]);
      if (d[a] < 0) t = std::min(t, -x[a] / d[a]);
    }
    return t;
  };
  const json base = {{"axis", {1, 0, 0}}, {"centre", {0.008, 0.01, 0.01}}, {"spacing", 0.003}};
  for (const bool within : {true, false}) {
    json cfg = base;
    if (within) cfg["within_sets"] = {"muscle"};
    const Scaffolds s = track_fibres(m, options(cfg));
    const double xmax = within ? 0.016 : 0.04;
    ASSERT_GT(s.size(), 20);
    int reach_bone = 0;
    for (std::int64_t k = 0; k < s.size(); ++k) {
      const Vec3 seed = s.seeds.row(k).transpose();
      const Vec3 first = s.points.row(s.offsets[k]).transpose();
      const Vec3 last = s.points.row(s.offsets[k + 1] - 1).transpose();
      // The tracer ends each trace on the boundary to within 2^-30 of a step (end_at_boundary).
      EXPECT_LT((last - (seed + exit_distance(seed, dir, xmax) * dir)).norm(), 1e-9) << k;
      EXPECT_LT((first - (seed - exit_distance(seed, -dir, xmax) * dir)).norm(), 1e-9) << k;
      for (std::int64_t i = s.offsets[k]; i < s.offsets[k + 1]; ++i)
        if (s.points(i, 0) > 0.016 + 1e-12) ++reach_bone;
    }
    // Without the option the traces run on into the bone; with it, no point does.
    if (within)
      EXPECT_EQ(reach_bone, 0);
    else
      EXPECT_GT(reach_bone, 0);
  }
  // Seeds only within the sets: a plane in the bone alone seeds nothing.
  json in_bone = base;
  in_bone["centre"] = {0.03, 0.01, 0.01};
  in_bone["within_sets"] = {"muscle"};
  EXPECT_THROW(track_fibres(m, options(in_bone)), InputError);
  in_bone.erase("within_sets");
  EXPECT_GT(track_fibres(m, options(in_bone)).size(), 20);
  // Refusals: a set the mesh lacks, an empty list.
  for (const json& bad :
       {json{{"within_sets", {"muscle", "nowhere"}}}, json{{"within_sets", json::array()}}}) {
    json cfg = base;
    cfg.update(bad);
    try {
      track_fibres(m, options(cfg));
      ADD_FAILURE() << "accepted " << cfg.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("within_sets"), std::string::npos) << e.what();
    }
  }
}
