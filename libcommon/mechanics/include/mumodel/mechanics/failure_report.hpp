// SPDX-License-Identifier: GPL-3.0-or-later
// What fe-solve leaves behind when a step cannot converge (exit 1): the last converged state and
// the failing Newton iterate with per-cell and per-node fields (smallest J, cell quality,
// activation, Newton update, residual), as an artefact ParaView opens through its XDMF file.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mumodel/artefact.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::mechanics {

class NewtonSystem;

// One state, this process's rows (the system's layout): the owned nodes' dofs and the activation
// at the points of the layout's cells.
struct FailureState {
  double t = 0;               // [s] the loads' time (a substep's when bisected)
  Eigen::VectorXd u;          // displacements
  std::vector<double> alpha;  // alpha_m per quadrature point
  Eigen::VectorXd residual;   // free residual f_int - f_ext [N]; empty: none could be evaluated
  Eigen::VectorXd update;     // the Newton correction that led to u [m]; empty: none (the start)
  bool residual_at_u = true;  // false: the residual is the iterate's before u (J <= 0 at u)
};

struct FailedStep {
  size_t step = 0;    // the output step that failed
  double t_step = 0;  // [s] its time
  FailureState converged, failed;
};

inline const char* kFailureFormat = "mumodel.fe-failure";
inline constexpr int kFailureVersion = 1;

// The failure artefact's path for fe-solve's output <stem>.h5: <stem>.failure.h5.
std::string failure_path_for(const std::string& stem);

// Per-cell and per-node diagnostics of one state, whole mesh (on the root process).
struct FailureFields {
  std::vector<double> u;                      // n_nodes x 3
  std::vector<double> J_min, alpha, stretch;  // n_cells: min over the points, volume means
  std::vector<double> quality;                // n_cells: cell_quality of the deformed cell
  std::vector<double> residual, update;       // n_nodes: |R_a| [N], |du_a| [m]
};

// Collective: every process passes its rows; the whole-mesh fields on the root, empty elsewhere.
FailureFields failure_fields(const NewtonSystem& sys, const Mesh& mesh, const FailureState& s);

// Writes `path` (atomically, by the root) and returns one line naming where the failing iterate
// goes wrong: its smallest J and that cell's set and quality, the largest Newton update and the
// largest residual. Collective.
std::string write_failure(const std::string& path, const NewtonSystem& sys, const Mesh& mesh,
                          const FailedStep& f, const Provenance& prov);

}  // namespace mumodel::mechanics
