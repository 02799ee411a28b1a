// SPDX-License-Identifier: GPL-3.0-or-later
// Every fibre scaffold as a monodomain fibre (Sect. 2.3.2) and the nearest-point voting of
// Eq. 13 that carries its activation A2 / A2max (Eq. 15), at the scaffold's own points as kappa
// votes them (or at every node), to fe-solve's quadrature points.
#include "mumodel/activity/fibres.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "mumodel/activity/pool.hpp"
#include "mumodel/elements.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/kdtree.hpp"
#include "mumodel/progress.hpp"

namespace mumodel::activity {

namespace {
std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}
}  // namespace

const std::vector<std::pair<std::string, Stimulation>> kStimulations = {
    {"central", Stimulation::central}, {"instantaneous", Stimulation::instantaneous}};
const std::vector<std::pair<std::string, Voters>> kVoters = {{"scaffold", Voters::scaffold},
                                                             {"nodes", Voters::nodes}};

FibreSettings read_fibre_settings(Config c, const UnitModel& model) {
  const FibreSettings d;  // the defaults
  FibreSettings f;
  MonodomainParams& m = f.mono;
  const std::string src = "Heidlauf and Roehrle 2014; Schmid et al. 2019 (docs/parameters.md)";
  m.surface_to_volume =
      c.number("surface_to_volume", d.mono.surface_to_volume, Range::positive(), "1/m",
               "A_m, membrane surface per fibre volume: 500 /cm, 2 / r for r = 40 um (" + src + ")");
  m.capacitance =
      c.number("capacitance", d.mono.capacitance, Range::positive(), "F/m^2", "C_m, 1 uF/cm^2 (" + src + ")");
  m.conductivity = c.number("conductivity", d.mono.conductivity, Range::positive(), "S/m",
                            "sigma, intracellular conductivity along the fibre, 3.828 mS/cm (" + src + ")");
  m.dx = c.number("dx", d.mono.dx, Range::positive(), "m",
                  "node spacing along a fibre (each fibre: the nearest that divides it)");
  m.dt = c.number("dt", d.mono.dt, Range::positive(), "s",
                  "largest splitting step (each output interval: equal steps)");
  m.splitting = c.choice("splitting", d.mono.splitting, kSplittings,
                         "operator splitting: strang (second order) or godunov (first order)");
  m.diffusion = c.choice("diffusion", d.mono.diffusion, kDiffusions,
                         "implicit diffusion step (tridiagonal solve per fibre)");
  m.arrival_threshold =
      c.number("arrival_threshold", d.mono.arrival_threshold, Range::closed(0.0, 1.0), "1",
               "u at which an action potential counts as arrived at a node (speed measurement)");
  const double dt_max = max_stable_dt(model, m);
  if (m.dt > dt_max)
    c.fail("dt", "at most " + num(dt_max) +
                     " s: the cell step (classical Runge-Kutta) holds h * rho <= " + num(kRk4StabilityLimit) +
                     " with the membrane's stiffness rho = " + num(membrane_stiffness(model.membrane)) +
                     " 1/s");
  f.stimulation = c.choice(
      "stimulation", d.stimulation, kStimulations,
      "discharge current at the innervation zone (central) or at every node at once (instantaneous)");
  f.junction_offset =
      c.number("junction_offset", d.junction_offset, Range::any(), "m",
               "innervation zone along the fibre from its seed point (the scaffold's middle)");
  f.zone_width =
      c.number("zone_width", d.zone_width, Range::at_least(0.0), "m",
               "length of fibre around the innervation zone that receives the current (at least one node)");
  f.fill_empty =
      c.boolean("fill_empty", d.fill_empty,
                "quadrature points without a voter take the value of the nearest point that has some");
  f.voters =
      c.choice("voters", d.voters, kVoters,
               "who votes for the quadrature points (Eq. 13): the scaffold's own points, as homogenise's "
               "micro points (the fibre's activation interpolated there), or every fibre node");
  f.per_unit = static_cast<int>(c.integer(
      "per_unit", d.per_unit, 0, 1000000,
      "fibres per motor unit that run the monodomain equation (0: all); the others copy the simulated "
      "fibre of their unit nearest in length, at the same arc distance from the innervation zone"));
  f.threads = static_cast<int>(
      c.integer("threads", d.threads, 1, 256, "worker threads (results do not depend on it)"));
  return f;
}

