// SPDX-License-Identifier: GPL-3.0-or-later
// A default-constructed FibreTrackOptions, BoxSpec, FieldSpec, LaplaceOptions or
// SurfaceMeshOptions is what parsing the empty config of its tool gives.
#include <gtest/gtest.h>

#include "mumodel/config.hpp"
#include "mumodel/geometry/box.hpp"
#include "mumodel/geometry/fibre_track.hpp"
#include "mumodel/geometry/fields.hpp"
#include "mumodel/geometry/laplace_fibres.hpp"
#include "mumodel/geometry/surface_mesh.hpp"

using namespace mumodel;
using namespace mumodel::geometry;

TEST(GeometryConfigDefaults, FibreTrackOptionsAreTheParsedDefaults) {
  Config c = Config::empty();
  const FibreTrackOptions p = fibre_track_options_from_config(c, 1), d;
  c.finish();
  EXPECT_EQ(p.trace.method, d.trace.method);
  EXPECT_EQ(p.trace.step, d.trace.step);
  EXPECT_EQ(p.trace.max_steps, d.trace.max_steps);
  EXPECT_EQ(p.trace.end_at_boundary, d.trace.end_at_boundary);
  EXPECT_EQ(p.seeds.random, d.seeds.random);
  EXPECT_EQ(p.seeds.spacing, d.seeds.spacing);
  EXPECT_EQ(p.seeds.lattice_offset, d.seeds.lattice_offset);
  EXPECT_EQ(p.seeds.count, d.seeds.count);
  EXPECT_EQ(p.seeds.muscle_only, d.seeds.muscle_only);
  EXPECT_EQ(p.seeds.muscle_threshold, d.seeds.muscle_threshold);
  EXPECT_EQ(p.seeds.axis.has_value(), d.seeds.axis.has_value());
  EXPECT_EQ(p.seeds.centre.has_value(), d.seeds.centre.has_value());
  EXPECT_EQ(p.seeds.seed, d.seeds.seed);
  EXPECT_EQ(p.stop_outside_muscle, d.stop_outside_muscle);
  EXPECT_TRUE(p.planes.empty());
  EXPECT_EQ(c.effective()["method"], json("rk4"));
  EXPECT_EQ(c.effective()["seeding"], json("lattice"));
}

TEST(GeometryConfigDefaults, BoxSpecAndFieldSpecAreTheParsedDefaults) {
  Config c = Config::empty();
  const BoxSpec p = box_spec_from_config(c), d;
  c.finish();
  EXPECT_EQ(p.cell_type, d.cell_type);
  EXPECT_EQ(p.origin, d.origin);
  EXPECT_EQ(p.size, d.size);
  EXPECT_EQ(p.cells, d.cells);
  EXPECT_EQ(p.fields.fibre_direction, d.fields.fibre_direction);
  EXPECT_EQ(p.fields.fibre_location, d.fields.fibre_location);
  EXPECT_EQ(p.fields.gamma, d.fields.gamma);
  EXPECT_TRUE(p.fields.regions.empty());
  EXPECT_EQ(c.effective()["cell_type"], json("hex8"));
  EXPECT_EQ(c.effective()["fibre_location"], json("cell"));
}

TEST(GeometryConfigDefaults, LaplaceOptionsAreTheParsedDefaults) {
  Config c = Config::empty();
  LaplaceOptions p;
  const std::vector<LaplaceRun> runs = laplace_runs_from_config(c, p, "", "", "");
  c.finish();
  const LaplaceOptions d;
  EXPECT_EQ(p.from_set, d.from_set);
  EXPECT_EQ(p.to_set, d.to_set);
  EXPECT_EQ(p.of, d.of);
  EXPECT_EQ(p.min_gradient, d.min_gradient);
  EXPECT_EQ(p.location, d.location);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].from, d.from_set);
  EXPECT_EQ(runs[0].to, d.to_set);
  EXPECT_EQ(c.effective()["location"], json("cell"));
}

TEST(GeometryConfigDefaults, SurfaceMeshOptionsAreTheParsedDefaults) {
  Config c = Config::empty();
  const SurfaceMeshOptions p = surface_mesh_options_from_config(c), d;
  c.finish();
  EXPECT_EQ(p.scale, d.scale);
  EXPECT_EQ(p.size, d.size);
  EXPECT_EQ(p.facet_distance, d.facet_distance);
  EXPECT_EQ(p.facet_angle, d.facet_angle);
  EXPECT_EQ(p.radius_edge_ratio, d.radius_edge_ratio);
  EXPECT_EQ(p.optimise, d.optimise);
  EXPECT_EQ(p.repair, d.repair);
  EXPECT_EQ(p.repair_volume_change, d.repair_volume_change);
  EXPECT_EQ(p.gap, d.gap);
  EXPECT_TRUE(p.node_sets.empty());
  EXPECT_TRUE(p.parts.empty());
}
