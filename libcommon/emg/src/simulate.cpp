// SPDX-License-Identifier: GPL-3.0-or-later
// MUAP templates as sums over source points of lead field times transmembrane current, and the
// discharge trains that place them in the signals.
#include "mumodel/emg/simulate.hpp"

#include <cmath>
#include <random>

#include "mumodel/errors.hpp"
#include "mumodel/progress.hpp"

namespace mumodel::emg {

int template_samples(const std::vector<Fibre>& fibres, const IapParams& p, double extent_rel, double fs) {
  double longest = 0.0;
  for (const Fibre& f : fibres) longest = std::max(longest, f.longest_half());
  const double duration = (longest + iap_extent(p, extent_rel)) / p.velocity;
  return static_cast<int>(std::ceil(duration * fs)) + 1;
}

std::vector<MatXd> muap_templates(const std::vector<Fibre>& fibres, int n_units, const Montage& m,
                                  const Conductor& c, const IapParams& p, double fs, int n_tau,
                                  Progress* progress) {
  const Eigen::Index nch = m.derivation.rows();
  std::vector<MatXd> out(n_units, MatXd::Zero(nch, n_tau));
  MatXd L, DL, I;
  for (size_t k = 0; k < fibres.size(); ++k) {
    const Fibre& f = fibres[k];
    require_input(f.unit >= 0 && f.unit < n_units, "fibre " + std::to_string(k) + " belongs to unit " +
                                                       std::to_string(f.unit + 1) + ", not in 1.." +
                                                       std::to_string(n_units));
    c.lead(m, f, L);
    DL.noalias() = m.derivation * L;
    I.resize(f.n(), n_tau);
    std::vector<double> cur(f.n());
    for (int j = 0; j < n_tau; ++j) {
      node_currents(f, p, j / fs, cur.data());
      for (int i = 0; i < f.n(); ++i) I(i, j) = cur[i];
    }
    out[f.unit].noalias() += DL * I;
    if (progress) progress->update(static_cast<double>(k + 1));
  }
  return out;
}

Eigen::Index signal_samples(const Activity& a, double fs) {
  return static_cast<Eigen::Index>(std::floor((a.time.back() - a.time.front()) * fs + 1e-9)) + 1;
}

Emg synthesise(std::vector<MatXd> templates, const Activity& a, double fs, double noise_std,
               std::uint64_t seed) {
  Emg e;
  e.sampling_rate = fs;
  const int n_units = static_cast<int>(templates.size());
  require_input(
      a.spike_offsets.size() == static_cast<size_t>(n_units) + 1,
      "activity: expected discharge times (spike_offsets) for " + std::to_string(n_units) + " units");
  const double t0 = a.time.front();
  const Eigen::Index n_t = signal_samples(a, fs);
  e.time.resize(n_t);
  for (Eigen::Index j = 0; j < n_t; ++j) e.time[j] = t0 + j / fs;
  const Eigen::Index nch = templates.empty() ? 0 : templates[0].rows();
  e.signals = MatXd::Zero(nch, n_t);
  e.spike_offsets = a.spike_offsets;
  e.spike_times = a.spike_times;
  e.spike_samples.resize(a.spike_times.size());
  for (int u = 0; u < n_units; ++u) {
    const MatXd& T = templates[u];
    for (auto s = a.spike_offsets[u]; s < a.spike_offsets[u + 1]; ++s) {
      const auto j0 = static_cast<Eigen::Index>(std::llround((a.spike_times[s] - t0) * fs));
      e.spike_samples[s] = j0;
      const Eigen::Index b = std::max<Eigen::Index>(0, -j0), end = std::min<Eigen::Index>(T.cols(), n_t - j0);
      if (end > b) e.signals.middleCols(j0 + b, end - b) += T.middleCols(b, end - b);
    }
  }
  e.noise_std = noise_std;
  if (noise_std > 0) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, noise_std);
    for (Eigen::Index c = 0; c < nch; ++c)
      for (Eigen::Index j = 0; j < n_t; ++j) e.signals(c, j) += g(rng);
  }
  e.templates = std::move(templates);
  return e;
}

const std::vector<std::pair<std::string, ConductorKind>> kConductorKinds = {
    {"analytic", ConductorKind::analytic}, {"mesh", ConductorKind::mesh}};

namespace {
// The values the conductors take from the others (after parsing): the line sources' least
// radial distance, the muscle's conductivities and the electrodes' tolerance in the mesh.
void derive(Settings& s) {
  s.conductor.min_radial = s.iap.diameter / 2.0;
  s.mesh_conductor.sigma_along = s.conductor.sigma_along;
  s.mesh_conductor.sigma_across = s.conductor.sigma_across;
  s.mesh_conductor.tolerance = s.montage.surface_tolerance;
}
}  // namespace

