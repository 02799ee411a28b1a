// SPDX-License-Identifier: GPL-3.0-or-later
// Static bite on a rigid mandible (Sect. 2.3.3, Step 3): the masseters' insertion loads are held
// by supports at the molar and the condyles (the method's: molar fixed, condyles sliding without
// friction along the articular eminence; or springs); the bite force is the molar's share.
// Frame: +x left, -y anterior, +z up.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/types.hpp"

namespace mumodel::masseter {

// One support: a point of the mandible held by a linear spring of stiffness tensor K [N/m]
// (reaction on the mandible -K v for a displacement v of that point).
struct Support {
  std::string name;
  Vec3 point = Vec3::Zero();  // [m]
  Mat3 stiffness = Mat3::Zero();
  std::string kind = "fixed";  // "fixed" (k I), "plane" (k n n^T: frictionless contact), "guide" (k (I - s s^T))
  // Direction in which a one-sided contact pushes the mandible (zero: none declared). Set for the
  // eminence guides (the fossa presses the condyle down and back); a negative reaction along it
  // means the contact would have to pull.
  Vec3 push = Vec3::Zero();
};

// Free direction of a condyle sliding along the articular eminence: in the sagittal plane,
// slope_deg below the horizontal towards anterior, (0, -cos b, -sin b).
Vec3 eminence_direction(double slope_deg);
// The way the eminence presses on the condyle: normal to that path, posterior and downward,
// (0, sin b, -cos b).
Vec3 eminence_push(double slope_deg);

struct SupportModel {
  std::string name;
  std::string doc;
  std::vector<Support> supports;
};

// The right molar's bite point of the ArtiSynth dynjaw model (Hannam et al. 2008): JawModel's
// leftBiteLocation mirrored [m].
inline const Vec3 kDynjawRightMolar(-0.0248, -0.0204, 0.0470);

// What the insertion reaction in result.h5 is: the force on the muscle (fe-solve's) or on the mandible.
enum class ReactionSign { on_muscle, on_mandible };
extern const std::vector<std::pair<std::string, ReactionSign>> kReactionSigns;

// The initialisers are the config's defaults (read_bite_settings takes them from here; the
// support models' defaults are its own, docs/tools/metrics-bite.md).
struct BiteSettings {
  Vec3 bite_point = kDynjawRightMolar;  // [m] the right molar: bite force is this support's share
  double bite_tolerance = 1e-4;         // [m] how close a support must be to the bite point
  std::vector<SupportModel> models;
  std::string model;  // the one whose time series is written (default: the first model)
  ReactionSign reaction_sign = ReactionSign::on_muscle;
};

// Reads the `metrics bite` config (defaults: ArtiSynth dynjaw right molar and condyles; the
// method's model "method" with the measured eminence slope, its +-10 deg variants, "springs" and
// "sliding_condyles"; see docs/bite.md). InputError when the bite point is not a
// support of a model or a model leaves the mandible free to move.
BiteSettings read_bite_settings(Config& cfg);

// Net load on the mandible: force [N] and moment [N m] about the global origin.
struct Wrench {
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
};

// Rigid-body equilibrium with the supports as springs: K6 q = load, q = (u, theta) about the
// mean support point; each support's reaction on the mandible is -K_s (u + theta x r_s).
struct SupportSolution {
  std::vector<Vec3> reactions;  // on the mandible, per support [N]
  Vec3 displacement = Vec3::Zero(), rotation = Vec3::Zero();  // of the reference point [m], [rad]
};
SupportSolution solve_supports(const SupportModel& model, const Wrench& load);

// Force of each one-sided contact along its `push` direction [N] (positive: pressing, as a
// contact can; negative: the support would have to pull); 0 for supports without one.
std::vector<double> contact_forces(const SupportModel& model, const SupportSolution& sol);

// Smallest over largest eigenvalue of the (length-scaled) 6x6 support stiffness: 0 means the
// supports leave a rigid motion free.
double support_conditioning(const SupportModel& model);

// Index of the support at the bite point, -1 when none lies within tolerance.
int bite_support(const SupportModel& model, const Vec3& bite_point, double tolerance);

// Bite force components in the anatomical axes: F_LR (+ left), F_PA (+ anterior), F_CC
// (+ cranial), magnitude and the horizontal angle (0 deg anterior, -90 deg left, -180 deg
// posterior; docs/parameters.md reading 10).
struct BiteComponents {
  double lr = 0, pa = 0, cc = 0, magnitude = 0, angle_deg = 0;
};
BiteComponents bite_components(const Vec3& f);

// Force the mandible exerts on the molar (the bite force) under `load`: minus the molar reaction.
Vec3 bite_force(const SupportModel& model, const Wrench& load, const Vec3& bite_point, double tolerance);

}  // namespace mumodel::masseter
