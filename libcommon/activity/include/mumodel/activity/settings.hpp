// SPDX-License-Identifier: GPL-3.0-or-later
// Every parameter of mu-activity, declared once (default, SI unit, range, doc) and read from a
// strict JSON config; then, in a step of its own, what follows from them (thresholds by the size
// principle, peak rates, the gain of Eq. 14, the twitch span and per-unit rate scalings).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mumodel/activity/force.hpp"
#include "mumodel/activity/integrator.hpp"
#include "mumodel/activity/model.hpp"
#include "mumodel/activity/pool_defaults.hpp"
#include "mumodel/activity/recruitment.hpp"
#include "mumodel/activity/twitch.hpp"
#include "mumodel/activity/twitch_span.hpp"
#include "mumodel/config.hpp"

namespace mumodel::activity {

// The drive E(t) through Eq. 14, fixed per-unit rates, or given discharge times.
enum class ProtocolKind { drive, fixed_rates, discharges };
extern const std::vector<std::pair<std::string, ProtocolKind>> kProtocolKinds;
// Threshold shape: proportional to the unit's size (the size principle) or Fuglevand's exp(i ln RR / n).
enum class ThresholdShape { size, exponential };
extern const std::vector<std::pair<std::string, ThresholdShape>> kThresholdShapes;
// How an absent gain is derived: the force calibration of Sect. 2.3.3, or Fuglevand's rule that the
// highest-threshold unit reaches its peak rate at E = 1.
enum class GainFrom { force, full_drive };
extern const std::vector<std::pair<std::string, GainFrom>> kGainFrom;
// The maximal force of the force calibration: every unit at its peak rate, or at alpha = 1.
enum class ForceReference { peak_rates, tetanic };
extern const std::vector<std::pair<std::string, ForceReference>> kForceReferences;

// The masseter protocol of Sect. 2.3.3: E(t) from 0 to the peak drive in 0.25 s, held 0.1 s, back
// to 0 in 0.25 s.
Drive masseter_ramp();

struct Protocol {
  ProtocolKind kind = ProtocolKind::drive;
  Drive drive = masseter_ramp();
  double duration = masseter_ramp().time().back();  // [s] (drive: the last drive point)
  // fixed-rates: the cuboid study's rates [Hz], their start offsets [s] (default: offset_step apart)
  std::vector<double> rates = {28, 17, 14, 10, 7}, offsets;
  double offset_step = 0.01;                    // [s]
  std::vector<std::vector<double>> discharges;  // given times per unit [s]
};

// recruitment.* that set the thresholds (size principle), the peak rates and the gain of Eq. 14;
// the values themselves follow after parsing (derive_settings).
struct RecruitmentParams {
  ThresholdShape thresholds = ThresholdShape::size;
  double range = 30.0;                      // RR of the exponential shape (Fuglevand 1993)
  std::optional<double> largest_threshold;  // absent: calibrated for calibration_recruited
  double calibration_drive = kMasseterPeakDrive;
  int calibration_recruited = units_share(kMasseterUnits, kRecruitedShare);
  double peak_rate_first = 34.0, peak_rate_last = 64.0;  // [Hz] (Sect. 2.3.3)
  std::optional<double> gain;                            // [Hz] absent: derived as gain_from says
  GainFrom gain_from = GainFrom::force;
};

// The second condition of the recruitment calibration (Sect. 2.3.3): `recruited` units are
// recruited when the pool makes `fraction` of its maximal (`reference`) force.
struct ForceCalibration {
  double fraction = 0.2;
  int recruited = units_share(kMasseterUnits, kForceRecruitedShare);
  ForceReference reference = ForceReference::peak_rates;
  ForceTableParams table;
};

// What the force relation gives for the pool as configured (drive protocols, gain_from "force").
struct ForceFigures {
  bool computed = false;
  ForceReference reference = ForceReference::peak_rates;
  double reference_share = 0.0;            // reference force / tetanic force
  double fraction = 0.0;                   // the calibration's share of the reference force
  double drive = 0.0;                      // lowest drive reaching it (above 1: none does)
  int recruited = 0;                       // units recruited at that drive
  double calibration_drive = 0.0;          // recruitment.calibration_drive
  double calibration_drive_share = 0.0;    // F(calibration_drive) / reference force
  int calibration_drive_recruited = 0;
};

// The initialisers are the config's defaults (parse_settings takes them from here); the derived
// values (marked) are set by derive_settings after parsing.
struct Settings {
  int n_units = kMasseterUnits;
  std::string innervation;        // path the sizes came from (empty: Eq. 9 sizes)
  double first_size = kMasseterFirstSize;                      // Eq. 9's IR_1 without an innervation file
  double size_ratio = kMasseterLastSize / kMasseterFirstSize;  // and IR_n / IR_1
  std::vector<double> sizes;  // innervation ratios: the file's, or derived (Eq. 9)
  RecruitmentParams recruitment;
  PoolParams pool;  // gain: given or derived
  ForceCalibration force_calibration;
  Protocol protocol;
  UnitModel model;  // bridges.span: given or derived
  SolverParams solver;
  TetanusParams tetanus;
  TwitchParams twitch;
  TwitchTargets twitch_targets;                // the span's targets (twitch.*)
  std::optional<SlowToFast> span_given;        // twitch.scaling_first, scaling_last, kca_on_factor_last
  std::optional<std::vector<double>> rate_scaling;  // twitch.rate_scaling (absent: linear over the span)
  double output_step = 1e-3;                   // [s]
  std::vector<int> plot_units = {1, 10, 20, 30, 34};  // 1-based; those beyond the pool are left out
  int threads = 2;
  int checkpoint_every = 10;                   // units between checkpoints (0: none)