std::vector<FibreGeometry> fibre_geometry(const Scaffolds& sc, const Innervation& inv, const FibreSettings& f,
                                          const std::string& path) {
  std::vector<FibreGeometry> out;
  for (std::int64_t k = 0; k < sc.size(); ++k) {
    const int unit = inv.unit[static_cast<size_t>(k)];
    if (unit < 0) continue;
    const std::int64_t a = sc.offsets[k], b = sc.offsets[k + 1];
    std::vector<double> s(static_cast<size_t>(b - a), 0.0);
    for (std::int64_t p = a + 1; p < b; ++p)
      s[p - a] = s[p - a - 1] + (sc.points.row(p) - sc.points.row(p - 1)).norm();
    const double L = s.back();
    const std::string name = path + ": scaffold " + std::to_string(k);
    require_input(L > 0.0 && f.mono.dx <= L, name + " is " + num(L) + " m long, shorter than fibres.dx = " +
                                                 num(f.mono.dx) + " m (give a smaller fibres.dx)");
    FibreGeometry g;
    g.scaffold = k;
    g.unit = unit;
    g.junction = s[static_cast<size_t>(sc.seed_index[k])] + f.junction_offset;
    require_input(g.junction >= 0.0 && g.junction <= L,
                  name + ": the innervation zone (fibres.junction_offset = " + num(f.junction_offset) +
                      " m from the seed) lies off the fibre, whose arc runs from " +
                      num(-s[sc.seed_index[k]]) + " to " + num(L - s[sc.seed_index[k]]) +
                      " m around the seed");
    const int n = static_cast<int>(std::lround(L / f.mono.dx)) + 1;
    g.spacing = L / (n - 1);
    g.nodes.resize(n, 3);
    g.arc.resize(static_cast<size_t>(n));
    size_t seg = 0;
    for (int i = 0; i < n; ++i) {
      const double si = i == n - 1 ? L : g.spacing * i;
      while (seg + 2 < s.size() && s[seg + 1] < si) ++seg;
      const double len = s[seg + 1] - s[seg];
      const double w = len > 0.0 ? std::clamp((si - s[seg]) / len, 0.0, 1.0) : 0.0;
      g.nodes.row(i) = (1.0 - w) * sc.points.row(a + static_cast<std::int64_t>(seg)) +
                       w * sc.points.row(a + static_cast<std::int64_t>(seg) + 1);
      g.arc[i] = si;
    }
    g.points = sc.points.middleRows(a, b - a);
    g.point_arc = std::move(s);
    g.stimulated.assign(static_cast<size_t>(n), f.stimulation == Stimulation::instantaneous ? 1 : 0);
    if (f.stimulation == Stimulation::central) {
      for (int i = 0; i < n; ++i)
        if (std::fabs(g.arc[i] - g.junction) <= 0.5 * f.zone_width) g.stimulated[i] = 1;
      g.stimulated[static_cast<size_t>(std::clamp<long>(std::lround(g.junction / g.spacing), 0, n - 1))] = 1;
    }
    out.push_back(std::move(g));
  }
  return out;
}

double value_at_arc(const FibreGeometry& g, const double* v, double s) {
  const std::size_t n = g.arc.size();
  if (n < 2) return v[0];
  s = std::clamp(s, 0.0, g.arc.back());
  const std::size_t j = std::min(n - 2, static_cast<std::size_t>(s / g.spacing));
  const double w = std::clamp((s - g.arc[j]) / g.spacing, 0.0, 1.0);
  return v[j] + w * (v[j + 1] - v[j]);
}

