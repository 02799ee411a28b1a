// SPDX-License-Identifier: GPL-3.0-or-later
// The fe-solve driver: validate every input before any output, run with checkpoints every N
// steps, stop cleanly on SIGINT/SIGTERM (checkpoint kept, no result), resume bit-identically.
#include "mumodel/mechanics/fe_solve.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <numeric>
#include <optional>

#include "mumodel/activity.hpp"
#include "mumodel/artefact.hpp"
#include "mumodel/checkpoint.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/kappa.hpp"
#include "mumodel/kernel.hpp"
#include "mumodel/mechanics/failure_report.hpp"
#include "mumodel/mechanics/material_map.hpp"
#include "mumodel/mechanics/newton_system.hpp"
#include "mumodel/mechanics/parallel_options.hpp"
#include "mumodel/mechanics/partition.hpp"
#include "mumodel/mechanics/result.hpp"
#include "mumodel/mechanics/unit_fractions.hpp"
#include "mumodel/mesh.hpp"
#include "mumodel/progress.hpp"
#include "mumodel/xdmf.hpp"

namespace mumodel::mechanics {
namespace {

const std::vector<std::pair<std::string, TimeGrid>> kTimeGrids = {{"activity", TimeGrid::activity},
                                                                  {"uniform", TimeGrid::uniform}};
const std::vector<std::pair<std::string, bool>> kVtkFormats = {{"binary", true}, {"ascii", false}};

}  // namespace

SolverConfig read_solver_config(Config& cfg) {
  const SolverConfig d;  // the defaults
  SolverConfig s;
  Config t = cfg.child("time");
  s.grid =
      t.choice("grid", d.grid, kTimeGrids,
               "time steps: the activity's own time grid (every `stride`-th sample) or uniform steps of dt");
  s.stride =
      t.integer("stride", d.stride, 1, 1000000, "use every stride-th activity sample (a coarser grid)");
  s.dt = t.number("dt", d.dt, Range::positive(), "s", "step of the uniform grid");
  s.t_start = t.number("t_start", d.t_start, Range::any(), "s", "first time of the uniform grid");
  s.t_end =
      t.number_optional("t_end", Range::any(), "s", "last time (default: the activity's last time, or 1 s)");
  Config a = cfg.child("activation");
  s.propagate = a.boolean(
      "propagate", d.propagate,
      "delay unit i by arc distance from its junction / conduction_velocity (needs kappa arc_distance)");
  s.velocity = a.number("conduction_velocity", d.velocity, Range::positive(), "m/s",
                        "action-potential conduction velocity");
  Config n = cfg.child("newton");
  s.newton = read_newton(n);
  Config p = cfg.child("parallel");
  s.parallel = read_parallel(p);
  Config e = cfg.child("element");
  s.element.volumetric =
      e.choice("volumetric", d.element.volumetric, kVolumetrics,
               "fbar: F-bar mean dilatation (hex8) / F-bar patches (tet4); standard: plain F (locks)");
  s.element.hex_patch =
      e.choice("hex_patch", d.element.hex_patch, kHexPatches,
               "hex8 F-bar patch: cell (Q1-P0 mean dilatation) or 2x2x2 (the 8 cells around a node)");
  s.element.tet_patch_size = static_cast<int>(e.integer("tet_patch_size", d.element.tet_patch_size, 1, 64,
                                                        "tet4 cells per F-bar patch (1: no patches)"));
  s.element.threads = static_cast<int>(cfg.integer(
      "threads", d.element.threads, 1, 256,
      "assembly threads (results do not depend on it); under mpirun per rank, at most cores / ranks"));
  Config o = cfg.child("output");
  s.output.every = static_cast<int>(o.integer("every", d.output.every, 1, 100000000,
                                              "keep the displacement field every N steps (and the last)"));
  s.xdmf = o.boolean("xdmf", d.xdmf,
                     "write <out>.xdmf: ParaView opens result.h5 through it (no copy of the data)");
  s.failure = o.boolean(
      "failure", d.failure,
      "when a step does not converge (exit 1): write <out>.failure.h5 and .xdmf, the last converged state "
      "and the failing Newton iterate with per-cell J_min, quality, alpha_m, fibre stretch and per-node "
      "residual and Newton update (a successful run removes an earlier one)");
  s.unit_fractions = o.boolean("unit_fractions", d.unit_fractions,
                               "with --kappa: write fields/unit_fraction (each unit's kappa_i, its volume "
                               "fraction in [0, 1], as cell means; n_cells x n_units float64, once), which "
                               "the XDMF file shows as the cell arrays kappa_<unit>");
  s.vtk = o.boolean("vtk", d.vtk,
                    "write <out>.pvd with one .vtu per kept step in <out>.vtu/ (a copy of the fields)");
  s.vtk_binary = o.choice("vtk_format", d.vtk_binary, kVtkFormats,
                          "the .vtu arrays: binary (base64, VTK's inline form) or ascii (text)");
  s.csv = o.boolean("csv", d.csv, "write <out>.forces.csv (reaction force and moment per set per step)");
  Config c = cfg.child("checkpoint");
  s.checkpoint_every =
      c.integer("every", d.checkpoint_every, 0, 100000000, "write a checkpoint every N steps (0: never)");
  s.checkpoint_path =
      c.string("path", d.checkpoint_path, {}, "checkpoint file (default <out>.checkpoint.h5)");
  s.kappa_tol =
      cfg.number("kappa_tolerance", d.kappa_tol, Range::positive(), "1",
                 "kappa points must match the quadrature points within this fraction of the mesh size");
  return s;
}

namespace {

std::vector<double> time_grid(const SolverConfig& s, const std::vector<double>* act_time) {
  std::vector<double> t;
  if (s.grid == TimeGrid::activity) {
    require_input(
        act_time != nullptr,
        "time.grid is 'activity' but no --activity or --activation was given (use time.grid 'uniform')");
    const auto& T = *act_time;
    const double end = s.t_end.value_or(T.back());
    for (size_t i = 0; i < T.size() && T[i] <= end; i += static_cast<size_t>(s.stride)) t.push_back(T[i]);
    if (!t.empty() && t.back() < std::min(end, T.back())) {
      // The last sample is always a step, so the run ends where the activity (or t_end) does.
      size_t last = T.size() - 1;
      while (last > 0 && T[last] > end) --last;
      if (T[last] > t.back()) t.push_back(T[last]);
    }
  } else {
    const double end = s.t_end.value_or(1.0);
    require_input(end >= s.t_start, "time.t_end must not be before time.t_start");
    const long long n = static_cast<long long>(std::llround((end - s.t_start) / s.dt));
    require_input(n < 100000000, "time: more than 1e8 steps");
    for (long long i = 0; i <= n; ++i) t.push_back(s.t_start + s.dt * static_cast<double>(i));
  }
  require_input(!t.empty(), "time: no time steps (t_end before the first activity sample?)");
  return t;
}

// Work rank 0 does alone between collective calls: a failure there is held until finish(),
// where every rank learns of it, as the others would otherwise wait for rank 0 in the next
// collective call.
class OnRoot {
 public:
  explicit OnRoot(const NewtonSystem& sys) : sys_(sys) {}
  template <class Work>
  void operator()(Work&& work) {
    if (sys_.is_root() && !err_) try {
        work();
      } catch (...) {
        err_ = std::current_exception();
      }
  }
  void finish(const char* what) {
    if (sys_.any(err_ != nullptr)) {
      if (err_) std::rethrow_exception(err_);
      throw RuntimeError(std::string("rank 0 could not write ") + what + " (see its message)");
    }
  }

