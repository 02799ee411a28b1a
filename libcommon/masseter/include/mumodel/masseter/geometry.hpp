// SPDX-License-Identifier: GPL-3.0-or-later
// `mesh masseter`: a parametric masseter of one side, a superficial and a deep head as hex8
// blocks placed on the ArtiSynth dynjaw lines (Hannam et al. 2008), turned to the dissected fibre
// angles (Gaudy et al. 2000) or kept on the lines, with aponeurosis layers (gamma of Eq. 6) and
// a0 from a Laplace field between the aponeuroses or along the blocks.
#pragma once
#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::masseter {

// The initialisers are the config's defaults where no head overrides them (the superficial and
// deep heads' own defaults are kSuperficialHead and kDeepHead).
struct HeadSpec {
  std::string name;            // "superficial" or "deep": prefix of the named sets
  Vec3 origin = Vec3::Zero();  // [m], left-side coordinates (the right side mirrors x)
  Vec3 insertion = Vec3::Zero();
  double width = 0;            // [m] in the sagittal plane, across the line of action
  double thickness = 0;        // [m] mediolateral
  double lateral_offset = 0;   // [m] shift of the block's axis along its mediolateral direction
  double tilt_deg = 0;         // extra rotation in the sagittal plane about the line's midpoint
  // "crossed" architecture: angle of the head's fibres to the occlusal plane in the sagittal
  // plane [deg] (0 anterior, 90 perpendicular, > 90 posterio-cranial), at its lateral and its
  // medial face; the head twists linearly in between.
  double angle_lateral_deg = 90;
  double angle_medial_deg = 90;
};

// The heads' defaults: lines of action of the ArtiSynth dynjaw model (Hannam et al. 2008, J Biomech
// 41:1069), left side, mm converted to m; cross-sections chosen to total 626 mm^2 (paper).
// The heads' cross-sections share the 626 mm^2 in the ratio of the dynjaw maximal forces
// (superficial 190.4 N, deep 81.6 N; JawModel.java after Peck et al. 2000): 438.2 and 187.8 mm^2.
// Fibre angles to the occlusal plane from dissection (Gaudy et al. 2000, Surg Radiol Anat
// 22:181): superficial layers about 60 deg, intermediate 90 deg (the deep head's lateral face),
// deep 90-110 deg (its medial face at 110).
inline const HeadSpec kSuperficialHead{"superficial",
                                       Vec3(0.05719, -0.00406, 0.07379),
                                       Vec3(0.04712, 0.01819, 0.03111),
                                       0.0313,
                                       0.014,
                                       0.009,
                                       0,
                                       60,
                                       60};
inline const HeadSpec kDeepHead{
    "deep", Vec3(0.06218, 0.01025, 0.08154), Vec3(0.04686, 0.01714, 0.05541), 0.01605, 0.0117, -0.009, 0, 90,
    110};

enum class Side { left, right };                    // right: x mirrored (frame: +x left)
enum class Architecture { crossed, dynjaw_lines };  // Gaudy angles, or the lines as given
enum class FibreSource { laplace, blocks };         // potential between the aponeuroses, or the blocks
// The config's names of the choices (Config::choice, name_of).
extern const std::vector<std::pair<std::string, Side>> kSides;
extern const std::vector<std::pair<std::string, Architecture>> kArchitectures;
extern const std::vector<std::pair<std::string, FibreSource>> kFibreSources;

// The initialisers are the config's defaults (masseter_spec_from_config takes them from here).
struct MasseterSpec {
  Side side = Side::left;
  std::array<HeadSpec, 2> heads{kSuperficialHead, kDeepHead};
  Architecture architecture = Architecture::crossed;
  FibreSource fibres = FibreSource::laplace;
  // Occlusal plane's rise towards posterior in the sagittal plane [deg]: through the dynjaw lower
  // incisor marker (0.019, -46.96, 41.76) mm and the bite points (+-24.8, -20.4, 47.0) mm it rises
  // posteriorly by atan(5.236 / 26.558) = 11.15 deg.
  double occlusal_slope_deg = 11.15;
  double tendon_origin = 0.003;     // [m] length of the origin aponeurosis layer
  double tendon_insertion = 0.003;  // [m] length of the insertion aponeurosis layer
  double tendon_gamma = 0;          // gamma of tendon cells (Eq. 6)
  double muscle_gamma = 1;
  double cell_size = 0.003;  // [m] target edge length
};

// Reads the `mesh masseter` config (keys in docs/tools/mesh-masseter.md); `side` overrides
// the config's side when non-empty.
MasseterSpec masseter_spec_from_config(Config& cfg, const std::string& side = "");

// A head's block in the frame of its side: centre, unit axes (along the line of action from
// insertion to origin, across it in the sagittal plane, mediolateral) and full edge lengths.
struct HeadBlock {
  Vec3 centre, axis, across, lateral;
  double length = 0, width = 0, thickness = 0;
  Vec3 insertion_centre() const { return centre - 0.5 * length * axis; }
};
// InputError for a line of action of zero length or one along the mediolateral axis.
HeadBlock head_block(const HeadSpec& h, Side side, double tendon_sum);

// True when the two blocks share interior volume (separating-axis test of two boxes); `gap`
// is the largest separation found along the tested axes (negative: penetration depth).
bool blocks_overlap(const HeadBlock& a, const HeadBlock& b, double* gap = nullptr);

// The eight corners of a head, indexed (across, lateral, axis) bits as hex8 corner order: the
// block of its lateral face frame at lateral +thickness/2, of its medial face frame at -thickness/2.
// `tilt_medial`/`tilt_lateral` [deg] turn the line in the sagittal plane (+: origin posterior).
std::array<Vec3, 8> head_corners(const HeadSpec& h, Side side, double tendon_sum, double tilt_medial,
                                 double tilt_lateral);

// Angle [deg] of a direction to the occlusal plane in the sagittal plane (0 anterior, 90 cranial,
// 180 posterior), the plane rising towards posterior by `occlusal_slope_deg`.
double occlusal_angle_deg(const Vec3& d, double occlusal_slope_deg);

// Smallest and largest occlusal angle [deg] of a0 over the muscle cells of a head's cell set.
std::pair<double, double> head_angle_range(const Mesh& m, const std::string& head, double occlusal_slope_deg);

// A fibre field from a potential between two node sets of a mesh: unit a0 per cell, running from
// `from_set` to `to_set`. The masseter area solves no field itself (the areas reach only core):
// the caller passes the geometry area's Laplace solver, as `mesh masseter` does.
using PotentialFibres =
    std::function<MatX3(const Mesh& m, const std::string& from_set, const std::string& to_set)>;

// Both heads as disjoint hex8 blocks of one mesh. Named node and side sets per head
// (<head>_origin, <head>_insertion) and their unions (origin, insertion); cell sets
// superficial, deep, tendon, muscle. a0 along the blocks, or with fibres 'laplace' the field
// `potential` gives from the insertions to the origins (it may be empty with fibres 'blocks';
// std::invalid_argument if it is empty with 'laplace'). InputError when heads overlap or a line
// is degenerate.
Mesh make_masseter(const MasseterSpec& spec, const PotentialFibres& potential);

// Cross-section area (width x thickness) of both heads together [m^2].
double total_cross_section(const MasseterSpec& spec);

}  // namespace mumodel::masseter
