// SPDX-License-Identifier: GPL-3.0-or-later
// The scaffolds artefact's optional cell set per seed (seed_set, seed_sets): written only when
// present, read back, refused when an index names no set; set_of falls back to seed_plane.
#include <gtest/gtest.h>

#include "mumodel/errors.hpp"
#include "mumodel/scaffolds.hpp"
#include "run_tool.hpp"

using namespace mumodel;
using mumodel_test::TempDir;

TEST(ScaffoldSets, RoundTripAndRefusal) {
  TempDir d("scaffold-sets");
  Scaffolds s;
  s.seeds.resize(3, 3);
  s.seeds << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  s.points = s.seeds;
  s.offsets = {0, 1, 2, 3};
  s.seed_index = {0, 0, 0};
  s.seed_plane_names = {"left_superficial+left_deep"};
  s.seed_plane = {0, 0, 0};
  EXPECT_TRUE(s.has_seed_sets());
  EXPECT_EQ(s.set_of(2), 0);  // one plane, no seed_set: the plane is the set
  s.seed_set_names = {"left_superficial", "left_deep"};
  s.seed_set = {1, 0, 1};
  EXPECT_EQ(s.set_names(), s.seed_set_names);
  EXPECT_EQ(s.set_of(2), 1);
  write_scaffolds(d / "s.h5", s, Provenance::current());
  const Scaffolds r = read_scaffolds(d / "s.h5");
  EXPECT_EQ(r.seed_set, s.seed_set);
  EXPECT_EQ(r.seed_set_names, s.seed_set_names);
  EXPECT_EQ(r.seed_plane_names, s.seed_plane_names);
  s.seed_set = {1, 2, 0};  // no third set
  try {
    write_scaffolds(d / "bad.h5", s, Provenance::current());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dataset 'seed_set': entry 1 is not one of the 2 cell sets of attribute "
                                         "'seed_sets'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(mumodel_test::exists(d / "bad.h5"));
  Scaffolds none = r;
  none.seed_set.clear();
  none.seed_set_names.clear();
  none.seed_plane.clear();
  none.seed_plane_names.clear();
  EXPECT_FALSE(none.has_seed_sets());
}