 private:
  const NewtonSystem& sys_;
  std::exception_ptr err_;
};

// An artefact: written collectively by every rank when the system is distributed (the MPI
// build: each rank its rows, failures agreed by the writer), otherwise by rank 0 alone.
template <class Write>
void write_artefact(const NewtonSystem& sys, const char* what, Write&& write) {
  if (sys.layout().distributed) return write(&sys.layout());
  OnRoot root(sys);
  root([&] { write(nullptr); });
  root.finish(what);
}

// The ParaView views, written by rank 0; each kept step is gathered to it in turn (collective).
void write_views(const NewtonSystem& sys, const std::string& stem, const Mesh& mesh, const History& h,
                 bool binary) {
  OnRoot root(sys);
  std::optional<PvdWriter> pvd;
  root([&] { pvd.emplace(stem + ".pvd", mesh, binary); });
  for (size_t k = 0; k < h.snap_step.size(); ++k) {
    const auto u = sys.gather(h.snap_u[k], 3, false), alpha = sys.gather(h.snap_alpha[k], 1, true),
               J = sys.gather(h.snap_J[k], 1, true), stretch = sys.gather(h.snap_stretch[k], 1, true);
    root([&] { pvd->step(h.snap_step[k], h.snap_time[k], u, alpha, J, stretch); });
  }
  root([&] { pvd->commit(); });
  root.finish("the views");
}

}  // namespace

void print_fe_solve_defaults(std::ostream& os, const Config& config, DefaultsFormat format) {
  Config m = Config::empty();
  read_material(m);
  declare_materials(m);
  // The empty BC file of the empty mesh declares every key of the --bc file.
  Config b = Config::empty();
  read_boundary(b, Mesh{});
  print_defaults(os, {{"config", &config}, {"material", &m}, {"boundary", &b}}, format);
}

void print_fe_solve_defaults(std::ostream& os, DefaultsFormat format) {
  Config c = Config::empty();
  read_solver_config(c);
  print_fe_solve_defaults(os, c, format);
}

void run_fe_solve(RunContext& ctx, const SolverConfig& sc, const FeSolveRun& run) {
  // 1. Every input is read and checked before anything is written (the solver config and -o
  // were, by the tool kernel).
  const FeSolveFiles& a = run.files;
  const std::string& output = ctx.output();
  Config mcfg = a.material.empty() ? Config::empty("<default material>") : Config::from_file(a.material);
  const Mesh mesh = read_mesh(a.mesh);
  const MaterialMap mat = read_materials(mcfg, mesh);
  mcfg.finish();
  Config bcfg = Config::from_file(a.bc);
  const Boundary bc = read_boundary(bcfg, mesh);
  require_input(!bc.dirichlet.empty() || !bc.sliding.empty(),
                a.bc + ": no 'fixed', 'prescribed' or 'sliding' sets (the problem has rigid-body modes)");
  // kappa's header now, its points (those of this process's cells) once the system says which.
  std::optional<KappaReader> kappa_file;
  std::optional<Activity> activity;
  if (!a.kappa.empty()) {
    kappa_file.emplace(a.kappa);
    check_kappa_header(kappa_file->header(), kappa_file->n_points(), mesh, a.kappa);
  }
  if (!a.activity.empty()) activity = read_activity(a.activity);
  std::optional<PointActivation> given;
  if (!a.activation.empty()) {
    require_input(a.kappa.empty() && a.activity.empty(),
                  "--activation replaces --kappa and --activity; give either it or them");
    require_input(
        !sc.propagate,
        a.activation + ": activation.propagate delays unit activities, which --activation has none of");
    given = read_point_activation(a.activation);
    check_point_activation(*given, mesh, a.activation, sc.kappa_tol);
  }
  check_activation_inputs(kappa_file ? &kappa_file->header() : nullptr,
                          kappa_file && kappa_file->has_arc_distance(), activity ? &*activity : nullptr,
                          sc.propagate, a.kappa, a.activity);
  const std::vector<double> times = time_grid(sc, given      ? &given->time
                                                  : activity ? &activity->time
                                                             : nullptr);
  // One process: the whole mesh's Model; under mpirun (the MPI build): this rank's patches.
  std::unique_ptr<NewtonSystem> system =
      make_newton_system(mesh, mat, sc.element, bc, sc.newton, sc.parallel);
  NewtonSystem& sys = *system;
  const bool root = sys.is_root();
  // Every process reads and checks the whole kappa (so a bad one is refused by all alike) and
  // keeps its own cells' points.
  std::optional<Kappa> kappa;
  if (kappa_file) kappa = kappa_file->read(&sys.layout().cells, KappaPoints(mesh, a.kappa, sc.kappa_tol));
  kappa_file.reset();
  const ActivationField field =
      given ? ActivationField(mesh, sys.layout().cells, *given)
            : ActivationField(mesh, static_cast<std::int64_t>(sys.layout().cells.size()),
                              kappa ? &*kappa : nullptr, activity ? &*activity : nullptr, sc.propagate,
                              sc.velocity, a.kappa, a.activity);

  json params{
      {"config", ctx.config().effective()}, {"material", mcfg.effective()}, {"boundary", bcfg.effective()}};
  if (!mat.single()) params["material_of_set"] = mat.by_set();
  for (const std::string& p :
       {a.mesh, a.kappa, a.activity, a.activation, a.material, a.bc, ctx.options().config})
    if (!p.empty()) ctx.add_input(p);
  Provenance prov = ctx.provenance(params);
  const std::string fingerprint = ctx.fingerprint(params, false);
  const std::string stem = ctx.output_stem();
  const std::string ckpt = ctx.checkpoint_path(sc.checkpoint_path);

  History h;
  Eigen::VectorXd u;
  CarriedState carried;
  size_t first = 0;
  if (run.resume) {
    // A distributed run reads its own rows (the reader checks the shapes against the mesh).
    const LocalLayout& lay = sys.layout();
    const KeptRows keep{&lay, mesh.n_nodes(), mesh.n_cells(), sys.n_qp()};
    if (!read_checkpoint(ckpt, fingerprint, h, u, carried, lay.distributed ? &keep : nullptr))
      throw InputError(ckpt + ": no checkpoint to resume from (run without --resume)");
    first = h.n_steps();
    const size_t n_points = lay.cells.size() * static_cast<size_t>(sys.n_qp());
    const auto fits = [&](const std::vector<std::vector<double>>& snaps, size_t n) {
      return std::all_of(snaps.begin(), snaps.end(),
                         [n](const std::vector<double>& s) { return s.size() == n; });
    };
    const size_t n_cells = lay.own.cells.size();
    require_input(u.size() == sys.n_local() && first <= times.size() &&
                      (!carried.preconditioner.valid || carried.preconditioner.alpha.size() == n_points) &&
                      fits(h.snap_u, static_cast<size_t>(sys.n_local())) && fits(h.snap_alpha, n_cells) &&
                      fits(h.snap_J, n_cells) && fits(h.snap_stretch, n_cells),
                  ckpt + ": checkpoint does not fit this mesh");
    if (root) ctx.message("fe-solve: resuming after step " + std::to_string(first));
  }

  // 2. Run; SIGINT/SIGTERM only set a flag that is looked at between steps.
  const std::atomic<int>& stop_flag = ctx.stop();

  const bool quiet = ctx.quiet() || !root;
  Simulation sim(std::move(system), mesh, bc, field, times, sc.newton, sc.output, quiet, run.verbose);
  // The run continues with the factorisation it had, so that it is the uninterrupted run's bytes.
  if (!sim.restore(carried))
    throw RuntimeError(ckpt + ": the checkpoint's preconditioner tangent could not be factorised");
  auto after = [&](size_t step, const Eigen::VectorXd& state, const History& hist) {
    // A signal to one rank stops every rank after the same step.
    const int sig = stop_flag.load();
    const bool stop = sys.any(sig != 0);
    const bool due = sc.checkpoint_every > 0 && (step + 1) % static_cast<size_t>(sc.checkpoint_every) == 0;
    if ((due || stop) && sc.checkpoint_every > 0 && step + 1 < times.size())
      write_artefact(sys, "the checkpoint", [&](const LocalLayout* lay) {
        write_checkpoint(ckpt, mesh, bc, hist, state, sim.carried(), fingerprint, prov, lay);
      });
    if (stop)
      throw RuntimeError(std::string("stopped by ") +
                         (sig == SIGINT ? "SIGINT"
                          : sig         ? "SIGTERM"
                                        : "a signal to another rank") +
                         " after step " + std::to_string(step + 1) + "; " +
                         (sc.checkpoint_every > 0 ? "checkpoint " + ckpt + " kept, rerun with --resume"
                                                  : "no checkpoint (checkpoint.every is 0)") +
                         "; no result written");
  };
  const std::string failure = failure_path_for(stem);
  if (sc.failure)
    sim.on_failure([&](const FailedStep& f) -> std::string {
      try {
        const std::string line = write_failure(failure, sys, mesh, f, prov);
        if (!root) return {};
        write_xdmf(xdmf_path_for(failure), xdmf_grid_of(failure));
        return line + "; the last converged state and the failing iterate are in " + failure +
               " (ParaView: " + xdmf_path_for(failure) + ")";
      } catch (const std::exception& e) {
        return std::string("no failure diagnostics written (") + e.what() + ")";
      }
    });
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(first, u, h, after);
  // How it solved goes with the result, what it did to the summary; every rank takes part.
  prov.parameters["run"] = sys.describe();
  const json done = sys.counters();
  if (!quiet) {
    const json& r = prov.parameters["run"];
    const std::string package =
        r.contains("factor_package") ? " (" + r.value("factor_package", "") + ")" : "";
    const std::string how = r.contains("pc") ? r.value("ksp", "") + " + " + r.value("pc", "") + package
                                             : r.value("linear_solver", "");
    std::fprintf(
        stderr,
        "fe-solve: %ld Newton iterations, %ld linear solves (%ld Krylov iterations), %ld factorisations or "
        "preconditioner set-ups, %ld chord steps; %s on %d rank(s); %.1f s; peak memory %.0f MiB per rank\n",
        std::accumulate(h.iterations.begin(), h.iterations.end(), 0L), done.value("linear_solves", 0L),
        done.value("krylov_iterations", 0L), done.value("factorisations", 0L), sim.chord_steps, how.c_str(),
        r.value("ranks", 1), seconds_since(t0), done.value("peak_memory_mib_per_rank", 0.0));
  }
  // 3. Outputs: the views first (rank 0), the result artefact last (collective on N ranks); then
  // the checkpoint is obsolete.
  if (sc.vtk) {
    const auto t_views = std::chrono::steady_clock::now();
    write_views(sys, stem, mesh, h, sc.vtk_binary);
    if (run.verbose && !quiet)
      std::fprintf(stderr, "fe-solve: %s.pvd written in %.3f s\n", stem.c_str(), seconds_since(t_views));
  }
  if (sc.csv && !bc.reactions.empty()) {
    OnRoot csv(sys);
    csv([&] { write_reaction_csv(stem + ".forces.csv", h); });
    csv.finish("the forces");
  }
  const auto t_write = std::chrono::steady_clock::now();
  // The owned cells' rows, as the snapshots hold them (kappa and the volumes cover the layout's cells).
  std::optional<UnitFractions> fractions;
  if (sc.unit_fractions && kappa)
    fractions = cell_unit_fractions(*kappa, sys.point_volumes(), sys.layout().owned_at);
  write_artefact(sys, "the result", [&](const LocalLayout* lay) {
    write_result(output, mesh, bc, h, prov, lay ? &lay->own : nullptr, fractions ? &*fractions : nullptr);
  });
  if (run.verbose && !quiet)
    std::fprintf(
        stderr, "fe-solve: %s written in %.3f s (%s)\n", output.c_str(), seconds_since(t_write),
        sys.layout().distributed ? "parallel HDF5, collective writes of every rank's rows" : "one process");
  if (sc.xdmf) {
    // After the collective write: rank 0 alone writes the small XML that points into result.h5.
    const auto t_xdmf = std::chrono::steady_clock::now();
    OnRoot x(sys);
    x([&] { write_xdmf(stem + ".xdmf", xdmf_grid_of(output)); });
    x.finish("the XDMF file");
    if (run.verbose && !quiet)
      std::fprintf(stderr, "fe-solve: %s.xdmf written in %.4f s\n", stem.c_str(), seconds_since(t_xdmf));
  }
  if (!root) return;
  std::error_code ec;
  std::filesystem::remove(ckpt, ec);
  // A failure report of an earlier run of this output would describe another run.
  std::filesystem::remove(failure, ec);
  std::filesystem::remove(xdmf_path_for(failure), ec);
}

}  // namespace mumodel::mechanics