Settings read_settings(Config& cfg) {
  const Settings d;  // the defaults
  Settings s;
  Config ap = cfg.child("action_potential");
  s.iap.amplitude = ap.number("amplitude", d.iap.amplitude, Range::positive(), "V",
                              "A of Vm = A (z/l)^3 exp(-z/l) + B (Rosenfalck 1969: 96 mV/mm^3 with z in mm)");
  s.iap.length = ap.number("length", d.iap.length, Range::positive(), "m",
                           "l, the length scale z is measured in (1 mm)");
  s.iap.resting =
      ap.number("resting", d.iap.resting, Range::any(), "V", "B, the resting potential (carries no current)");
  s.iap.sigma_i = ap.number("intracellular_conductivity", d.iap.sigma_i, Range::positive(), "S/m",
                            "sigma_i (Andreassen and Rosenfalck 1981)");
  s.iap.diameter = ap.number("fibre_diameter", d.iap.diameter, Range::positive(), "m", "fibre diameter d");
  s.iap.bandwidth_energy = ap.number("bandwidth_energy", d.iap.bandwidth_energy, Range{0.0, 1.0, true, true},
                                     "1", "share of the energy of Vm(t) below the source bandwidth");
  s.extent_rel = ap.number("extent", d.extent_rel, Range{0.0, 1.0, true, true}, "1",
                           "templates end when Vm - B at the fibre ends is below this share of its peak");
  s.iap.velocity =
      cfg.number("conduction_velocity", d.iap.velocity, Range::positive(), "m/s",
                 "action-potential conduction velocity (fe-solve's activation.conduction_velocity)");
  s.source_spacing = cfg.number("source_spacing", d.source_spacing, Range::positive(), "m",
                                "largest distance between source points along a fibre");
  Config c = cfg.child("conductor");
  s.conductor_kind = c.choice(
      "kind", d.conductor_kind, kConductorKinds,
      "analytic: the infinite anisotropic medium; mesh: finite elements on the mesh, insulated surface");
  s.conductor.sigma_along = c.number("sigma_along", d.conductor.sigma_along, Range::positive(), "S/m",
                                     "muscle conductivity along the fibres");
  s.conductor.sigma_across = c.number("sigma_across", d.conductor.sigma_across, Range::positive(), "S/m",
                                      "muscle conductivity across the fibres");
  for (Config& l : c.children("layers", json(), "kind mesh: cell sets of other tissue (fat, skin)")) {
    const std::string set = l.string("cell_set", "", {}, "a cell set of the mesh (fat, skin)");
    require_input(!set.empty(), l.where("cell_set") + ": expected the name of a cell set");
    s.mesh_conductor.layers[set] = l.number("sigma", kLayerConductivity, Range::positive(), "S/m",
                                            "its isotropic conductivity (fat 0.04, skin 1.0)");
  }
  s.sampling_rate =
      cfg.number("sampling_rate", d.sampling_rate, Range::positive(), "Hz", "sampling rate of the signals");
  Config n = cfg.child("noise");
  s.noise_std = n.number("std", d.noise_std, Range::at_least(0), "V",
                         "standard deviation of white Gaussian noise (0: none)");
  Config fig = cfg.child("figure");
  for (double u : fig.numbers("units", {}, 0, Range::at_least(1), "1",
                              "units whose MUAP maps the figure shows (empty: three spread over the pool)"))
    s.figure_units.push_back(static_cast<int>(u));
  Config sm = cfg.child("summary");
  s.min_correlation =
      sm.number("min_correlation", d.min_correlation, Range::closed(0.0, 1.0), "1",
                "conduction velocity: least correlation of consecutive double-differential channels after "
                "alignment (a MUAP that keeps its shape: away from the innervation zone and tendon ends)");
  s.montage = read_montage(cfg);
  derive(s);
  const double band = source_bandwidth(s.iap);
  if (s.sampling_rate < 2.0 * band) {
    char b[160];
    std::snprintf(b, sizeof b,
                  ": %g Hz is below twice the source bandwidth %.1f Hz (%.0f %% of the action "
                  "potential's energy at %g m/s)",
                  s.sampling_rate, band, 100 * s.iap.bandwidth_energy, s.iap.velocity);
    throw InputError(cfg.where("sampling_rate") + b);
  }
  return s;
}

}  // namespace mumodel::emg
