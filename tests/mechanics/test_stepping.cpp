// SPDX-License-Identifier: GPL-3.0-or-later
// Time stepping of the Newton solver: the extrapolated predictor (of order p + 1 in the step),
// abandoning attempts whose residual rises, and steps that start with the bisections the step
// before needed. Each strategy must find the same equilibrium as the plain one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <unistd.h>

#include <filesystem>

#include "mech_support.hpp"
#include "mumodel/mechanics/result.hpp"

using namespace mech_test;

namespace {

// The benchmark's musculotendon cuboid (40 x 10 x 10 mm, tendon at both ends, muscle-to-tendon
// ratio 2.5, both ends fixed) activated by alpha(t) = peak * t, solved at the times i/n.
// alpha(t) = peak * t on [0, 1] in n equal steps.
RunOut ramped(const Mesh& mesh, const Boundary& bc, int n, double peak, const NewtonOptions& no) {
  const Activity act = ramp_activity(n, peak);
  const ActivationField field(mesh, nullptr, &act, false, 4.0, "", "");
  std::vector<double> times;
  for (int i = 1; i <= n; ++i) times.push_back(double(i) / n);
  return solve(mesh, default_material(), bc, field, times, {}, no);
}

RunOut cuboid(std::array<std::int64_t, 3> cells, int n, double peak, NewtonOptions no) {
  const auto [mesh, bc] = musculotendon_cuboid(cells);
  return ramped(mesh, bc, n, peak, no);
}

// The first logged residual of a step (its predictor's).
double first_residual(const History& h, size_t step) {
  return h.residual_log[static_cast<size_t>(h.residual_offsets[step])];
}

long total(const std::vector<std::int32_t>& v) {
  long s = 0;
  for (auto x : v) s += x;
  return s;
}

// Homogeneous uniaxial stretch of a 20 x 10 x 10 mm block to `stretch` with alpha ramped to
// `peak`, both over [0, 1] in n steps.
RunOut uniaxial(double stretch, int n, NewtonOptions no, double peak = 0.5) {
  const double L = 0.02;
  const Mesh mesh = box(CellType::hex8, Vec3(L, 0.01, 0.01), {2, 2, 2});
  return ramped(mesh, uniaxial_bc(mesh, (stretch - 1) * L), n, peak, no);
}

}  // namespace

// Extrapolating the polynomial of degree p through the last converged states leaves a residual
// of order p + 1 in the step (it falls 2^(p+1) times when the step halves); starting from the
// last state leaves one of first order (it halves). p = 3 is the default (newton.predictor_order),
// 1 the last increment scaled to the step.
TEST(Stepping, PredictorOfDegreePIsOfOrderPPlusOneInTheStep) {
  for (int order : {0, 1, 2, 3}) {
    NewtonOptions no;
    no.extrapolate = order > 0;
    no.predictor_order = std::max(order, 1);
    std::vector<double> cuboid_r0, uniaxial_r0, forces;
    for (int n : {16, 32, 64}) {
      // The first residual of the step that ends at t = 0.5.
      const RunOut c = cuboid({8, 2, 2}, n, 0.5, no);
      cuboid_r0.push_back(first_residual(c.h, static_cast<size_t>(n / 2 - 1)));
      forces.push_back(last_force(c.h, "xmax")[0]);
      const RunOut u = uniaxial(1.2, n, no, 1.0);
      uniaxial_r0.push_back(first_residual(u.h, static_cast<size_t>(n / 2 - 1)));
    }
    const double expected = std::pow(2.0, order + 1);
    for (size_t k = 0; k + 1 < cuboid_r0.size(); ++k) {
      std::printf("predictor degree %d: first-residual ratio for a halved step: cuboid %.3f, uniaxial %.3f\n",
                  order, cuboid_r0[k] / cuboid_r0[k + 1], uniaxial_r0[k] / uniaxial_r0[k + 1]);
      EXPECT_NEAR(cuboid_r0[k] / cuboid_r0[k + 1], expected, 0.12 * expected);
      EXPECT_NEAR(uniaxial_r0[k] / uniaxial_r0[k + 1], expected, 0.12 * expected);
      EXPECT_NEAR(forces[k], forces.back(), 1e-9 * forces.back());
    }
  }
}

