// SPDX-License-Identifier: GPL-3.0-or-later
// MUAP templates (every unit's fibres through the conductor's lead fields and the montage's
// derivation) and the EMG signals: each discharge adds its unit's template, plus seeded noise.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mumodel/activity.hpp"
#include "mumodel/config.hpp"
#include "mumodel/emg/conductor.hpp"
#include "mumodel/emg/electrodes.hpp"
#include "mumodel/emg/iap.hpp"
#include "mumodel/emg/mesh_conductor.hpp"
#include "mumodel/emg/sources.hpp"

namespace mumodel {
class Progress;
}

namespace mumodel::emg {

enum class ConductorKind { analytic, mesh };
extern const std::vector<std::pair<std::string, ConductorKind>> kConductorKinds;
// A layer's isotropic conductivity when its entry gives none (fat) [S/m].
inline constexpr double kLayerConductivity = 0.04;

// The initialisers are the config's defaults (read_settings takes them from here).
struct Settings {
  IapParams iap;
  double extent_rel =
      1e-6;  // templates last until Vm - Vrest at the fibre ends is below this share of its peak
  double source_spacing = 2.5e-4;
  ConductorKind conductor_kind = ConductorKind::analytic;
  AnalyticConductor conductor;
  MeshConductorSettings mesh_conductor;  // kind "mesh"
  double sampling_rate = 2048.0;
  double noise_std = 0.0;
  Montage montage;
  std::vector<int> figure_units;  // 1-based; empty: chosen by the tool
  double min_correlation = 0.99;  // --summary's conduction velocity: channels that keep the shape
};

// Reads every key of the tool's config (the montage included); refuses a sampling rate below
// twice source_bandwidth().
Settings read_settings(Config& cfg);

struct Emg {
  double sampling_rate = 0.0;
  std::vector<double> time;                 // n_t [s]
  MatXd signals;                            // channels x n_t [V]
  std::vector<MatXd> templates;             // per unit: channels x n_tau [V], tau = j / fs after discharge
  std::vector<std::int64_t> spike_offsets;  // n_units + 1
  std::vector<double> spike_times;          // [s]
  std::vector<std::int64_t> spike_samples;  // index into time of the sample each discharge starts at
  double noise_std = 0.0;
  int n_tau() const { return templates.empty() ? 0 : static_cast<int>(templates[0].cols()); }
};

// Template length in samples covering every fibre's waves until they die out at its ends.
int template_samples(const std::vector<Fibre>& fibres, const IapParams& p, double extent_rel, double fs);

// Every unit's MUAP templates: channels x n_tau per unit (units without fibres are zero).
std::vector<MatXd> muap_templates(const std::vector<Fibre>& fibres, int n_units, const Montage& m,
                                  const Conductor& c, const IapParams& p, double fs, int n_tau,
                                  Progress* progress = nullptr);

// Samples of the signals on the activity's time span at fs: t_j = t_0 + j / fs up to its end.
Eigen::Index signal_samples(const Activity& a, double fs);

// The signals on the activity's time span sampled at fs: every discharge adds its unit's
// template from the nearest sample on; then Gaussian noise of noise_std [V] from `seed`.
Emg synthesise(std::vector<MatXd> templates, const Activity& a, double fs, double noise_std,
               std::uint64_t seed);

}  // namespace mumodel::emg
