// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of fe-solve's core (Eqs. 1-7): the isometric musculotendon cuboid (40 x 10 x 10 mm,
// muscle-to-tendon ratio 2.5, both ends fixed), alpha = 1 ramped over 10 steps, hex8 F-bar at
// 8x2x2, 32x8x8 and 64x16x16 cells, in three modes: a double-precision factorisation per Newton
// system (direct), the reused double-precision factorisation (reuse) and the reused
// single-precision one (single, newton.factor_precision). Prints medians of wall time, the time in
// assembly, factorisation and solves, factorisations, iterations per step, GMRES iterations per
// solve, time per Newton iteration and peak memory (each run in its own process), the ratios of
// single to the other two, and the load average (the machine may be shared). Case "multibody": the
// cuboid with one tendon end replaced by a bone block (E 8 GPa, about 1e5 times the muscle's shear
// stiffness) at about 100,000 dofs ("multibody-30k": 31,752), the newton options of argument 4
// (default: the default solver) against the one-material solve of the same mesh.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "mumodel/geometry/box.hpp"
#include "mumodel/mechanics/activation.hpp"
#include "mumodel/mechanics/solver.hpp"
#include "process_tuning.hpp"

using namespace mumodel;
using json = nlohmann::json;
using namespace mumodel::mechanics;

struct Figures {
  double wall = 0, assembly = 0, factor = 0, solve = 0, per_iteration = 0, its_per_step = 0,
         krylov_per_solve = 0, force = 0;
  long dofs = 0, factorisations = 0;
};

struct Mode {
  const char* name;
  bool reuse;
  FactorPrecision precision;
};

// alpha ramped 0 -> peak over 10 steps of 0.1 s, and those steps' times.
static void ramp(Activity& act, std::vector<double>& times, double peak = 1.0) {
  act.kind = "constant";
  act.alpha.resize(11, 1);
  for (int i = 0; i <= 10; ++i) act.time.push_back(i / 10.0), act.alpha(i, 0) = peak * i / 10.0;
  for (int i = 1; i <= 10; ++i) times.push_back(i / 10.0);
}

// The figures of a finished run that started at t0 (reaction of set xmax).
static Figures figures(const Simulation& sim, const History& h, const Model& model,
                       std::chrono::steady_clock::time_point t0) {
  Figures f;
  f.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  long its = 0;
  for (int k : h.iterations) its += k;
  f.its_per_step = double(its) / double(h.n_steps());
  const auto& lin = sim.linear();
  f.assembly = sim.assembly_seconds;
  f.factor = lin.factor_seconds;
  f.solve = lin.solve_seconds;
  f.per_iteration = f.wall / double(std::max(1L, its));
  f.factorisations = lin.factorisations;
  f.krylov_per_solve = double(lin.krylov_iterations) / double(std::max(1L, lin.solves));
  f.dofs = model.n_dof();
  f.force = h.force.at("xmax")[3 * (h.n_steps() - 1)];
  return f;
}

// One run from the model's set-up to the last step, timed.
static Figures timed_run(const Mesh& mesh, const MaterialMap& mat, const Boundary& bc,
                         const ActivationField& field, const std::vector<double>& times,
                         const NewtonOptions& no, bool verbose) {
  OutputOptions oo;
  oo.every = 1000000;
  const auto t0 = std::chrono::steady_clock::now();
  Model model(mesh, mat, ElementOptions{});
  Simulation sim(model, bc, field, times, no, oo, !verbose, verbose);
  Eigen::VectorXd u;
  History h;
  sim.run(0, u, h, nullptr);
  return figures(sim, h, model, t0);
}

static Figures run_case(std::array<std::int64_t, 3> n, const Mode& mode, bool verbose,
                        const std::string& newton_json) {
  const double L = 0.04, W = 0.01;
  geometry::BoxSpec spec;
  spec.size = Vec3(L, W, W);
  spec.cells = n;
  spec.fields.regions = geometry::tendon_end_regions(spec, 2.5);
  const Mesh mesh = geometry::make_box(spec);
  Config mc = Config::empty();
  const MaterialMap mat = single_material(read_material(mc));
  Boundary bc;
  for (const char* s : {"xmin", "xmax"})
    for (int k = 0; k < 3; ++k) {
      DirichletBC d;
      d.set = s;
      d.nodes = mesh.node_sets.at(s);
      d.component = k;
      d.value = TimeTable{{0.0}, {0.0}};
      bc.dirichlet.push_back(d);
    }
  ReactionSet r;
  r.set = "xmax";
  r.nodes = mesh.node_sets.at("xmax");
  bc.reactions.push_back(r);
  Activity act;
  std::vector<double> times;
  ramp(act, times);
  const ActivationField field(mesh, nullptr, &act, false, 4.0, "", "");
  Config nc(json::parse(newton_json), "newton options");
  NewtonOptions no = read_newton(nc);
  no.krylov.reuse = mode.reuse;
  no.factor_precision = mode.precision;
  return timed_run(mesh, mat, bc, field, times, no, verbose);
}

