// SPDX-License-Identifier: GPL-3.0-or-later
// Shared helpers of the mechanics tests: box meshes, materials, a one-call quasi-static run.
#pragma once
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <utility>

#include "mumodel/elements.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/geometry/box.hpp"
#include "mumodel/kappa.hpp"
#include "mumodel/mechanics/material.hpp"
#include "mumodel/mechanics/model.hpp"
#include "mumodel/mechanics/solver.hpp"

namespace mech_test {

using namespace mumodel;
using namespace mumodel::mechanics;

// fe-solve's test data: materials, boundary conditions, configs.
inline const std::string kData = std::string(MUMODEL_TESTDATA) + "/fe-solve/";

inline Mesh box(CellType t, Vec3 size, std::array<std::int64_t, 3> n, Vec3 fibre = Vec3::UnitX()) {
  geometry::BoxSpec s;
  s.cell_type = t;
  s.size = size;
  s.cells = n;
  s.fields.fibre_direction = fibre;
  return geometry::make_box(s);
}

// 1D Laplacian of size n with `diag` on the diagonal and -1 beside it (both triangles stored):
// eigenvalues diag - 2 cos(k pi / (n + 1)), so diag < 2 makes it indefinite.
inline SparseMatrix laplacian(int n, double diag) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, diag);
    if (i + 1 < n) t.emplace_back(i, i + 1, -1.0), t.emplace_back(i + 1, i, -1.0);
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// n numbers uniform in [-1, 1], the same for the same seed.
inline Eigen::VectorXd random_vector(int n, unsigned seed = 7) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> d(-1, 1);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = d(g);
  return b;
}

// The project's default material (the defaults of read_material).
inline Material default_material() {
  Config c = Config::empty();
  return read_material(c);
}

// Isotropic nearly incompressible material: no fibre part, K/mu about penalty/(c1+c2).
inline Material isotropic(double c1, double c2, double penalty) {
  Material m = default_material();
  m.muscle = m.tendon = TissueParams{c1, c2, 0.0, 2.0, 0.0, 2.0};
  m.penalty = penalty;
  return m;
}

// A kappa of n_units at fe-solve's quadrature points of `mesh`, with no fractions yet.
inline Kappa quadrature_kappa(const Mesh& mesh, int n_units) {
  Kappa k;
  k.n_units = n_units;
  k.rule = fe_quadrature_name();
  k.points = quadrature_points(mesh, true);
  k.points_per_cell = k.points.rows() / mesh.n_cells();
  k.offsets.push_back(0);
  return k;
}

// One-unit constant activity alpha(t) = t on [0, 1] sampled at n+1 times.
inline Activity ramp_activity(int n, double peak = 1.0) {
  Activity a;
  a.kind = "constant";
  a.alpha.resize(n + 1, 1);
  for (int i = 0; i <= n; ++i) {
    a.time.push_back(double(i) / n);
    a.alpha(i, 0) = peak * double(i) / n;
  }
  return a;
}

inline DirichletBC fix(const Mesh& m, const std::string& set, int comp, TimeTable v = {{0.0}, {0.0}}) {
  DirichletBC d;
  d.set = set;
  d.nodes = m.node_sets.at(set);
  d.component = comp;
  d.value = v;
  return d;
}

inline ReactionSet reaction(const Mesh& m, const std::string& set) {
  ReactionSet r;
  r.set = set;
  r.nodes = m.node_sets.at(set);
  return r;
}

// Homogeneous uniaxial stretch along x: symmetry planes xmin, ymin, zmin, xmax moved by
// `elongation` [m] over t in [0, 1]; reaction on xmax.
inline Boundary uniaxial_bc(const Mesh& mesh, double elongation) {
  Boundary bc;
  bc.dirichlet.push_back(fix(mesh, "xmin", 0));
  bc.dirichlet.push_back(fix(mesh, "ymin", 1));
  bc.dirichlet.push_back(fix(mesh, "zmin", 2));
  bc.dirichlet.push_back(fix(mesh, "xmax", 0, TimeTable{{0.0, 1.0}, {0.0, elongation}}));
  bc.reactions.push_back(reaction(mesh, "xmax"));
  return bc;
}

struct RunOut {
  History h;
  Eigen::VectorXd u;
  long factorisations = 0, krylov_iterations = 0, tangent_assemblies = 0;
};

inline RunOut solve(const Mesh& mesh, const Material& mat, const Boundary& bc, const ActivationField& act,
                    const std::vector<double>& times, ElementOptions eo = {}, NewtonOptions no = {}) {
  Model model(mesh, mat, eo);
  OutputOptions oo;
  oo.every = 1000000;
  Simulation sim(model, bc, act, times, no, oo, true, false);
  RunOut r;
  sim.run(0, r.u, r.h, nullptr);
  r.factorisations = sim.linear().factorisations;
  r.krylov_iterations = sim.linear().krylov_iterations;
  r.tangent_assemblies = sim.tangent_assemblies;
  return r;
}

