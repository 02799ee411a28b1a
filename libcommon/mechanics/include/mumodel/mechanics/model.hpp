// SPDX-License-Identifier: GPL-3.0-or-later
// Total-Lagrangian discretisation of quasi-static balance (Eq. 1 without inertia) with the
// law of Eqs. 2-6: F-bar over volume patches (mean dilatation), residual and consistent tangent.
#pragma once
#include <Eigen/Sparse>
#include <string>
#include <vector>

#include "mumodel/mechanics/material.hpp"
#include "mumodel/mechanics/material_map.hpp"
#include "mumodel/mesh.hpp"

namespace mumodel::mechanics {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// How the volumetric part of F is treated. fbar: every quadrature point of a patch sees the
// patch's volume ratio J_bar = v_P / V_P (F_bar = (J_bar / J)^(1/3) F). A hex8 patch is its own
// cell (hex_patch "cell": Q1-P0 mean dilatation) or the 2x2x2 block of cells around a node
// (hex_patch "2x2x2", for solver studies: one volume ratio per block, which cannot take the
// one-cell pressure's checkerboard but is softer and less stable, docs/parallel.md); tet4 cells
// are grouped into patches of about `tet_patch_size` face-connected cells (F-bar-patch, de Souza
// Neto et al. 2005).
// standard: plain F (locks).
enum class Volumetric { fbar, standard };
enum class HexPatch { cell, block_2x2x2 };
// The config's names of the choices (Config::choice, name_of).
inline const std::vector<std::pair<std::string, Volumetric>> kVolumetrics = {
    {"fbar", Volumetric::fbar}, {"standard", Volumetric::standard}};
inline const std::vector<std::pair<std::string, HexPatch>> kHexPatches = {{"cell", HexPatch::cell},
                                                                          {"2x2x2", HexPatch::block_2x2x2}};

// The initialisers are the config's defaults (fe-solve's reader takes them from here).
struct ElementOptions {
  Volumetric volumetric = Volumetric::fbar;
  HexPatch hex_patch = HexPatch::cell;
  int tet_patch_size = 8;
  int threads = 2;
};

// Per quadrature point state handed to output.
struct PointState {
  double J = 1;          // det F
  double J_bar = 1;      // det F_bar (the material sees this)
  double stretch = 1;    // fibre stretch of F_bar, sqrt(I4)
};

// Per volume patch, the patch volume v_P and its derivatives d v_P / du over the patch's dofs
// (3 a + k for its a-th node in Model::patch_nodes order), filled by Model::assemble on request:
// the penalty's part of the energy is c V_P (J_bar - 1)^2 with J_bar = v_P / V_P (pressure_split.hpp).
struct PatchVolumes {
  bool second = false;               // also d2v (tests)
  std::vector<double> v;             // per patch
  std::vector<Eigen::VectorXd> dv;   // per patch
  std::vector<Eigen::MatrixXd> d2v;  // per patch, when `second`
};

// The cells of every volume patch (see ElementOptions), deterministic for a mesh and options.
// With `materials`, no patch holds cells of two laws: a patch's one J_bar would otherwise couple
// the bone's compressibility to the muscle's penalty.
std::vector<std::vector<std::int64_t>> volume_patches(const Mesh& mesh, const ElementOptions& opt,
                                                      const MaterialMap* materials = nullptr);

// See Model::roundoff_force; `point_volumes` of every quadrature point of the mesh.
double roundoff_force(const Mesh& mesh, const MaterialMap& mat, const std::vector<double>& point_volumes);

class Model {
 public:
  // patches: the cells of each volume patch, or nullptr for volume_patches(mesh, opt) (a rank of
  // a distributed run passes its own, whole patches of the global mesh renumbered).
  Model(const Mesh& mesh, const Material& material, const ElementOptions& opt,
        const std::vector<std::vector<std::int64_t>>* patches = nullptr);
  // A law per cell (material_map.hpp); the penalty of Eq. 2 acts only in the muscle's cells.
  Model(const Mesh& mesh, const MaterialMap& materials, const ElementOptions& opt,
        const std::vector<std::vector<std::int64_t>>* patches = nullptr);

