// SPDX-License-Identifier: GPL-3.0-or-later
// The emg tool's work (see run.hpp): every input checked before anything is written.
#include "mumodel/emg/run.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "mumodel/activity.hpp"
#include "mumodel/artefact.hpp"
#include "mumodel/emg/analysis.hpp"
#include "mumodel/emg/artefact.hpp"
#include "mumodel/emg/bdf.hpp"
#include "mumodel/emg/output.hpp"
#include "mumodel/emg/simulate.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/kernel.hpp"
#include "mumodel/mesh.hpp"
#include "mumodel/progress.hpp"
#include "mumodel/scaffolds.hpp"

namespace mumodel::emg {

namespace {

void check_sites(const Montage& m, const Mesh& mesh, const std::string& mesh_path) {
  require_input(mesh.dim() == 3,
                mesh_path + ": expected a 3D mesh (hex8 or tet4), found " + to_string(mesh.cell_type));
  const MeshLocator loc(mesh);
  for (const Site& s : m.sites) {
    auto in = [&](const Vec3& p) { return loc.inside(p); };
    const bool ok = s.any_probe ? std::any_of(s.probes.begin(), s.probes.end(), in)
                                : std::all_of(s.probes.begin(), s.probes.end(), in);
    if (!ok) {
      std::ostringstream msg;
      msg << "electrodes: site " << s.name << " at (" << s.centre.x() << ", " << s.centre.y() << ", "
          << s.centre.z() << ") m is outside the conductor (" << mesh_path
          << "): grids must lie on the muscle surface (within surface_tolerance), needles and wires inside "
             "it";
      throw InputError(msg.str());
    }
  }
}

// Per unit: fibres, depth below the first grid, largest peak-to-peak amplitude, the conduction
// velocity read off the first grid, the centre of its template RMS map; and the signals' RMS map.
json summary_of(const Emg& e, const Montage& m, const std::vector<Fibre>& fibres, double fs,
                double min_correlation) {
  const Group& g = m.groups.front();
  const Vec3 centre = rms_centre(std::vector<double>(m.channels.size(), 1.0), m, 0);
  json units = json::array();
  for (size_t u = 0; u < e.templates.size(); ++u) {
    double depth = 0.0;
    int n = 0;
    for (const Fibre& f : fibres) {
      if (f.unit != static_cast<int>(u)) continue;
      const auto iz = std::min_element(f.dist.begin(), f.dist.end()) - f.dist.begin();
      depth += g.kind == ElectrodeKind::grid ? (centre - f.x.row(iz).transpose()).dot(g.normal) : 0.0;
      ++n;
    }
    const auto p2p = peak_to_peak(e, static_cast<int>(u));
    json j = {{"unit", u + 1},
              {"fibres", n},
              {"peak_to_peak", n ? *std::max_element(p2p.begin(), p2p.end()) : 0.0}};
    if (n && g.kind == ElectrodeKind::grid) {
      j["depth"] = depth / n;
      const VelocityEstimate v = conduction_velocity(e.templates[u], m, 0, fs, min_correlation);
      j["conduction_velocity"] = v.velocity > 0 ? json(v.velocity) : json(nullptr);
      j["velocity_column"] = v.column + 1;
      if (v.velocity > 0) j["velocity_rows"] = {v.first_row + 1, v.last_row + 1};
      j["velocity_pair_correlation"] = v.correlation;
      std::vector<double> rms(m.channels.size());
      for (size_t c = 0; c < rms.size(); ++c)
        rms[c] = std::sqrt(e.templates[u].row(c).squaredNorm() / e.n_tau());
      const Vec3 rc = rms_centre(rms, m, 0);
      j["rms_centre"] = {rc.x(), rc.y(), rc.z()};
    }
    units.push_back(j);
  }
  std::vector<double> rms(m.channels.size());
  for (size_t c = 0; c < rms.size(); ++c)
    rms[c] = std::sqrt(e.signals.row(c).squaredNorm() / e.signals.cols());
  const Vec3 rc = rms_centre(rms, m, 0);
  json out = {{"units", units}, {"group", g.name}, {"channels", m.channels.size()}};
  if (std::isfinite(rc.x())) out["signal_rms_centre"] = {rc.x(), rc.y(), rc.z()};
  out["grid_centre"] = {centre.x(), centre.y(), centre.z()};
  out["signal_rms_max"] = *std::max_element(rms.begin(), rms.end());
  return out;
}

}  // namespace

void run(RunContext& ctx, const Settings& s, const Files& o) {
  ctx.check_output(o.csv);
  ctx.check_output(o.plot);
  ctx.check_output(o.summary);
  ctx.check_output(o.bdf);

  const Mesh mesh = read_mesh(o.mesh);
  const Scaffolds sc = read_scaffolds(o.scaffolds);
  const Innervation inn = read_innervation(o.innervation);
  validate_innervation(inn, sc.size(), o.innervation);
  const Activity act = read_activity(o.activity);
  require_input(sc.dim == 3, o.scaffolds + ": expected 3D fibre scaffolds, found a cross-section (dim 2)");
  require_input(
      act.kind == "motor-units" && act.spike_offsets.size() == static_cast<size_t>(act.n_units()) + 1,
      o.activity + ": expected motor-unit discharge times (spike_offsets, spike_times), found kind '" +
          act.kind + "' without them");
  require_input(act.n_units() == inn.n_units, o.activity + ": " + std::to_string(act.n_units()) +
                                                  " units, but " + o.innervation + " has " +
                                                  std::to_string(inn.n_units));
  check_sites(s.montage, mesh, o.mesh);
  if (!o.bdf.empty()) {
    require_input(MUMODEL_HAVE_EDFLIB,
                  "--bdf: this emg was built without EDFlib (Debian package libedf-dev)");
    const double t0 = act.time.front();
    bdf_layout(
        s.sampling_rate, signal_samples(act, s.sampling_rate),
        std::count_if(act.spike_times.begin(), act.spike_times.end(), [&](double t) { return t >= t0; }),
        static_cast<int>(s.montage.channels.size()));
  }
  for (const auto& [set, sigma] : s.mesh_conductor.layers)
    require_input(mesh.cell_sets.count(set),
                  ctx.config().where("conductor.layers") + ": " + o.mesh + " has no cell set '" + set + "'");

  const auto fibres = make_fibres(sc, inn.unit, s.source_spacing);
  require_input(!fibres.empty(), o.innervation + ": no innervated scaffold, nothing to record");
  const int n_tau = template_samples(fibres, s.iap, s.extent_rel, s.sampling_rate);
  Progress progress = ctx.progress(static_cast<double>(fibres.size()));
  std::unique_ptr<Conductor> lead;
  if (s.conductor_kind == ConductorKind::mesh) {
    progress.message("mesh conductor: " + std::to_string(mesh.n_nodes()) + " nodes, " +
                     std::to_string(s.montage.sites.size()) + " lead fields");
    lead = std::make_unique<MeshLead>(mesh, s.mesh_conductor, s.montage);
  } else {
    lead = std::make_unique<AnalyticLead>(s.conductor);
  }
  auto templates =
      muap_templates(fibres, inn.n_units, s.montage, *lead, s.iap, s.sampling_rate, n_tau, &progress);
  const Emg e = synthesise(std::move(templates), act, s.sampling_rate, s.noise_std, ctx.seed());
  std::vector<int> units = s.figure_units.empty() ? default_figure_units(e) : s.figure_units;
  std::ostringstream msg;
  msg << fibres.size() << " fibres, " << s.montage.channels.size() << " channels, " << e.time.size()
      << " samples at " << s.sampling_rate << " Hz, templates of " << n_tau << " samples";
  progress.done(msg.str());

  ctx.config().record("derived", json{{"n_fibres", fibres.size()},
                                      {"template_samples", n_tau},
                                      {"seed", ctx.seed()},
                                      {"source_bandwidth", source_bandwidth(s.iap)},
                                      {"min_radial", s.conductor.min_radial}});
  for (const auto* p : {&o.mesh, &o.scaffolds, &o.innervation, &o.activity}) ctx.add_input(*p);
  const Provenance prov = ctx.provenance();
  if (!o.plot.empty()) plot_emg(o.plot, e, s.montage, units);
  if (!o.csv.empty()) write_signals_csv(o.csv, e, s.montage);
  if (!o.summary.empty()) {
    TextWriter w(o.summary);
    w.out() << summary_of(e, s.montage, fibres, s.sampling_rate, s.min_correlation).dump(2) << "\n";
    w.commit();
  }
  if (!o.bdf.empty()) write_bdf(o.bdf, e, s.montage);
  write_emg(ctx.output(), e, s.montage, prov);
}

}  // namespace mumodel::emg