NodeVoting::NodeVoting(const MatX3& points, const MatX3& voters, bool fill_empty) {
  const KdTree tree(points);
  const auto np = static_cast<size_t>(points.rows());
  target_.resize(static_cast<size_t>(voters.rows()));
  count_.assign(np, 0);
  for (Eigen::Index i = 0; i < voters.rows(); ++i) {
    target_[i] = static_cast<std::int64_t>(tree.nearest(voters.row(i).transpose()));
    ++count_[static_cast<size_t>(target_[i])];
  }
  donor_.assign(np, -1);
  std::vector<std::int64_t> voted;
  for (size_t e = 0; e < np; ++e)
    if (count_[e] > 0) {
      donor_[e] = static_cast<std::int64_t>(e);
      voted.push_back(static_cast<std::int64_t>(e));
    }
  empty_ = static_cast<std::int64_t>(np - voted.size());
  if (fill_empty && empty_ > 0 && !voted.empty()) {
    MatX3 vp(static_cast<Eigen::Index>(voted.size()), 3);
    for (size_t j = 0; j < voted.size(); ++j) vp.row(static_cast<Eigen::Index>(j)) = points.row(voted[j]);
    const KdTree donors(vp);
    for (size_t e = 0; e < np; ++e)
      if (count_[e] == 0)
        donor_[e] = voted[donors.nearest(points.row(static_cast<Eigen::Index>(e)).transpose())];
  }
}

std::vector<double> NodeVoting::finish(const std::vector<double>& sums) const {
  std::vector<double> v(count_.size(), 0.0);
  for (size_t e = 0; e < v.size(); ++e)
    if (donor_[e] >= 0)
      v[e] =
          sums[static_cast<size_t>(donor_[e])] / static_cast<double>(count_[static_cast<size_t>(donor_[e])]);
  return v;
}

std::vector<double> NodeVoting::map(const std::vector<double>& node_values) const {
  std::vector<double> sums(count_.size(), 0.0);
  for (size_t i = 0; i < node_values.size(); ++i) sums[static_cast<size_t>(target_[i])] += node_values[i];
  return finish(sums);
}

double front_speed(const std::vector<double>& arc, const std::vector<double>& arrival, double junction,
                   double margin) {
  double st = 0, ss = 0, stt = 0, sts = 0;
  int n = 0;
  const double end = arc.back();
  for (size_t i = 0; i < arc.size(); ++i) {
    if (arrival[i] < 0.0 || arc[i] < junction + margin || arc[i] > end - margin) continue;
    st += arrival[i];
    ss += arc[i];
    stt += arrival[i] * arrival[i];
    sts += arrival[i] * arc[i];
    ++n;
  }
  if (n < 2) return 0.0;
  const double den = n * stt - st * st;
  return den > 0.0 ? (n * sts - st * ss) / den : 0.0;
}

std::vector<std::size_t> representative_fibres(const std::vector<FibreGeometry>& fibres, int per_unit,
                                               const std::vector<int>& part) {
  std::vector<std::size_t> source(fibres.size());
  for (std::size_t k = 0; k < fibres.size(); ++k) source[k] = k;
  if (per_unit <= 0) return source;
  std::map<std::pair<int, int>, std::vector<std::size_t>> of_unit;
  for (std::size_t k = 0; k < fibres.size(); ++k)
    of_unit[{part.empty() ? 0 : part[k], fibres[k].unit}].push_back(k);
  auto length = [&](std::size_t k) { return fibres[k].arc.back(); };
  for (auto& [unit, members] : of_unit) {
    const std::size_t m = members.size(), n = static_cast<std::size_t>(per_unit);
    if (m <= n) continue;
    std::vector<std::size_t> sorted = members;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [&](std::size_t a, std::size_t b) { return length(a) < length(b); });
    std::vector<std::size_t> chosen;
    for (std::size_t j = 0; j < n; ++j) chosen.push_back(sorted[(2 * j + 1) * m / (2 * n)]);
    for (std::size_t k : members) {
      std::size_t best = chosen.front();
      for (std::size_t c : chosen)
        if (std::fabs(length(c) - length(k)) < std::fabs(length(best) - length(k)) ||
            (std::fabs(length(c) - length(k)) == std::fabs(length(best) - length(k)) && c < best))
          best = c;
      source[k] = best;
    }
  }
  return source;
}