// alpha ramped to 0.8, not 1: beyond 0.8 the muscle on the bone fails to converge at the corners
// of the rigid interface (Jacobians turn non-positive, 8 cut-backs at t 0.9, 53x13x13).
constexpr double kMultibodyPeak = 0.8;

// The muscle on its bone: the isometric cuboid of run_case (40 x 10 x 10 mm, tendon ends, both
// ends clamped, alpha ramped to kMultibodyPeak over 10 steps) at `n` hex8 cells (80x20x20: 107,163 dofs) with
// its xmin tendon replaced by bone (`bone` true: the muscle pulls on a bone clamped at xmin), or
// as it is (`bone` false: the one-material solve of the same mesh). Both deform and iterate, over
// the same steps (a clamped bar all muscle and uniformly activated stays at u = 0 and would not).
static Figures run_multibody(std::array<std::int64_t, 3> n, bool bone, bool verbose,
                             const std::string& newton_json) {
  geometry::BoxSpec spec;
  spec.size = Vec3(0.04, 0.01, 0.01);
  spec.cells = n;
  spec.fields.regions = geometry::tendon_end_regions(spec, 2.5);
  Mesh mesh = geometry::make_box(spec);
  Config mc = Config::empty();
  MaterialMap mat = single_material(read_material(mc));
  if (bone) {
    Config bc(json{{"E", 8.0e9}, {"nu", 0.3}}, "bone");
    mat.laws.push_back(read_bone(bc));
    mat.sets = {{"muscle"}, {"bone"}};
    mat.cell.assign(static_cast<size_t>(mesh.n_cells()), 0);
    for (std::int64_t c = 0; c < mesh.n_cells(); ++c)
      if (mesh.gamma(c) < 0.5 && mesh.map_point(c, std::array<double, 3>{0, 0, 0}.data())[0] < 0.02)
        mat.cell[static_cast<size_t>(c)] = 1;
  }
  Boundary bc;
  for (const char* s : {"xmin", "xmax"})
    for (int k = 0; k < 3; ++k)
      bc.dirichlet.push_back(DirichletBC{s, mesh.node_sets.at(s), k, TimeTable{{0.0}, {0.0}}});
  bc.reactions.push_back(ReactionSet{"xmax", mesh.node_sets.at("xmax"), Vec3::Zero()});
  Activity act;
  std::vector<double> times;
  ramp(act, times, kMultibodyPeak);
  const ActivationField field(mesh, nullptr, &act, false, 4.0, "", "");
  Config nc(json::parse(newton_json), "newton options");
  const NewtonOptions no = read_newton(nc);
  return timed_run(mesh, mat, bc, field, times, no, verbose);
}

// Runs `job` in a child process (its own peak memory) and returns its figures; false on failure.
static bool run_forked(const std::function<Figures()>& job, Figures& f, double& peak_mib) {
  int fd[2];
  if (pipe(fd) != 0) return false;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const Figures r = job();
    if (write(fd[1], &r, sizeof r) != static_cast<ssize_t>(sizeof r)) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  const bool ok = read(fd[0], &f, sizeof f) == static_cast<ssize_t>(sizeof f);
  close(fd[0]);
  int st = 0;
  struct rusage ru {};
  wait4(pid, &st, 0, &ru);
  peak_mib = ru.ru_maxrss / 1024.0;  // the child's resident high-water mark
  return ok && WIFEXITED(st) && WEXITSTATUS(st) == 0;
}

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

static double load_average() {
  double l[1] = {0};
  return getloadavg(l, 1) == 1 ? l[0] : -1;
}

