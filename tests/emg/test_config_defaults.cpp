// SPDX-License-Identifier: GPL-3.0-or-later
// A default-constructed emg Settings is what parsing the empty config gives: the defaults live in
// the struct's initialisers (and IapParams', AnalyticConductor's), and no reader keeps a literal
// of its own; the conductors' copies of the other values are derived after parsing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mumodel/config.hpp"
#include "mumodel/emg/simulate.hpp"

using namespace mumodel;
using namespace mumodel::emg;

TEST(EmgConfigDefaults, SettingsAreTheParsedDefaults) {
  Config c = Config::empty();
  const Settings p = read_settings(c), d;
  c.finish();
  EXPECT_EQ(p.iap.amplitude, d.iap.amplitude);
  EXPECT_EQ(p.iap.length, d.iap.length);
  EXPECT_EQ(p.iap.resting, d.iap.resting);
  EXPECT_EQ(p.iap.sigma_i, d.iap.sigma_i);
  EXPECT_EQ(p.iap.diameter, d.iap.diameter);
  EXPECT_EQ(p.iap.velocity, d.iap.velocity);
  EXPECT_EQ(p.iap.bandwidth_energy, d.iap.bandwidth_energy);
  EXPECT_EQ(p.extent_rel, d.extent_rel);
  EXPECT_EQ(p.source_spacing, d.source_spacing);
  EXPECT_EQ(p.conductor_kind, d.conductor_kind);
  EXPECT_EQ(p.conductor.sigma_along, d.conductor.sigma_along);
  EXPECT_EQ(p.conductor.sigma_across, d.conductor.sigma_across);
  EXPECT_EQ(p.sampling_rate, d.sampling_rate);
  EXPECT_EQ(p.noise_std, d.noise_std);
  EXPECT_EQ(p.min_correlation, d.min_correlation);
  EXPECT_TRUE(p.figure_units.empty());
  EXPECT_TRUE(p.mesh_conductor.layers.empty());
  EXPECT_EQ(p.montage.surface_tolerance, d.montage.surface_tolerance);
  // Derived after parsing: a line source's least distance is the fibre's radius; the mesh
  // conductor takes the muscle's conductivities and the electrodes' tolerance.
  EXPECT_EQ(p.conductor.min_radial, p.iap.diameter / 2.0);
  EXPECT_EQ(d.conductor.min_radial, d.iap.diameter / 2.0);
  EXPECT_EQ(p.mesh_conductor.sigma_along, p.conductor.sigma_along);
  EXPECT_EQ(p.mesh_conductor.sigma_across, p.conductor.sigma_across);
  EXPECT_EQ(p.mesh_conductor.tolerance, p.montage.surface_tolerance);
  // Rosenfalck's (1969) 96 mV/mm^3 with z in mm, resting -90 mV; Andreassen and Rosenfalck's
  // (1981) intracellular conductivity 1.01 S/m.
  EXPECT_DOUBLE_EQ(d.iap.amplitude, 96e-3);
  EXPECT_DOUBLE_EQ(d.iap.resting, -90e-3);
  EXPECT_DOUBLE_EQ(d.iap.sigma_i, 1.01);
}

// Without `electrodes` the montage is one grid of the element defaults, read as if the file held
// it: every key of an electrode group is in the schema, with its doc.
TEST(EmgConfigDefaults, TheDefaultGridIsInTheSchema) {
  Config c = Config::empty();
  const Settings p = read_settings(c);
  c.finish();
  ASSERT_EQ(p.montage.groups.size(), 1u);
  const Group& g = p.montage.groups.front();
  EXPECT_EQ(g.kind, ElectrodeKind::grid);
  EXPECT_EQ(g.derivation, Derivation::monopolar);
  EXPECT_EQ(g.rows * g.columns, static_cast<int>(p.montage.sites.size()));
  std::vector<std::string> keys;
  for (const ParamSpec& s : c.schema()) keys.push_back(s.key);
  for (const char* k : {"electrodes", "electrodes[].kind", "electrodes[].rows", "electrodes[].spacing",
                        "electrodes[].derivation", "electrodes[].offset"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
  for (const ParamSpec& s : c.schema()) {
    if (s.key.rfind("electrodes[].", 0) == 0) {
      EXPECT_FALSE(s.doc.empty()) << s.key;
    }
  }
  EXPECT_EQ(c.effective()["electrodes"][0]["kind"], json("grid"));
  EXPECT_EQ(c.effective()["conductor"]["kind"], json("analytic"));
  // The default grid is GridDefaults{}: 8 x 8 point electrodes 8 mm apart about the origin, on
  // the surface, rows along x, facing +z.
  const GridDefaults d;
  const json e = c.effective()["electrodes"][0];
  EXPECT_EQ(g.rows, d.rows);
  EXPECT_EQ(g.columns, d.columns);
  EXPECT_EQ(g.spacing, d.spacing);
  EXPECT_EQ(g.normal, d.normal);
  EXPECT_EQ(e["diameter"], d.diameter);
  EXPECT_EQ(e["offset"], d.offset);
  EXPECT_EQ(e["centre"], json({d.centre[0], d.centre[1], d.centre[2]}));
  EXPECT_EQ(e["direction"], json({d.direction[0], d.direction[1], d.direction[2]}));
  EXPECT_EQ(d.rows * d.columns, 64);
  EXPECT_EQ(d.spacing, 8e-3);
  // The sites' mean is the grid centre, and two row neighbours are `spacing` apart along x.
  Vec3 mean = Vec3::Zero();
  for (const Site& s : p.montage.sites) mean += s.centre / static_cast<double>(p.montage.sites.size());
  EXPECT_LT((mean - d.centre).norm(), 1e-15);
  EXPECT_LT((p.montage.sites[static_cast<size_t>(d.columns)].centre - p.montage.sites[0].centre -
             d.spacing * d.direction)
                .norm(),
            1e-15);
}
