// SPDX-License-Identifier: GPL-3.0-or-later
// One muscle fibre of the chemo-electro-mechanical reference (Sect. 2.3.2): the monodomain
// equation A_m (C_m dV/dt + I_ion) = sigma d2V/ds2 along the fibre, with the Aliev-Panfilov
// membrane and the Razumova cross-bridges of model.hpp at every node, by operator splitting.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "mumodel/activity/model.hpp"

namespace mumodel::activity {

// Operator splitting: Strang (second order) or Godunov (first order); the diffusion step
// implicit, Crank-Nicolson (theta 1/2) or backward Euler (theta 1).
enum class Splitting { strang, godunov };
enum class Diffusion { crank_nicolson, backward_euler };
extern const std::vector<std::pair<std::string, Splitting>> kSplittings;
extern const std::vector<std::pair<std::string, Diffusion>> kDiffusions;

// With V = V_scale u + V_rest, the monodomain equation in the membrane model's dimensionless u
// is du/dt = f(u, v) + D d2u/ds2 with D = sigma / (A_m C_m): only D enters the solution.
struct MonodomainParams {
  double surface_to_volume = 5.0e4;          // A_m [1/m] (500 /cm; 2 / r for a 40 um fibre radius)
  double capacitance = 1.0e-2;               // C_m [F/m^2] (1 uF/cm^2)
  double conductivity = 0.3828;              // sigma [S/m] (3.828 mS/cm)
  double dx = 1.0e-4;                        // [m] target node spacing along a fibre
  double dt = 1.0e-5;                        // [s] splitting step
  Splitting splitting = Splitting::strang;
  Diffusion diffusion = Diffusion::crank_nicolson;
  double arrival_threshold = 0.5;            // u at which an action potential counts as arrived
  double diffusivity() const { return conductivity / (surface_to_volume * capacitance); }  // [m^2/s]
};

// The real-axis stability bound of the classical Runge-Kutta method (|R(z)| <= 1 for z in
// [-2.785, 0]) and a bound of the membrane Jacobian's spectral radius over u in [0, 1]: the
// cell step h (dt, or dt / 2 within Strang) must satisfy h * rho <= 2.785.
inline constexpr double kRk4StabilityLimit = 2.785;
double membrane_stiffness(const MembraneParams& m);  // rho [1/s]
// The longest dt that the splitting's cell steps hold.
double max_stable_dt(const UnitModel& m, const MonodomainParams& p);

struct FibreOutput {
  std::vector<double> time;     // output times [s]
  std::vector<double> u, a2;    // n_t x n_nodes, row-major: u and A2 at every node
  std::vector<double> arrival;  // n_nodes: first time u rose through arrival_threshold (-1: never)
  long steps = 0;               // splitting steps taken
};

// A fibre of n_nodes nodes spaced h apart with no-flux ends, starting at rest. Nodes flagged in
// `stimulated` receive the discharge current (stimulus.amplitude for stimulus.duration) at every
// time in `discharges` (sorted); `scaling` scales the cross-bridge rates (slow to fast units).
// Output at `out_times` (sorted, from 0 to the end of the run).
FibreOutput run_fibre(const UnitModel& model, const MonodomainParams& p, double scaling, int n_nodes,
                      double h, const std::vector<char>& stimulated, const std::vector<double>& discharges,
                      const std::vector<double>& out_times);

}  // namespace mumodel::activity
