// SPDX-License-Identifier: GPL-3.0-or-later
// Every parameter of mu-activity, declared once (default, SI unit, range, doc) and read from a
// strict JSON config; derived quantities (thresholds by the size principle, peak rates, the gain
// of Eq. 14, per-unit rate scalings) are computed here so runs and tests share them.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "mumodel/activity/force.hpp"
#include "mumodel/activity/integrator.hpp"
#include "mumodel/activity/model.hpp"
#include "mumodel/activity/recruitment.hpp"
#include "mumodel/activity/twitch.hpp"
#include "mumodel/activity/twitch_span.hpp"
#include "mumodel/config.hpp"

namespace mumodel::activity {

struct Protocol {
  std::string kind = "drive";  // "drive" (Eq. 14), "fixed-rates" or "discharges"
  double duration = 0.0;       // [s]
  Drive drive;
  std::vector<double> rates, offsets;             // fixed-rates [Hz], [s]
  std::vector<std::vector<double>> discharges;    // given times per unit [s]
};

// The second condition of the recruitment calibration (Sect. 2.3.3): `recruited` units are
// recruited when the pool makes `fraction` of its maximal (`reference`) force.
struct ForceCalibration {
  double fraction = 0.2;
  int recruited = 25;
  std::string reference = "peak-rates";  // or "tetanic"
  ForceTableParams table;
};

// What the force relation gives for the pool as configured (drive protocols, gain_from "force").
struct ForceFigures {
  bool computed = false;
  std::string reference;
  double reference_share = 0.0;            // reference force / tetanic force
  double fraction = 0.0;                   // the calibration's share of the reference force
  double drive = 0.0;                      // lowest drive reaching it (above 1: none does)
  int recruited = 0;                       // units recruited at that drive
  double calibration_drive = 0.0;          // recruitment.calibration_drive
  double calibration_drive_share = 0.0;    // F(calibration_drive) / reference force
  int calibration_drive_recruited = 0;
};

// The initialisers are the config's defaults (read_settings takes them from here), except the
// derived values: n_units, sizes, thresholds, peak rates, gain and scalings are set after parsing.
struct Settings {
  int n_units = 0;
  std::string innervation;        // path the sizes came from (empty: Eq. 9 sizes)
  std::vector<double> sizes;      // innervation ratios (threshold shape for the size principle)
  PoolParams pool;
  std::string gain_from = "force";  // how an absent recruitment.gain is derived
  bool gain_derived = false;        // pool.gain was derived (not given)
  ForceCalibration force_calibration;
  ForceFigures force;
  std::vector<double> thresholds, peak_rates;
  Protocol protocol;
  UnitModel model;
  SolverParams solver;
  TetanusParams tetanus;
  TwitchParams twitch;
  double ttp_first = 0.123, ttp_last = 0.041;  // calibration targets [s]
  TwitchTargets twitch_targets;                // the span's targets (twitch.*)
  TwitchSpan span;                             // the calibration (when span_derived)
  bool span_derived = false;                   // model.bridges.span was calibrated (not given)
  std::vector<double> scaling;                 // per unit
  double output_step = 1e-3;                   // [s]
  std::vector<int> plot_units;                 // 1-based
  int threads = 2;
  int checkpoint_every = 10;                   // units between checkpoints (0: none)
  std::vector<std::string> notes;              // what the tool should tell the user (e.g. ties)

  std::vector<double> output_times() const;
};

// Reads every key (and the innervation file when one is named) and checks the result; InputError
// names the key. `innervation_override` (from the command line) replaces pool.innervation.
Settings read_settings(Config& cfg, const std::string& innervation_override = "");

// What the twitch calibration found (empty when the span was given), for `parameters.derived`:
// the span, each end's time to peak, peak A2, A2max and peak alpha, and the force ratio reached.
json derived_twitch(const Settings& s);

// The discharge trains of all units for a seed (deterministic, one random stream per unit).
std::vector<std::vector<double>> discharge_trains(const Settings& s, std::uint64_t seed);

// Linear interpolation over units: first at unit 1, last at unit n.
std::vector<double> interpolate_over_units(int n, double first, double last);

}  // namespace mumodel::activity