// The defaults (a degree-3 predictor, chord steps near convergence) against the scaled last
// increment with a tangent per iteration, on the musculotendon cuboid ramped to alpha 1, past its
// material instability: the same equilibrium, fewer tangent assemblies, no more Newton iterations.
TEST(Stepping, HigherDegreePredictorAndChordStepsKeepTheEquilibrium) {
  NewtonOptions plain;
  plain.predictor_order = 1;
  plain.chord_factor = 0;
  NewtonOptions chord_only = plain;
  chord_only.chord_factor = NewtonOptions{}.chord_factor;
  // The benchmark's ramp (bench_mechanics.cpp) on a coarser mesh.
  const auto run = [](const NewtonOptions& no) { return cuboid({16, 4, 4}, 10, 1.0, no); };
  const RunOut d = run(NewtonOptions{}), c = run(chord_only), p = run(plain);
  for (const auto* r : {&d, &c, &p})
    std::printf("%s: %ld Newton iterations, %ld tangent assemblies, %ld factorisations\n",
                r == &d ? "defaults" : r == &c ? "chord steps, degree 1" : "degree 1, no chord", total(r->h.iterations),
                r->tangent_assemblies, r->factorisations);
  expect_same_equilibrium(d, p, "xmax", 1e-6, 1e-8);
  expect_same_equilibrium(c, p, "xmax", 1e-6, 1e-8);
  EXPECT_LT(c.tangent_assemblies, p.tangent_assemblies);
  EXPECT_LE(total(c.h.iterations), total(p.h.iterations) + 1);
  EXPECT_LT(d.tangent_assemblies, c.tangent_assemblies);
  EXPECT_LE(total(d.h.iterations), total(p.h.iterations));
}

// Past the point where Newton's full step wanders (stretch 2.6 and 3 in one step), abandoning an
// attempt at its first residual rise reaches the same equilibrium with fewer iterations than
// letting it run until max_iterations.
TEST(Stepping, AbandoningARisingAttemptSavesIterations) {
  for (double stretch : {2.6, 3.0}) {
    NewtonOptions abandon, persist;
    abandon.rises_allowed = 0;
    persist.rises_allowed = 1000;
    const RunOut a = uniaxial(stretch, 1, abandon), p = uniaxial(stretch, 1, persist);
    std::printf("stretch %.1f in one step: %ld Newton iterations abandoning at a rise, %ld persisting\n", stretch,
                total(a.h.iterations), total(p.h.iterations));
    EXPECT_LT(total(a.h.iterations), total(p.h.iterations));
    EXPECT_GT(total(p.h.cutbacks), 0);  // persisting still fails once
    EXPECT_NEAR(last_force(a.h, "xmax")[0], last_force(p.h, "xmax")[0], 1e-8 * last_force(p.h, "xmax")[0]);
  }
}

// With two Newton iterations allowed, a stretch to 1.8 in three steps needs bisection in every
// step. Starting each step with the bisections the one before needed skips the attempts that
// would fail: fewer cut-backs and iterations, the same equilibrium.
TEST(Stepping, StepAfterACutBackStartsSplit) {
  NewtonOptions adapt, whole;
  adapt.max_iterations = whole.max_iterations = 2;
  // The scaled last increment: higher degrees foresee these steps well enough to need fewer cut-backs.
  adapt.predictor_order = whole.predictor_order = 1;
  adapt.adapt_substeps = true;
  whole.adapt_substeps = false;
  const RunOut a = uniaxial(1.8, 3, adapt), w = uniaxial(1.8, 3, whole);
  for (size_t s = 0; s < 3; ++s)
    std::printf("step %zu: adaptive %d iterations %d cut-backs, whole %d iterations %d cut-backs\n", s,
                a.h.iterations[s], a.h.cutbacks[s], w.h.iterations[s], w.h.cutbacks[s]);
  EXPECT_EQ(a.h.cutbacks[0], w.h.cutbacks[0]);  // the first step starts whole either way
  for (size_t s = 1; s < 3; ++s) {
    EXPECT_GT(w.h.cutbacks[s], 0);
    EXPECT_LT(a.h.cutbacks[s], w.h.cutbacks[s]);
  }
  EXPECT_LT(total(a.h.iterations), total(w.h.iterations));
  EXPECT_NEAR(last_force(a.h, "xmax")[0], last_force(w.h, "xmax")[0], 1e-8 * last_force(w.h, "xmax")[0]);
}

