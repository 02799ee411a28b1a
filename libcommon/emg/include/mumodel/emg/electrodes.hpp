// SPDX-License-Identifier: GPL-3.0-or-later
// Electrodes and derivations: grids (rows x columns on a plane, optionally offset from the muscle
// surface through fat and skin), needles (detection points) and wires (segments), and the
// monopolar, single- and double-differential channels formed from them (docs/tools/emg.md).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/types.hpp"

namespace mumodel::emg {

// One detection surface: the mean of the potential over its points (weights sum to 1).
struct Site {
  std::string name;
  std::vector<Vec3> points;
  std::vector<double> weights;
  Vec3 centre = Vec3::Zero();
  // Points checked against the conductor: for grids the foot on the muscle surface and points
  // along the inward normal down to surface_tolerance, of which one must lie in it (a foot at most
  // that far outside, also over a muscle thinner than the tolerance); for needles and wires the
  // detection points, all of which must.
  std::vector<Vec3> probes;
  bool any_probe = false;
};

struct Channel {
  std::string name;
  int group = 0;
  int row = 0, column = 0;  // position in its group (row index along the derivation)
};

enum class ElectrodeKind { grid, needle, wire };
// The channels from neighbouring sites; the value is the order of the difference along the rows.
enum class Derivation { monopolar = 0, single_differential = 1, double_differential = 2 };
// The config's names of the choices (Config::choice, name_of).
extern const std::vector<std::pair<std::string, ElectrodeKind>> kElectrodeKinds;
extern const std::vector<std::pair<std::string, Derivation>> kDerivations;
inline int order_of(Derivation d) { return static_cast<int>(d); }

struct Group {
  std::string name;
  ElectrodeKind kind = ElectrodeKind::grid;
  Derivation derivation = Derivation::monopolar;
  int rows = 0, columns = 0;
  double spacing = 0.0;        // grids: inter-electrode distance [m]
  Vec3 normal = Vec3::Zero();  // grids: outward normal
  int first_site = 0, first_channel = 0;
  int n_channels = 0;
  int channel_rows = 0;  // rows of channels (rows minus the derivation's order)
};

// The defaults of a grid group's keys (read_montage takes them from here).
struct GridDefaults {
  double diameter = 0.0;  // detection disc diameter [m]; 0: points
  int rows = 8, columns = 8;
  double spacing = 8e-3;  // inter-electrode distance [m]
  Vec3 centre = Vec3::Zero(), normal = Vec3::UnitZ(), direction = Vec3::UnitX();
  double offset = 0.0;  // distance of the electrodes from the muscle surface along the normal [m]
};

struct Montage {
  std::vector<Site> sites;
  std::vector<Channel> channels;
  std::vector<Group> groups;
  MatXd derivation;  // channels x sites
  double surface_tolerance = 2e-3;  // the config's default (read_montage takes it from here) [m]
};

// Reads the "electrodes" array of a config (at least one, each with at least one channel).
Montage read_montage(Config& cfg);

}  // namespace mumodel::emg