// Two runs found the same equilibrium: max |u_a - u_b| over max |u_b| below u_tol, and the largest
// reaction-component difference over the largest reaction component, over every step, below f_tol.
inline void expect_same_equilibrium(const RunOut& a, const RunOut& b, const std::string& set, double u_tol,
                                    double f_tol) {
  const double u_err = (a.u - b.u).cwiseAbs().maxCoeff() / b.u.cwiseAbs().maxCoeff();
  const auto& fa = a.h.force.at(set);
  const auto& fb = b.h.force.at(set);
  ASSERT_EQ(fa.size(), fb.size());
  double f_max = 0, f_err = 0;
  for (size_t i = 0; i < fa.size(); ++i)
    f_max = std::max(f_max, std::abs(fb[i])), f_err = std::max(f_err, std::abs(fa[i] - fb[i]));
  std::printf("same equilibrium: displacement %.2e, reaction %.2e (relative to the largest)\n", u_err,
              f_err / f_max);
  EXPECT_LT(u_err, u_tol);
  EXPECT_LT(f_err / f_max, f_tol);
}

// Cook's membrane in plane strain (the classic 48 x 44 / 16 mm tapered panel, n x n x 1 cells,
// every node held in z): left edge clamped, a shear traction of 1200 Pa on the right edge ramped
// in over t in [0, 1]; reaction on the clamped edge.
inline std::pair<Mesh, Boundary> cook_membrane(CellType type, int n) {
  const double s = 1e-3;
  Mesh mesh = box(type, Vec3(1.0, 1.0, 2.0 / 48.0), {n, n, 1});
  for (std::int64_t a = 0; a < mesh.n_nodes(); ++a) {
    const double xi = mesh.nodes(a, 0), eta = mesh.nodes(a, 1);
    mesh.nodes(a, 0) = 48 * s * xi;
    mesh.nodes(a, 1) = (44 * xi + eta * (44 - 28 * xi)) * s;
    mesh.nodes(a, 2) *= 48 * s;
  }
  std::vector<std::int64_t> all(static_cast<size_t>(mesh.n_nodes()));
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::int64_t>(i);
  mesh.node_sets["all"] = all;
  Boundary bc;
  bc.dirichlet.push_back(fix(mesh, "all", 2));
  bc.dirichlet.push_back(fix(mesh, "xmin", 0));
  bc.dirichlet.push_back(fix(mesh, "xmin", 1));
  TractionBC tr;
  tr.set = "xmax";
  tr.sides = mesh.side_sets.at("xmax");
  tr.traction = Vec3(0, 1200.0, 0);
  tr.scale = TimeTable{{0.0, 1.0}, {0.0, 1.0}};
  bc.traction.push_back(tr);
  bc.reactions.push_back(reaction(mesh, "xmin"));
  return {mesh, bc};
}

// The benchmark's musculotendon cuboid (40 x 10 x 10 mm hex8, tendon at both ends, muscle-to-tendon
// ratio 2.5), both ends fixed; reaction on xmax.
inline std::pair<Mesh, Boundary> musculotendon_cuboid(std::array<std::int64_t, 3> cells) {
  geometry::BoxSpec spec = geometry::box_spec(CellType::hex8, Vec3(0.04, 0.01, 0.01), cells);
  spec.fields.regions = geometry::tendon_end_regions(spec, 2.5);
  const Mesh mesh = geometry::make_box(spec);
  Boundary bc;
  for (const char* set : {"xmin", "xmax"})
    for (int k = 0; k < 3; ++k) bc.dirichlet.push_back(fix(mesh, set, k));
  bc.reactions.push_back(reaction(mesh, "xmax"));
  return {mesh, bc};
}

// The 16x4x4 musculotendon cuboid ramped to alpha = 1 in 5 steps (past the instability at alpha
// of about 0.8: indefinite tangents), solved with the Newton options `no`.
inline RunOut ramped_cuboid(const NewtonOptions& no) {
  const auto [mesh, bc] = musculotendon_cuboid({16, 4, 4});
  const Activity act = ramp_activity(5);
  const ActivationField field(mesh, nullptr, &act, false, 4.0, "", "");
  return solve(mesh, default_material(), bc, field, {0.2, 0.4, 0.6, 0.8, 1.0}, {}, no);
}

inline Vec3 last_force(const History& h, const std::string& set) {
  const auto& f = h.force.at(set);
  const size_t n = f.size() / 3 - 1;
  return Vec3(f[3 * n], f[3 * n + 1], f[3 * n + 2]);
}

}  // namespace mech_test