// A checkpoint whose carried state is out of range (a corrupt or hand-edited file) is refused by
// the name of the offending entry, not used (a negative bisection depth would be undefined).
TEST(Stepping, CheckpointWithBadCarriedStateIsRefusedByName) {
  const double L = 0.02;
  const Mesh mesh = box(CellType::hex8, Vec3(L, 0.01, 0.01), {2, 2, 2});
  const Boundary bc = uniaxial_bc(mesh, 0.1 * L);
  const RunOut r = ramped(mesh, bc, 2, 0.5, NewtonOptions{});
  const auto dir = std::filesystem::temp_directory_path() / ("mumodel_ckpt_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "c.h5").string();
  struct Case {
    CarriedState carried;
    std::string name;
  };
  std::vector<Case> cases(4);
  cases[0].carried.depth = 31;
  cases[0].name = "substep_depth";
  cases[1].carried.past.push(Eigen::VectorXd::Constant(r.u.size(), std::nan("")), 0.5, 3);
  cases[1].name = "state/increment";
  // An older increment with a non-positive span is named by its own dataset.
  cases[2].carried.past.push(r.u, -0.5, 3);
  cases[2].carried.past.push(r.u, 0.5, 3);
  cases[2].name = "state/increment_2";
  cases[3].carried.order = 6;
  cases[3].name = "predictor_order";
  for (const auto& c : cases) {
    write_checkpoint(path, mesh, bc, r.h, r.u, c.carried, "fp", Provenance{});
    History h;
    Eigen::VectorXd u;
    CarriedState back;
    try {
      read_checkpoint(path, "fp", h, u, back);
      ADD_FAILURE() << c.name << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("c.h5"), std::string::npos) << e.what();
    }
  }
  // In range, the same state comes back.
  CarriedState good;
  good.past.push(3 * r.u, 0.125, 3);
  good.past.push(2 * r.u, 0.25, 3);
  good.past.push(r.u, 0.5, 3);
  good.order = 2;
  good.depth = 2;
  write_checkpoint(path, mesh, bc, r.h, r.u, good, "fp", Provenance{});
  History h;
  Eigen::VectorXd u;
  CarriedState back;
  ASSERT_TRUE(read_checkpoint(path, "fp", h, u, back));
  EXPECT_EQ(back.depth, 2);
  EXPECT_EQ(back.order, 2);
  ASSERT_EQ(back.past.size(), 3u);
  EXPECT_EQ(back.past.spans, (std::vector<double>{0.5, 0.25, 0.125}));
  EXPECT_EQ(back.past.increments[0], r.u);
  EXPECT_EQ(back.past.increments[1], 2 * r.u);
  EXPECT_EQ(back.past.increments[2], 3 * r.u);
  std::filesystem::remove_all(dir);
}