  int n_dof() const { return 3 * static_cast<int>(mesh_.n_nodes()); }
  int n_qp() const { return nq_; }  // per cell
  std::int64_t n_points() const { return mesh_.n_cells() * nq_; }
  const Mesh& mesh() const { return mesh_; }
  // Estimate of the round-off floor of the assembled forces [N]: machine epsilon times the
  // largest stress terms that cancel in Eq. 2 (2 (c1 + 2 c2) and the penalty), a cell face area
  // and sqrt(n_dof). Stiff tendon puts this far above zero.
  double roundoff_force() const;
  const SparseMatrix& pattern() const { return K_; }
  // Reference volume represented by each quadrature point (weight * det dX/dxi).
  const std::vector<double>& point_volumes() const { return wv_; }
  int n_patches() const { return static_cast<int>(patch_cells_.size()); }
  int n_colours() const { return static_cast<int>(colours_.size()); }

  // Activation alpha_m at every quadrature point (row c*nq + q), set before assembling.
  void set_activation(const std::vector<double>& alpha) { alpha_ = alpha; }
  const std::vector<double>& activation() const { return alpha_; }

  // Internal nodal forces f_int(u) and, when K != nullptr, the tangent dF_int/du into K
  // (pattern of pattern()). Returns false when a quadrature point has J <= 0 or J_bar <= 0.
  // With `volumes` (F-bar only, K given), also each patch's v_P and d v_P / du as the patch
  // kernel computed them; f_int and K are the same either way.
  bool assemble(const Eigen::VectorXd& u, Eigen::VectorXd& f_int, SparseMatrix* K,
                PatchVolumes* volumes = nullptr) const;
  // The sorted nodes of patch p and its reference volume V_P.
  const std::vector<std::int64_t>& patch_nodes(int p) const { return patch_nodes_[p]; }
  double patch_volume(int p) const { return patch_volume_[p]; }
  // Where patch p's dense block goes in pattern()'s values: entry (3 bn + k) * nodes + an is the
  // position of rows 3 an .. 3 an + 2 (patch-local nodes an, bn) in column 3 bn + k.
  const std::vector<int>& patch_positions(int p) const { return patch_pos_[p]; }
  const std::vector<std::int64_t>& patch_cells(int p) const { return patch_cells_[p]; }
  const Material& material() const { return mat_.laws.front(); }  // the first law
  const MaterialMap& materials() const { return mat_; }
  bool fbar() const { return fbar_; }

  // Per quadrature point kinematics for output (J, J_bar, fibre stretch).
  std::vector<PointState> point_states(const Eigen::VectorXd& u) const;

 private:
  template <int M>
  struct Blocks;
  struct PatchWork;
  Mat3 deformation_gradient(std::int64_t c, int q, const Eigen::VectorXd& u) const;
  template <int M>
  bool assemble_patch(int p, const Eigen::VectorXd& u, PatchWork& w, Blocks<M>& blocks, bool tangent) const;
  void build_patches(const ElementOptions& opt, const std::vector<std::vector<std::int64_t>>* patches);
  void build_pattern();
  void build_colours();

  const Mesh& mesh_;
  MaterialMap mat_;
  bool fbar_ = true;
  int npc_ = 0, nq_ = 0;
  std::vector<double> grad_;  // per (cell,q): dN/dX, npc x 3 row-major, flat
  std::vector<double> wv_;    // per (cell,q): weight * det(dX/dxi)
  std::vector<Vec3> a0_;      // per (cell,q)
  std::vector<double> alpha_;
  std::vector<std::vector<std::int64_t>> patch_cells_;
  std::vector<std::vector<std::int64_t>> patch_nodes_;  // sorted
  std::vector<double> patch_volume_;
  std::vector<std::vector<int>> patch_pos_;  // dense patch block -> index in K_ values
  std::vector<std::vector<int>> colours_;    // patches, no two in a colour share a node
  SparseMatrix K_;
  int threads_ = 2;
};

}  // namespace mumodel::mechanics