  // Derived (derive_settings).
  std::vector<double> thresholds, peak_rates;
  std::vector<double> scaling;  // per unit
  bool gain_derived = false;    // pool.gain was derived (not given)
  ForceFigures force;
  TwitchSpan span;                             // the calibration (when span_derived)
  bool span_derived = false;                   // model.bridges.span was calibrated (not given)
  std::vector<std::string> notes;              // what the tool should tell the user (e.g. ties)

  std::vector<double> output_times() const;
};

// Reads every key (and the innervation file when one is named: its ratios are the sizes and its
// count the default of pool.units) and checks each value and the keys that must agree; InputError
// names the key. `innervation_override` (from the command line) replaces pool.innervation.
// Computes nothing that follows from the values (derive_settings does).
Settings parse_settings(Config& cfg, const std::string& innervation_override = "");

// What follows from the parsed values: Eq. 9's sizes (without an innervation file), the
// thresholds by the size principle, the peak rates, the twitch span (calibrated unless given, Sect.
// 2.3.3), the per-unit rate scalings and, for drive protocols, the gain of Eq. 14 (unless given)
// with the force figures; the checks that need them. `cfg` is the config parsed, to name its keys
// in messages (InputError when a calibration cannot meet its target).
void derive_settings(Settings& s, const Config& cfg);

// parse_settings, then derive_settings; the derived gain and twitch span are recorded into `cfg`
// (recruitment.gain, twitch.scaling_first, ...) so that the effective config reproduces the run.
Settings read_settings(Config& cfg, const std::string& innervation_override = "");

// What the twitch calibration found (empty when the span was given), for `parameters.derived`:
// the span, each end's time to peak, peak A2, A2max and peak alpha, and the force ratio reached.
json derived_twitch(const Settings& s);

// The discharge trains of all units for a seed (deterministic, one random stream per unit).
std::vector<std::vector<double>> discharge_trains(const Settings& s, std::uint64_t seed);

// Linear interpolation over units: first at unit 1, last at unit n.
std::vector<double> interpolate_over_units(int n, double first, double last);

}  // namespace mumodel::activity