// A checkpoint written by one process is read by each rank of a distributed run as its own rows,
// a block at a time. Every value names its row (node 10 a + component, cell 100 c + point), so
// a kept value shows where it came from: the owned nodes' dofs, the local part's cells' points
// for the preconditioner's activation (ghost cells too) and the owned cells of the snapshots.
TEST(Stepping, ResumedRankReadsTheRowsItOwns) {
  const Mesh mesh = box(CellType::hex8, Vec3(0.04, 0.01, 0.01), {6, 2, 2});
  const Patches patches = volume_patches(mesh, ElementOptions{});
  const Partition part = partition_patches(mesh, patches, 3);
  const int nq = 8;
  const auto n_dof = 3 * mesh.n_nodes();
  Eigen::VectorXd whole(n_dof);
  for (Eigen::Index i = 0; i < n_dof; ++i)
    whole[i] = 10.0 * static_cast<double>(i / 3) + static_cast<double>(i % 3);
  std::vector<double> points(static_cast<size_t>(mesh.n_cells()) * nq),
      cells(static_cast<size_t>(mesh.n_cells()));
  for (size_t e = 0; e < points.size(); ++e)
    points[e] = 100.0 * static_cast<double>(e / nq) + static_cast<double>(e % nq);
  for (size_t c = 0; c < cells.size(); ++c) cells[c] = 100.0 * static_cast<double>(c);
  History h;
  h.time = {1.0};
  h.mean_activation = {0.0};
  h.iterations = {1};
  h.cutbacks = {0};
  h.residual = {0.0};
  h.residual_offsets = {0, 0};
  h.snap_step = {0};
  h.snap_time = {1.0};
  h.snap_u = {std::vector<double>(whole.data(), whole.data() + n_dof)};
  h.snap_alpha = h.snap_J = h.snap_stretch = {cells};
  CarriedState c;
  c.past.push(2 * whole, 0.5, 3);
  c.preconditioner.valid = true;
  c.preconditioner.u = 3 * whole;
  c.preconditioner.alpha = points;
  const auto dir = std::filesystem::temp_directory_path() / ("mumodel_rows_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "c.h5").string();
  write_checkpoint(path, mesh, Boundary{}, h, whole, c, "fp", Provenance{});
  for (int r = 0; r < 3; ++r) {
    const LocalPart lp = local_part(mesh, patches, part, r);
    const LocalLayout lay = layout_of(lp, owned_by(part, patches, r));
    const KeptRows keep{&lay, mesh.n_nodes(), mesh.n_cells(), nq};
    History back;
    Eigen::VectorXd u;
    CarriedState cb;
    ASSERT_TRUE(read_checkpoint(path, "fp", back, u, cb, &keep));
    ASSERT_EQ(u.size(), lay.n_local_dofs());
    ASSERT_EQ(cb.past.size(), 1u);
    ASSERT_EQ(cb.preconditioner.alpha.size(), lay.cells.size() * nq);
    ASSERT_EQ(back.snap_J[0].size(), lay.own.cells.size());
    for (size_t i = 0; i < lay.own.nodes.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const double want = 10.0 * static_cast<double>(lay.own.nodes[i]) + k;
        const auto j = static_cast<Eigen::Index>(3 * i + k);
        EXPECT_EQ(u[j], want);
        EXPECT_EQ(cb.past.increments[0][j], 2 * want);
        EXPECT_EQ(cb.preconditioner.u[j], 3 * want);
        EXPECT_EQ(back.snap_u[0][static_cast<size_t>(j)], want);
      }
    for (size_t i = 0; i < lay.cells.size(); ++i)
      for (int q = 0; q < nq; ++q)
        EXPECT_EQ(cb.preconditioner.alpha[i * nq + q], 100.0 * static_cast<double>(lay.cells[i]) + q);
    for (size_t i = 0; i < lay.own.cells.size(); ++i) {
      EXPECT_EQ(back.snap_alpha[0][i], 100.0 * static_cast<double>(lay.own.cells[i]));
      EXPECT_EQ(back.snap_stretch[0][i], 100.0 * static_cast<double>(lay.own.cells[i]));
    }
  }
  // Another mesh's checkpoint: refused by the shape the rows are read against, naming the dataset.
  const LocalLayout lay0 = layout_of(local_part(mesh, patches, part, 0), owned_by(part, patches, 0));
  const KeptRows wrong{&lay0, mesh.n_nodes() + 1, mesh.n_cells(), nq};
  History back;
  Eigen::VectorXd u;
  CarriedState cb;
  try {
    read_checkpoint(path, "fp", back, u, cb, &wrong);
    ADD_FAILURE() << "a checkpoint of another mesh was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("snapshots/displacement"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}
