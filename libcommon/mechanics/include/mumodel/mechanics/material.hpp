// SPDX-License-Identifier: GPL-3.0-or-later
// The musculotendon constitutive law (Eqs. 2-6): Mooney-Rivlin bulk with penalty, fibre part,
// active stress with the force-length relation, tendon/muscle interpolation by gamma; and the
// bone beside it, a compressible neo-Hookean solid of Young's modulus E and Poisson's ratio nu.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "mumodel/config.hpp"
#include "mumodel/types.hpp"

namespace mumodel::mechanics {

// c1..c6 of one tissue (Eqs. 2-3) [Pa], c4 and c6 dimensionless.
struct TissueParams {
  double c1 = 0, c2 = 0, c3 = 0, c4 = 2, c5 = 0, c6 = 2;
};

// muscle: Eqs. 2-6 below; bone: W = mu/2 (I1 - 3) - mu ln J + lambda/2 (ln J)^2 with the Lame
// constants of E and nu (no fibre, no activation, no penalty).
enum class Law { muscle, bone };
inline const std::vector<std::pair<std::string, Law>> kLaws = {{"muscle", Law::muscle}, {"bone", Law::bone}};

// The initialisers are the config's defaults (read_material and read_bone take them from here):
// docs/mechanics.md ("Where the material's defaults come from", "Materials per cell set") gives
// their sources.
struct Material {
  Law law = Law::muscle;
  double E = 1.5e10, nu = 0.3;  // bone only: Young's modulus [Pa], Poisson's ratio
  TissueParams muscle{3.56e4, 3.86e3, 2.0e4, 3.0, 0.0, 2.0};
  TissueParams tendon{3.56e7, 3.86e6, 2.0e7, 3.0, 0.0, 2.0};
  double penalty = 1.0e8;  // c of Eq. 2 [Pa], the same in both tissues (Eq. 6)
  double s_max = 3.0e5;    // S_max of Eq. 4 [Pa]
  double lambda_opt = 1;   // optimal fibre stretch of Eq. 5
  double w_asc = 0.35, w_dsc = 0.35, v_asc = 3.0, v_dsc = 1.5;  // Eq. 5 shape

  // Linear interpolation of c1..c6 by the tissue parameter (Eq. 6).
  TissueParams at(double gamma) const;
};

// Lame constants of a bone material: mu = E / (2 (1 + nu)), lambda = E nu / ((1 + nu)(1 - 2 nu)).
double bone_mu(const Material& m);
double bone_lambda(const Material& m);

// The largest stress terms of the law that cancel in the reference state [Pa], for round-off
// estimates: 2 (c1 + 2 c2) + 2 c for the muscle at gamma, 2 mu + |lambda| for bone.
double cancelling_stress(const Material& m, double gamma);

// Reads a bone material (E, nu) of one entry of the per-set material config.
Material read_bone(Config& cfg);

// Reads the material config (declares every key with default, unit and range); InputError on
// NaN or out-of-range values naming the key.
Material read_material(Config& cfg);

// Force-length relation f_l (Eq. 5, with the minus sign of docs/parameters.md) and its derivative.
double force_length(const Material& m, double lambda, double* dfl_dlambda = nullptr);

// First Piola-Kirchhoff stress P and its derivative A = dP/dF (9x9, row index 3*i+J, column
// 3*k+L) at deformation gradient F, for reference fibre direction a0, tissue gamma and
// activation alpha (Eq. 6 with Eqs. 2-4). I4 < 1 switches the passive fibre part off (Eq. 3).
struct StressTangent {
  Mat3 P;
  Eigen::Matrix<double, 9, 9> A;
};
void stress_tangent(const Material& m, const Mat3& F, const Vec3& a0, double gamma, double alpha,
                    StressTangent& out, bool with_tangent = true);

// Strain energy W(F) of the passive law plus the active potential, used only by tests that
// check P = dW/dF by differences (the active part has potential int S_max f_l / (2 I4) dI4).
double passive_energy(const Material& m, const Mat3& F, const Vec3& a0, double gamma);

}  // namespace mumodel::mechanics
