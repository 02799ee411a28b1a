// SPDX-License-Identifier: GPL-3.0-or-later
// The anchor named by a region (Eq. 11's c_a): the seed of one cell set nearest to that set's seed
// centroid moved `offset` along `toward`, checked by hand on a lattice split into two sets.
#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "mumodel/anatomy/innervate.hpp"
#include "mumodel/errors.hpp"

using namespace mumodel;
using namespace mumodel::anatomy;

namespace {

constexpr double kMm = 1e-3;

// Seeds at (i, j, 0) mm, i = 0..9, j = 0..4 (index i * 5 + j); set "front" for i < 5, "back"
// for i >= 5 (as recorded by fibre-track with a plane over both).
Scaffolds two_sets() {
  Scaffolds s = anatomy_test::lattice(10, 5, kMm);
  s.seeds.array() -= 0.5 * kMm;  // the fixture's lattice sits at (i + 0.5) h
  s.seeds.col(2).setZero();
  s.points = s.seeds;
  s.seed_set_names = {"front", "back"};
  s.seed_plane_names = {"front+back"};
  for (int k = 0; k < 50; ++k) {
    s.seed_set.push_back(k / 5 >= 5);
    s.seed_plane.push_back(0);
  }
  return s;
}

InnervateSettings rule_settings(const json& anchor) {
  Config cfg(json{{"anchor", anchor}, {"n_units", 2}, {"ratios", {1, 2}}}, "test");
  InnervateSettings s = read_innervate_settings(cfg);
  cfg.finish();
  return s;
}

}  // namespace

TEST(AnchorRule, NearestSeedOfTheSetToItsMovedCentroid) {
  const Scaffolds sc = two_sets();
  // "back": centroid (7, 2) mm; 3 mm toward -y: (7, -1) mm, nearest back seed (7, 0): index 35.
  InnervateSettings s = rule_settings({{"cell_set", "back"}, {"toward", {0, -2, 0}}, {"offset", 3 * kMm}});
  Vec3 target;
  EXPECT_EQ(resolve_anchor_rule(sc, s, &target), 35);
  EXPECT_LT((target - Vec3(7, -1, 0) * kMm).norm(), 1e-15);
  ASSERT_TRUE(s.anchor);
  EXPECT_EQ(*s.anchor, Vec3(sc.seeds.row(35).transpose()));
  EXPECT_LT((*s.anchor - Vec3(7, 0, 0) * kMm).norm(), 1e-15);
  // The innervation starts there: unit 1 (one scaffold) gets the anchor seed when D is small.
  s.D = 0.5 * kMm;
  InnervateReport rep;
  const Innervation v = innervate_all(sc.seeds, s, 1, nullptr, &rep);
  EXPECT_EQ(rep.anchor_seed, 35);
  EXPECT_EQ(v.unit[35], 0);
  // No offset: the centroid itself, which is a seed: (2, 2) mm of "front", index 12.
  s = rule_settings({{"cell_set", "front"}});
  EXPECT_EQ(resolve_anchor_rule(sc, s), 12);
}

TEST(AnchorRule, StaysInItsSetWhenTheOffsetLeavesIt) {
  const Scaffolds sc = two_sets();
  // "back" moved 4 mm toward -x: (3, 2) mm, a seed of "front"; the anchor is the nearest seed
  // of "back", (5, 2) mm: index 27.
  InnervateSettings s = rule_settings({{"cell_set", "back"}, {"toward", {-1, 0, 0}}, {"offset", 4 * kMm}});
  EXPECT_EQ(resolve_anchor_rule(sc, s), 27);
}

TEST(AnchorRule, WithoutARuleNothingChanges) {
  const Scaffolds sc = two_sets();
  InnervateSettings s;
  EXPECT_EQ(resolve_anchor_rule(sc, s), -1);
  EXPECT_FALSE(s.anchor);
}

TEST(AnchorRule, PlanesPerSetNameTheSetsToo) {
  // Scaffolds seeded with one plane per cell set record seed_plane only: its names are the sets.
  Scaffolds sc = two_sets();
  sc.seed_plane_names = sc.seed_set_names;
  sc.seed_plane = sc.seed_set;
  sc.seed_set.clear();
  sc.seed_set_names.clear();
  InnervateSettings s = rule_settings({{"cell_set", "back"}, {"toward", {0, -1, 0}}, {"offset", 3 * kMm}});
  EXPECT_EQ(resolve_anchor_rule(sc, s), 35);
}

TEST(AnchorRule, Refusals) {
  const Scaffolds sc = two_sets();
  auto config_refused = [](const json& anchor, const std::string& what) {
    try {
      rule_settings(anchor);
      ADD_FAILURE() << "accepted " << anchor.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  config_refused({{"cell_set", "back"}, {"toward", {0, 0, 0}}, {"offset", 0.001}}, "'anchor.toward'");
  config_refused({{"cell_set", "back"}, {"offset", 0.001}}, "'anchor.toward'");
  config_refused({{"cell_set", "back"}, {"toward", {0, 1, 0}}, {"offset", -0.001}}, "'anchor.offset'");
  config_refused({{"toward", {0, 1, 0}}}, "'anchor.cell_set'");
  config_refused({{"cell_set", "back"}, {"towards", {0, 1, 0}}}, "towards");
  InnervateSettings s = rule_settings({{"cell_set", "middle"}});
  try {
    resolve_anchor_rule(sc, s);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("no seed lies in cell set 'middle' (the scaffolds' sets: front, back)"),
        std::string::npos)
        << e.what();
  }
  Scaffolds bare = anatomy_test::lattice(3, 3, kMm);
  s = rule_settings({{"cell_set", "back"}});
  EXPECT_THROW(resolve_anchor_rule(bare, s), InputError);
}
