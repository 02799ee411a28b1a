// SPDX-License-Identifier: GPL-3.0-or-later
// The fibre-resolved (CEM) activity of Sect. 2.3.2: the monodomain equation on every fibre
// scaffold, stimulated by its unit's discharges at the innervation zone (`central`) or at every
// node (`instantaneous`), and the fibres' activation at their scaffold points (the micro points of
// kappa) mapped onto fe-solve's quadrature points at every output time by the voting of Eq. 13.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mumodel/activity/monodomain.hpp"
#include "mumodel/activity/settings.hpp"
#include "mumodel/config.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/mesh.hpp"
#include "mumodel/point_activation.hpp"
#include "mumodel/scaffolds.hpp"

namespace mumodel::activity {

// Where a discharge's current enters: the nodes around the innervation zone (central) or every
// node at once (instantaneous).
enum class Stimulation { central, instantaneous };
extern const std::vector<std::pair<std::string, Stimulation>> kStimulations;
// Who votes for the quadrature points (Eq. 13): the scaffold's own points (kappa's micro points,
// the fibre's activation interpolated there) or every fibre node.
enum class Voters { scaffold, nodes };
extern const std::vector<std::pair<std::string, Voters>> kVoters;

// The initialisers are the `fibres` section's defaults (read_fibre_settings takes them from here).
struct FibreSettings {
  MonodomainParams mono;
  Stimulation stimulation = Stimulation::central;
  double junction_offset = 0.0;         // [m] innervation zone along the fibre from its seed point
  double zone_width = 2.0e-3;           // [m] nodes this close (half each way) to it get the current
  bool fill_empty = true;               // quadrature points without a voter copy the nearest voted one
  Voters voters = Voters::scaffold;
  int per_unit = 0;  // fibres simulated per unit (0: all); the rest copy one of them
  int threads = 2;
};

// Reads the `fibres` section; InputError names the key (dt beyond the cell step's stability).
FibreSettings read_fibre_settings(Config c, const UnitModel& model);

// One scaffold resampled at equal arc steps: node positions, arc length of every node from the
// first, the innervation zone's arc position and the stimulated nodes; and the scaffold's own
// points with their arc positions (the micro points that vote as in Eq. 13).
struct FibreGeometry {
  std::int64_t scaffold = 0;
  int unit = -1;
  MatX3 nodes;
  std::vector<double> arc;        // [m]
  double spacing = 0.0;           // [m]
  double junction = 0.0;          // [m] arc position of the innervation zone
  std::vector<char> stimulated;   // per node
  MatX3 points;                   // the scaffold's points
  std::vector<double> point_arc;  // [m] their arc positions, from the first point
};

// A fibre's node values at arc position s [m] (clamped to its ends): linear between nodes, as
// a + w (b - a), so that equal neighbours give their value to the bit.
double value_at_arc(const FibreGeometry& g, const double* node_values, double s);

// The innervated scaffolds as fibres; InputError (naming the scaffold) when dx exceeds a fibre's
// length or the innervation zone lies off it.
std::vector<FibreGeometry> fibre_geometry(const Scaffolds& sc, const Innervation& inv, const FibreSettings& f,
                                          const std::string& scaffolds_path);

// Eq. 13's voting: every voter (a scaffold point or a fibre node) votes for its nearest evaluation point; a
// point's value is the mean over its voters; with fill_empty a point without voters takes its nearest voted
// point's value.
class NodeVoting {
 public:
  NodeVoting(const MatX3& points, const MatX3& voters, bool fill_empty);
  std::int64_t target(std::int64_t node) const { return target_[static_cast<size_t>(node)]; }
  const std::vector<std::int64_t>& count() const { return count_; }
  std::int64_t empty_points() const { return empty_; }
  // Point values from per-point sums of node values (count-weighted means, then the fill).
  std::vector<double> finish(const std::vector<double>& sums) const;
  // Convenience: node values straight to point values.
  std::vector<double> map(const std::vector<double>& node_values) const;

 private:
  std::vector<std::int64_t> target_, count_, donor_;
  std::int64_t empty_ = 0;
};

// Which fibres run the monodomain equation when only `per_unit` per unit do (0: all): of each
// unit's fibres (per part: `part` gives every fibre's, empty: one part) sorted by length, the ones at the
// centres of per_unit equal rank bins. Every other fibre gets the simulated fibre of its unit nearest in
// length (`source`, its own index when simulated); it takes that fibre's activation at the same arc distance
// from the innervation zone.
std::vector<std::size_t> representative_fibres(const std::vector<FibreGeometry>& fibres, int per_unit,
                                               const std::vector<int>& part = {});

// Activation of a copied fibre's nodes at one time from its source's node values: linear in the
// source's arc at s_source = junction_source + (s - junction), clamped to the source's ends.
void copy_along_arc(const FibreGeometry& source, const double* source_values, const FibreGeometry& target,
                    double* target_values);

// The scaffolds of one muscle and the mesh cells their nodes vote for (empty: every cell).
struct FibrePart {
  std::vector<std::string> cell_sets;
  const Scaffolds* scaffolds = nullptr;
  const Innervation* innervation = nullptr;
  std::string path;  // scaffolds file, for messages
};

// "a,b" -> {"a", "b"}; "" -> {} (the whole mesh); InputError naming `option` for an empty name.
std::vector<std::string> cell_set_list(const std::string& list, const std::string& option);

struct FibresReport {
  int fibres = 0, simulated = 0;
  std::int64_t nodes = 0, node_steps = 0, empty_points = 0;
  double wall_s = 0.0, cpu_s = 0.0;  // cpu_s: the process's CPU seconds over the run (all threads)
  double speed = 0.0;                // [m/s] conduction speed measured on the first central fibre (0: none)
};

// Parts must not share a cell; points of cells in no part stay passive (alpha 0).
PointActivation run_fibres(const Settings& s, const FibreSettings& f, const Mesh& mesh,
                           const std::vector<FibrePart>& parts, std::uint64_t seed, bool quiet,
                           FibresReport* report);
PointActivation run_fibres(const Settings& s, const FibreSettings& f, const Mesh& mesh, const Scaffolds& sc,
                           const Innervation& inv, const std::string& scaffolds_path, std::uint64_t seed,
                           bool quiet, FibresReport* report);

// Speed of the front from arrival times at nodes (least squares of arc against time) over the
// nodes at least `margin` [m] from the junction and from both ends, on the side s > junction.
double front_speed(const std::vector<double>& arc, const std::vector<double>& arrival, double junction,
                   double margin);

}  // namespace mumodel::activity