int main(int argc, char** argv) {
  // bench_mechanics [runs] [case, e.g. 64x16x16, 64x16x16/single, multibody, multibody-30k or all]
  //                 [-v: fe-solve's Newton log on stderr, or -]
  //                 [newton options as JSON, e.g. '{"krylov_rtol": 1e-12}'; the mode sets reuse
  //                  and precision]
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const char* only = argc > 2 ? argv[2] : nullptr;
  const bool verbose = argc > 3 && std::string(argv[3]) == "-v";
  const std::string newton_json = argc > 4 ? argv[4] : "{}";
  mumodel::fe_solve::keep_freed_memory();
  try {
    Config nc(json::parse(newton_json), "newton options (argument 4)");
    read_newton(nc);
    nc.finish();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mechanics: %s\n", e.what());
    return 2;
  }
  const std::vector<std::array<std::int64_t, 3>> cases{{8, 2, 2}, {32, 8, 8}, {64, 16, 16}};
  const std::vector<Mode> modes{{"direct", false, FactorPrecision::double_precision},
                                {"reuse", true, FactorPrecision::double_precision},
                                {"single", true, FactorPrecision::single_precision}};
  std::printf(
      "bench_mechanics: isometric cuboid 40x10x10 mm, tendon ends, alpha ramp 0->1 in 10 steps, hex8 F-bar,"
      " %d runs each (medians); load average %.2f at the start\n",
      runs, load_average());
  std::printf("%-10s %-6s %7s %8s %10s %9s %8s %7s %9s %8s %8s %9s %8s %6s\n", "cells", "solves", "dofs",
              "wall_s", "assembly_s", "factor_s", "solve_s", "factors", "its/step", "gmres/it", "ms/it",
              "peak_MiB", "force_N", "load");
  for (const auto& n : cases) {
    char name[32];
    std::snprintf(name, sizeof name, "%lldx%lldx%lld", (long long)n[0], (long long)n[1], (long long)n[2]);
    std::vector<std::pair<std::string, std::array<double, 2>>> medians;  // mode -> wall, memory
    for (const Mode& m : modes) {
      // A case is "64x16x16", "64x16x16/single" or "all".
      const std::string full = std::string(name) + "/" + m.name;
      if (only && std::string(only) != "all" && std::string(only) != name && std::string(only) != full)
        continue;
      std::vector<Figures> fs;
      std::vector<double> mem, load;
      for (int r = 0; r < runs; ++r) {
        Figures f;
        double peak = 0;
        if (!run_forked([&] { return run_case(n, m, verbose, newton_json); }, f, peak)) {
          std::fprintf(stderr, "bench_mechanics: case %s failed\n", full.c_str());
          return 1;
        }
        fs.push_back(f);
        mem.push_back(peak);
        load.push_back(load_average());
      }
      const auto med = median;
      auto pick = [&](double Figures::*p) {
        std::vector<double> v;
        for (const auto& f : fs) v.push_back(f.*p);
        return med(v);
      };
      std::printf("%-10s %-6s %7ld %8.2f %10.2f %9.2f %8.2f %7ld %9.2f %8.1f %8.0f %9.1f %12.8f %6.2f\n",
                  name, m.name, fs[0].dofs, pick(&Figures::wall), pick(&Figures::assembly),
                  pick(&Figures::factor), pick(&Figures::solve), fs[0].factorisations,
                  pick(&Figures::its_per_step), pick(&Figures::krylov_per_solve),
                  1e3 * pick(&Figures::per_iteration), med(mem), pick(&Figures::force), med(load));
      std::fflush(stdout);
      medians.push_back({m.name, {pick(&Figures::wall), med(mem)}});
    }
    auto find = [&](const char* k) -> const std::array<double, 2>* {
      for (const auto& [mode, v] : medians)
        if (mode == k) return &v;
      return nullptr;
    };
    if (const auto* s = find("single"))
      for (const char* other : {"reuse", "direct"})
        if (const auto* o = find(other))
          std::printf("%-10s single/%-6s wall %.2f, peak memory %.2f\n", name, other, (*s)[0] / (*o)[0],
                      (*s)[1] / (*o)[1]);
  }
  // "multibody" at 80x20x20 (107,163 dofs), "multibody-30k" at 53x13x13 (31,752 dofs).
  const std::string which = only ? only : "all";
  if (which == "multibody" || which == "multibody-30k" || which == "all") {
    const std::array<std::int64_t, 3> mb_cells = which == "multibody-30k"
                                                     ? std::array<std::int64_t, 3>{53, 13, 13}
                                                     : std::array<std::int64_t, 3>{80, 20, 20};
    // Alternating runs, so that a change in the machine's load falls on both alike.
    std::vector<double> wall[2], its[2], mem[2], factors[2], gmres[2], t_asm[2], t_fac[2], t_sol[2];
    long dofs = 0;
    for (int r = 0; r < runs; ++r)
      for (int bone = 1; bone >= 0; --bone) {
        Figures f;
        double peak = 0;
        if (!run_forked([&] { return run_multibody(mb_cells, bone != 0, verbose, newton_json); }, f, peak)) {
          std::fprintf(stderr, "bench_mechanics: case multibody failed\n");
          return 1;
        }
        wall[bone].push_back(f.wall), its[bone].push_back(f.its_per_step), mem[bone].push_back(peak);
        factors[bone].push_back(double(f.factorisations)), gmres[bone].push_back(f.krylov_per_solve);
        t_asm[bone].push_back(f.assembly), t_fac[bone].push_back(f.factor), t_sol[bone].push_back(f.solve);
        dofs = f.dofs;
      }
    std::printf(
        "multibody %ldx%ldx%ld (%ld dofs), muscle on a bone block (E 8 GPa) against muscle on tendon, "
        "newton %s, %d runs (medians):\n",
        long(mb_cells[0]), long(mb_cells[1]), long(mb_cells[2]), dofs, newton_json.c_str(), runs);
    for (int bone = 1; bone >= 0; --bone)
      std::printf(
          "  %-13s wall %8.2f s, %5.2f Newton iterations per step, %3.0f factorisations, %5.1f GMRES "
          "iterations per solve (assembly %.2f s, factorisation %.2f s, solves %.2f s), peak %8.1f MiB\n",
          bone ? "muscle + bone" : "muscle + tendon", median(wall[bone]), median(its[bone]),
          median(factors[bone]), median(gmres[bone]), median(t_asm[bone]), median(t_fac[bone]),
          median(t_sol[bone]), median(mem[bone]));
    std::printf("  two materials / one material: wall %.2f (target at most 1.5)\n",
                median(wall[1]) / median(wall[0]));
  }
  return 0;
}