void copy_along_arc(const FibreGeometry& src, const double* sv, const FibreGeometry& dst, double* dv) {
  for (std::size_t i = 0; i < dst.arc.size(); ++i)
    dv[i] = value_at_arc(src, sv, src.junction + (dst.arc[i] - dst.junction));
}

std::vector<std::string> cell_set_list(const std::string& list, const std::string& option) {
  std::vector<std::string> names;
  if (list.empty()) return names;
  size_t at = 0;
  while (true) {
    const size_t comma = list.find(',', at);
    names.push_back(list.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    require_input(!names.back().empty(),
                  option + ": '" + list + "' is not a comma-separated list of cell sets");
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return names;
}

namespace {
// The quadrature points of a part's cells (every point when it names no set), in point order.
std::vector<std::int64_t> part_points(const Mesh& mesh, const FibrePart& part, std::int64_t per_cell,
                                      std::vector<int>& owner, int index) {
  std::vector<std::int64_t> pts;
  const auto n_points = static_cast<std::int64_t>(owner.size());
  if (part.cell_sets.empty()) {
    for (std::int64_t e = 0; e < n_points; ++e) pts.push_back(e);
  } else {
    std::vector<char> in(static_cast<size_t>(mesh.n_cells()), 0);
    for (const std::string& name : part.cell_sets) {
      const auto it = mesh.cell_sets.find(name);
      require_input(it != mesh.cell_sets.end(), part.path + ": the mesh has no cell set '" + name + "'");
      for (std::int64_t c : it->second) in[static_cast<size_t>(c)] = 1;
    }
    for (std::int64_t e = 0; e < n_points; ++e)
      if (in[static_cast<size_t>(e / per_cell)]) pts.push_back(e);
  }
  require_input(!pts.empty(), part.path + ": its cell sets hold no cell");
  for (std::int64_t e : pts) {
    require_input(owner[static_cast<size_t>(e)] < 0, part.path + ": its cell sets share cells with part " +
                                                         std::to_string(owner[static_cast<size_t>(e)] + 1) +
                                                         " (parts must not overlap)");
    owner[static_cast<size_t>(e)] = index;
  }
  return pts;
}
}  // namespace

PointActivation run_fibres(const Settings& s, const FibreSettings& f, const Mesh& mesh, const Scaffolds& sc,
                           const Innervation& inv, const std::string& scaffolds_path, std::uint64_t seed,
                           bool quiet, FibresReport* report) {
  return run_fibres(s, f, mesh, {FibrePart{{}, &sc, &inv, scaffolds_path}}, seed, quiet, report);
}

PointActivation run_fibres(const Settings& s, const FibreSettings& f, const Mesh& mesh,
                           const std::vector<FibrePart>& parts, std::uint64_t seed, bool quiet,
                           FibresReport* report) {
  const auto t_start = std::chrono::steady_clock::now();
  const std::clock_t c_start = std::clock();
  require_input(!parts.empty(), "fibres: no scaffolds given");
  PointActivation pa;
  pa.rule = fe_quadrature_name();
  pa.points_per_cell = static_cast<std::int64_t>(fe_quadrature(mesh.cell_type).weight.size());
  pa.points = quadrature_points(mesh, true);
  pa.stimulation = name_of(f.stimulation, kStimulations);
  pa.time = s.output_times();
  const size_t nt = pa.time.size(), np = static_cast<size_t>(pa.n_points());

  // Per part: its points, its fibres, and the voting of its voters (scaffold points or nodes)
  // among its points alone.
  std::vector<int> owner(np, -1);
  std::vector<std::vector<std::int64_t>> points(parts.size());
  std::vector<FibreGeometry> fibres;
  std::vector<int> part_of;
  std::vector<NodeVoting> votings;
  std::vector<std::int64_t> first{0};  // first voter of every fibre within its part's voter list
  std::int64_t total_nodes = 0;
  const bool by_points = f.voters == Voters::scaffold;
  auto voters_of = [&](const FibreGeometry& g) -> const MatX3& { return by_points ? g.points : g.nodes; };
  for (size_t q = 0; q < parts.size(); ++q) {
    const FibrePart& part = parts[q];
    const Innervation& inv = *part.innervation;
    require_input(inv.n_units == s.n_units, "the innervation has " + std::to_string(inv.n_units) +
                                                " motor units, the activity config " +
                                                std::to_string(s.n_units) +
                                                " (give pool.innervation or --innervation the same file)");
    require_input(static_cast<std::int64_t>(inv.unit.size()) == part.scaffolds->size(),
                  "the innervation has " + std::to_string(inv.unit.size()) + " scaffolds, " + part.path +
                      " has " + std::to_string(part.scaffolds->size()));
    points[q] = part_points(mesh, part, pa.points_per_cell, owner, static_cast<int>(q));
    std::vector<FibreGeometry> own = fibre_geometry(*part.scaffolds, inv, f, part.path);
    require_input(!own.empty(), part.path + ": no innervated scaffold");
    std::int64_t n_voters = 0;
    for (const auto& g : own) {
      n_voters += voters_of(g).rows();
      total_nodes += g.nodes.rows();
    }
    MatX3 voters(n_voters, 3), local(static_cast<Eigen::Index>(points[q].size()), 3);
    std::int64_t at = 0;
    for (auto& g : own) {
      const MatX3& v = voters_of(g);
      voters.middleRows(at, v.rows()) = v;
      first.back() = at;
      first.push_back(0);
      at += v.rows();
      part_of.push_back(static_cast<int>(q));
      fibres.push_back(std::move(g));
    }
    for (size_t j = 0; j < points[q].size(); ++j)
      local.row(static_cast<Eigen::Index>(j)) = pa.points.row(points[q][j]);
    votings.emplace_back(local, voters, f.fill_empty);
  }
  first.pop_back();

  const auto trains = discharge_trains(s, seed);
  // A2max per unit as the pool normalises (Eq. 15), so both activity models share one scale.
  std::vector<double> a2max(static_cast<size_t>(s.n_units), 0.0);
  {
    UnitIntegrator integ(s.model, s.solver);
    const State orbit = membrane_orbit(integ, s.tetanus);
    UnitIntegrator affine(s.model, s.solver, kAffineCopies);
    for (int i = 0; i < s.n_units; ++i) a2max[i] = tetanic_a2max(affine, s.tetanus, orbit, s.scaling[i]);
  }

  // The simulated fibres, each with the fibres that copy it.
  const std::vector<size_t> source = representative_fibres(fibres, f.per_unit, part_of);
  std::vector<std::vector<size_t>> copies(fibres.size());
  std::vector<size_t> tasks;
  for (size_t k = 0; k < fibres.size(); ++k) {
    if (source[k] == k) tasks.push_back(k);
    copies[source[k]].push_back(k);  // a simulated fibre is the first of its own list
  }

  // Per fibre: the points (local to its part) its voters vote for and the sums of their alpha
  // there (n_t x touched), added up in fibre order afterwards so that the bytes do not depend on
  // the threads.
  struct Partial {
    std::vector<std::int64_t> points;
    std::vector<double> sums;
  };
  std::vector<Partial> parts_sums(fibres.size());
  std::vector<long> steps(fibres.size(), 0);
  std::vector<double> arrival0;
  std::atomic<size_t> next{0};
  std::mutex mutex;
  std::string error;
  Progress progress(quiet, "mu-activity fibres", static_cast<double>(tasks.size()));
  size_t finished = 0;
  auto accumulate = [&](size_t k, const std::vector<double>& alpha) {
    const FibreGeometry& g = fibres[k];
    const NodeVoting& voting = votings[static_cast<size_t>(part_of[k])];
    const size_t n = static_cast<size_t>(g.nodes.rows()), nv = static_cast<size_t>(voters_of(g).rows());
    Partial& p = parts_sums[k];
    std::vector<std::int64_t> local(nv);
    for (size_t i = 0; i < nv; ++i) {
      const std::int64_t e = voting.target(first[k] + static_cast<std::int64_t>(i));
      auto it = std::find(p.points.begin(), p.points.end(), e);
      local[i] = it - p.points.begin();
      if (it == p.points.end()) p.points.push_back(e);
    }
    const size_t m = p.points.size();
    p.sums.assign(nt * m, 0.0);
    for (size_t t = 0; t < nt; ++t)
      for (size_t i = 0; i < nv; ++i)
        p.sums[t * m + static_cast<size_t>(local[i])] +=
            by_points ? value_at_arc(g, &alpha[t * n], g.point_arc[i]) : alpha[t * n + i];
  };
  auto worker = [&]() {
    try {
      while (true) {
        const size_t task = next++;
        if (task >= tasks.size()) break;
        {
          std::lock_guard<std::mutex> lock(mutex);
          if (!error.empty()) break;
        }
        const size_t k = tasks[task];
        const FibreGeometry& g = fibres[k];
        const int n = static_cast<int>(g.nodes.rows());
        FibreOutput o = run_fibre(s.model, f.mono, s.scaling[g.unit], n, g.spacing, g.stimulated,
                                  trains[g.unit], pa.time);
        std::vector<double> alpha(o.a2.size());
        for (size_t j = 0; j < alpha.size(); ++j) alpha[j] = normalise(o.a2[j], a2max[g.unit], g.unit + 1);
        o.u.clear();
        o.u.shrink_to_fit();
        o.a2.clear();
        o.a2.shrink_to_fit();
        steps[k] = o.steps;
        for (size_t c : copies[k]) {
          if (c == k) {
            accumulate(k, alpha);
            continue;
          }
          const FibreGeometry& d = fibres[c];
          const size_t nd = static_cast<size_t>(d.nodes.rows());
          std::vector<double> copied(nt * nd);
          for (size_t t = 0; t < nt; ++t) copy_along_arc(g, &alpha[t * n], d, &copied[t * nd]);
          accumulate(c, copied);
        }
        if (k == 0) arrival0 = std::move(o.arrival);
        std::lock_guard<std::mutex> lock(mutex);
        progress.update(static_cast<double>(++finished));
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex);
      if (error.empty()) error = e.what();
    }
  };
  const int nthreads = std::max(1, std::min<int>(f.threads, static_cast<int>(tasks.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < nthreads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (!error.empty()) throw RuntimeError(error);
  progress.done();

  pa.alpha.assign(nt * np, 0.0);
  pa.count.assign(np, 0);
  std::int64_t empty = 0;
  for (size_t q = 0; q < parts.size(); ++q) {
    const NodeVoting& voting = votings[q];
    const std::vector<std::int64_t>& pts = points[q];
    std::vector<double> sums(pts.size());
    for (size_t t = 0; t < nt; ++t) {
      std::fill(sums.begin(), sums.end(), 0.0);
      for (size_t k = 0; k < fibres.size(); ++k) {
        if (part_of[k] != static_cast<int>(q)) continue;
        const Partial& p = parts_sums[k];
        for (size_t j = 0; j < p.points.size(); ++j)
          sums[static_cast<size_t>(p.points[j])] += p.sums[t * p.points.size() + j];
      }
      const std::vector<double> v = voting.finish(sums);
      for (size_t j = 0; j < pts.size(); ++j)
        pa.alpha[t * np + static_cast<size_t>(pts[j])] = std::clamp(v[j], 0.0, 1.0);  // a mean of [0, 1]
    }
    for (size_t j = 0; j < pts.size(); ++j) pa.count[static_cast<size_t>(pts[j])] = voting.count()[j];
    empty += voting.empty_points();
  }

  if (report) {
    report->fibres = static_cast<int>(fibres.size());
    report->simulated = static_cast<int>(tasks.size());
    report->nodes = total_nodes;
    report->node_steps = 0;
    for (size_t k = 0; k < fibres.size(); ++k) report->node_steps += steps[k] * fibres[k].nodes.rows();
    report->empty_points = empty + static_cast<std::int64_t>(std::count(owner.begin(), owner.end(), -1));
    report->speed = 0.0;
    if (f.stimulation == Stimulation::central && !arrival0.empty()) {
      const FibreGeometry& g = fibres.front();
      report->speed = front_speed(g.arc, arrival0, g.junction, 0.1 * g.arc.back());
    }
    report->wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    report->cpu_s = static_cast<double>(std::clock() - c_start) / CLOCKS_PER_SEC;
  }
  return pa;
}

}  // namespace mumodel::activity
