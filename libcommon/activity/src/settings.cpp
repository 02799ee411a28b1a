// SPDX-License-Identifier: GPL-3.0-or-later
// mu-activity's configuration: every physical value with its default, SI unit and source
// (docs/activity.md, docs/parameters.md), read first; then, in a step of its own, the derived
// thresholds, peak rates, twitch span, gain (Eq. 14) and scalings.
#include "mumodel/activity/settings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "mumodel/activity/force.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/innervation.hpp"

namespace mumodel::activity {

const std::vector<std::pair<std::string, ProtocolKind>> kProtocolKinds = {
    {"drive", ProtocolKind::drive},
    {"fixed-rates", ProtocolKind::fixed_rates},
    {"discharges", ProtocolKind::discharges}};
const std::vector<std::pair<std::string, ThresholdShape>> kThresholdShapes = {
    {"size", ThresholdShape::size}, {"exponential", ThresholdShape::exponential}};
const std::vector<std::pair<std::string, GainFrom>> kGainFrom = {{"force", GainFrom::force},
                                                                 {"full-drive", GainFrom::full_drive}};
const std::vector<std::pair<std::string, ForceReference>> kForceReferences = {
    {"peak-rates", ForceReference::peak_rates}, {"tetanic", ForceReference::tetanic}};

Drive masseter_ramp() {
  return Drive({0.0, 0.25, 0.35, 0.6}, {0.0, kMasseterPeakDrive, kMasseterPeakDrive, 0.0});
}

namespace {
constexpr int kMaxUnits = 100000;
constexpr double kMaxSamples = 1e7;  // output samples or discharges per unit
constexpr double kMaxValues = 2e8;   // alpha values in all (1.6 GB)

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

void read_membrane(Config c, MembraneParams& m) {
  const std::string src = "Aliev & Panfilov 1996; k = 128 and the 1 ms time unit: Heidlauf et al. 2017";
  m.k = c.number("k", m.k, Range::positive(), "1", "cubic excitation coefficient (" + src + ")");
  m.a = c.number("a", m.a, Range{0.0, 1.0, true, true}, "1", "excitation threshold (" + src + ")");
  m.eps0 = c.number("eps0", m.eps0, Range::positive(), "1", "recovery rate at rest (" + src + ")");
  m.mu1 = c.number("mu1", m.mu1, Range::at_least(0.0), "1", "recovery coefficient mu1 (" + src + ")");
  m.mu2 = c.number("mu2", m.mu2, Range::positive(), "1", "recovery coefficient mu2 (" + src + ")");
  m.time_unit = c.number("time_unit", m.time_unit, Range::positive(), "s",
                         "seconds per model time unit (" + src + ")");
}

void read_stimulus(Config c, StimulusParams& s) {
  s.amplitude = c.number("amplitude", s.amplitude, Range::positive(), "1",
                         "discharge current, model units per model time unit (chosen: fires one action potential)");
  s.duration = c.number("duration", s.duration, Range::positive(), "s", "discharge current pulse length (chosen)");
}

void read_bridges(Config c, CrossBridgeParams& p) {
  const std::string src = "Razumova et al. 1999 as used by Heidlauf et al. 2017";
  p.k0_on = c.number("k0_on", p.k0_on, Range::at_least(0.0), "1/s", "attachment permission rate without calcium (" + src + ")");
  p.k0_off = c.number("k0_off", p.k0_off, Range::at_least(0.0), "1/s", "permission loss rate without calcium (" + src + ")");
  p.kCa_on = c.number("kCa_on", p.kCa_on, Range::at_least(0.0), "1/s", "attachment permission rate at saturating calcium (" + src + ")");
  p.kCa_off = c.number("kCa_off", p.kCa_off, Range::at_least(0.0), "1/s", "permission loss rate at saturating calcium (" + src + ")");
  p.f = c.number("f", p.f, Range::at_least(0.0), "1/s", "D -> A1 attachment (" + src + ")");
  p.f_back = c.number("f_back", p.f_back, Range::at_least(0.0), "1/s", "A1 -> D detachment f' (" + src + ")");
  p.h = c.number("h", p.h, Range::at_least(0.0), "1/s", "A1 -> A2 power stroke (" + src + ")");
  p.h_back = c.number("h_back", p.h_back, Range::at_least(0.0), "1/s", "A2 -> A1 reverse stroke h' (" + src + ")");
  p.g = c.number("g", p.g, Range::at_least(0.0), "1/s", "A2 -> D detachment (" + src + ")");
  p.g_back = c.number("g_back", p.g_back, Range::at_least(0.0), "1/s", "D -> A2 g' (" + src + ")");
  p.r0 = c.number("r0", p.r0, Range::positive(), "1", "calcium per unit of the membrane's slow variable (" + src + ")");
  p.ca50 = c.number("ca50", p.ca50, Range::positive(), "1", "calcium of half activation (" + src + ")");
}

void read_solver(Config c, SolverParams& s) {
  s.rtol = c.number("rtol", s.rtol, Range::positive(), "1", "CVODE relative tolerance");
  s.atol = c.number("atol", s.atol, Range::positive(), "1", "CVODE absolute tolerance (states are fractions)");
  s.linear_solver = c.choice("linear_solver", s.linear_solver, kLinearSolvers, "CVODE direct linear solver");
  s.max_steps = c.integer("max_steps", s.max_steps, 1, 100000000, "CVODE step limit between two pulse edges");
  s.max_step = c.number("max_step", s.max_step, Range::at_least(0.0), "s", "CVODE step bound (0: none)");
}

void check_intervals(const std::vector<double>& t, double min_gap, const std::string& where) {
  for (size_t k = 1; k < t.size(); ++k)
    if (!(t[k] - t[k - 1] > min_gap))
      throw InputError(where + ": discharge " + std::to_string(k + 1) + " at " + num(t[k]) + " s is not more than " +
                       num(min_gap) + " s (stimulus.duration) after the previous one at " + num(t[k - 1]) +
                       " s; times must increase");
}

// --- parsing: every key, its value checked; nothing derived.

// pool: the sizes of an innervation file (its count the default of units), or Eq. 9's parameters.
void read_pool(Config pool, Settings& s, const std::string& innervation_override) {
  const Settings d;
  std::string innervation =
      pool.string("innervation", d.innervation, {},
                  "innervation.h5 whose ratios give the unit sizes (empty: Eq. 9 sizes)");
  if (!innervation_override.empty()) {
    innervation = innervation_override;
    pool.record("innervation", innervation);
  }
  s.innervation = innervation;
  if (innervation.empty()) {
    s.n_units =
        static_cast<int>(pool.integer("units", d.n_units, 1, kMaxUnits, "number of motor units (paper: 50)"));
    s.first_size = pool.number("first_size", d.first_size, Range::positive(), "1",
                               "innervation ratio of unit 1 (masseter: 8 scaffolds, Sect. 2.3.3)");
    s.size_ratio = pool.number("size_ratio", d.size_ratio, Range::at_least(1.0), "1",
                               "IR_n / IR_1 (masseter: 53 / 8, Sect. 2.3.3)");
    return;
  }
  const Innervation inv = read_innervation(innervation);
  const auto n_file = static_cast<long long>(inv.ratio.size());
  if (pool.has("units")) {
    const long long n = pool.integer("units", n_file, 1, kMaxUnits, "number of motor units");
    if (n > n_file)
      pool.fail("units", "at most " + std::to_string(n_file) + " (the units in " + innervation + ")");
    s.n_units = static_cast<int>(n);
  } else {
    s.n_units = static_cast<int>(pool.integer("units", n_file, 1, kMaxUnits, "number of motor units"));
  }
  s.first_size = pool.number("first_size", d.first_size, Range::positive(), "1",
                             "innervation ratio of unit 1 without an innervation file");
  s.size_ratio = pool.number("size_ratio", d.size_ratio, Range::at_least(1.0), "1",
                             "IR_n / IR_1 without an innervation file");
  for (int i = 0; i < s.n_units; ++i) {
    require_input(inv.ratio[i] > 0, innervation + ": dataset 'ratio': unit " + std::to_string(i + 1) +
                                        " has no scaffolds, so it has no size to set its threshold");
    s.sizes.push_back(static_cast<double>(inv.ratio[i]));
  }
}

// recruitment (Eq. 14) and the force table; the calibration counts default to shares of the pool.
void read_recruitment(Config& rec, Config& cfg, Settings& s) {
  const Settings d;
  const int n = s.n_units;
  RecruitmentParams& r = s.recruitment;
  r.thresholds =
      rec.choice("thresholds", d.recruitment.thresholds, kThresholdShapes,
                 "threshold shape: proportional to size (paper) or exp(i ln RR / n) (Fuglevand 1993)");
  r.range = rec.number("range", d.recruitment.range, Range::at_least(1.0), "1",
                       "RR of the exponential shape (Fuglevand 1993)");
  r.largest_threshold = rec.number_optional("largest_threshold", Range{0.0, 1.0, true, false}, "1",
                                            "threshold of the highest-threshold unit (absent: calibrated)");
  r.calibration_drive =
      rec.number("calibration_drive", d.recruitment.calibration_drive, Range{0.0, 1.0, true, false}, "1",
                 "drive at which calibration_recruited units are recruited (Sect. 2.3.3)");
  r.calibration_recruited =
      static_cast<int>(rec.integer("calibration_recruited", units_share(n, kRecruitedShare), 1, n,
                                   "units recruited at calibration_drive (34 of 50, Sect. 2.3.3)"));
  s.pool.min_rate = rec.number("min_rate", d.pool.min_rate, Range::positive(), "Hz",
                               "minimum firing rate f^m (Sect. 2.3.3)");
  r.peak_rate_first = rec.number("peak_rate_first", d.recruitment.peak_rate_first, Range::positive(), "Hz",
                                 "peak rate of the lowest-threshold unit (Sect. 2.3.3: 34 Hz to 64 Hz)");
  r.peak_rate_last = rec.number("peak_rate_last", d.recruitment.peak_rate_last, Range::positive(), "Hz",
                                "peak rate of the highest-threshold unit");
  require_input(std::min(r.peak_rate_first, r.peak_rate_last) >= s.pool.min_rate,
                rec.where("peak_rate_first") + ": peak rates must not be below min_rate (" +
                    num(s.pool.min_rate) + " Hz)");
  r.gain = rec.number_optional("gain", Range::positive(), "Hz",
                               "g_e of Eq. 14 (absent: derived as gain_from says, drive protocols only)");
  r.gain_from =
      rec.choice("gain_from", d.recruitment.gain_from, kGainFrom,
                 "an absent gain puts calibration_force_fraction of the maximal force where "
                 "calibration_force_recruited units are recruited (force, Sect. 2.3.3), or brings the "
                 "highest-threshold unit to its peak rate at E = 1 (full-drive, Fuglevand 1993)");
  ForceCalibration& fc = s.force_calibration;
  fc.fraction =
      rec.number("calibration_force_fraction", d.force_calibration.fraction, Range{0.0, 1.0, true, true}, "1",
                 "share of the maximal force at which calibration_force_recruited units are recruited "
                 "(20 %: Scutter and Tuerker 1998, cited in Sect. 2.3.3)");
  fc.recruited = static_cast<int>(
      rec.integer("calibration_force_recruited", units_share(n, kForceRecruitedShare), 1, n,
                  "units recruited at calibration_force_fraction (about half, Sect. 2.3.3)"));
  fc.reference =
      rec.choice("calibration_force_reference", d.force_calibration.reference, kForceReferences,
                 "the maximal force: every unit at its peak rate (the most Eq. 14 asks of the pool) "
                 "or every unit at alpha = 1");
  Config ft = cfg.child("force_table");
  fc.table.rate_nodes =
      static_cast<int>(ft.integer("rate_nodes", d.force_calibration.table.rate_nodes, 2, 64,
                                  "Chebyshev nodes of the mean-activity table over f^m .. max f^p"));
  fc.table.scaling_nodes =
      static_cast<int>(ft.integer("scaling_nodes", d.force_calibration.table.scaling_nodes, 2, 64,
                                  "Chebyshev nodes of the mean-activity table over the rate scalings"));
  s.pool.cv = rec.number("cv", d.pool.cv, Range::closed(0.0, 0.25), "1",
                         "coefficient of variation of discharge intervals (Fuglevand 1993; 0: periodic)");
  s.pool.z_clip = rec.number("z_clip", d.pool.z_clip, Range::positive(), "1",
                             "clip of the normal draw (Fuglevand's code)");
  require_input(s.pool.cv * s.pool.z_clip < 1.0,
                rec.where("cv") + ": cv * z_clip must stay below 1 so every interval is positive");
}

void read_normalisation(Config norm, Settings& s) {
  const Settings d;
  s.tetanus.rate = norm.number("tetanic_rate", d.tetanus.rate, Range::positive(), "Hz",
                               "stimulation rate whose plateau defines A2max (Eq. 15); chosen, see docs");
  s.tetanus.max_periods = static_cast<int>(
      norm.integer("max_periods", d.tetanus.max_periods, 1, 1000000, "membrane warm-up periods at most"));
  s.tetanus.tolerance =
      norm.number("tolerance", d.tetanus.tolerance, Range::positive(), "1",
                  "change of (u, v) between periods that counts as periodic (above solver noise)");
  s.tetanus.samples = static_cast<int>(
      norm.integer("samples", d.tetanus.samples, 4, 100000, "samples of A2 over one tetanic period"));
  require_input(1.0 / s.tetanus.rate > s.model.stimulus.duration,
                norm.where("tetanic_rate") + ": one period must be longer than stimulus.duration");
}

// twitch: the calibration targets of the slowest and the fastest unit's rate sets
// (model.bridges.span, Sect. 2.3.3), or the span itself, given whole.
void read_twitch(Config& tw, Settings& s) {
  const Settings d;
  TwitchTargets& t = s.twitch_targets;
  t.ttp_first = tw.number("time_to_peak_first", d.twitch_targets.ttp_first, Range::positive(), "s",
                          "twitch time-to-peak of unit 1 (Sect. 2.3.3)");
  t.ttp_last = tw.number("time_to_peak_last", d.twitch_targets.ttp_last, Range::positive(), "s",
                         "twitch time-to-peak of unit n (a third, Sect. 2.3.3)");
  s.twitch.window = tw.number("window", d.twitch.window, Range::positive(), "s",
                              "how long a calibration twitch is followed");
  s.twitch.sample_step = tw.number("sample_step", d.twitch.sample_step, Range::positive(), "s",
                                   "sampling of a calibration twitch");
  require_input(s.twitch.window / s.twitch.sample_step <= kMaxSamples,
                tw.where("sample_step") + ": more than " + num(kMaxSamples) + " samples per twitch");
  t.amplitudes = tw.choice("amplitudes", d.twitch_targets.amplitudes, kTwitchAmplitudes,
                           "calibrated: unit n's kCa_on raised so its peak twitch force is force_ratio times "
                           "unit 1's (Sect. 2.3.3); uniform: every rate of a unit times one scaling");
  const bool amplitudes = t.amplitudes == TwitchAmplitudes::calibrated;
  t.force_ratio =
      tw.number("force_ratio", d.twitch_targets.force_ratio, Range::positive(), "1",
                "peak twitch force of unit n over unit 1 (Sect. 2.3.3: 0.091 N and 35 times that)");
  t.size_ratio =
      tw.number("force_size_ratio", d.twitch_targets.size_ratio, Range::positive(), "1",
                "fibres of unit n over unit 1 in the pool force_ratio belongs to (masseter: Eq. 9's "
                "8 and 53, Sect. 2.3.3); the pool's own sizes do not enter");
  const auto sf = tw.number_optional("scaling_first", Range::positive(), "1",
                                     "rate scaling of unit 1 (absent: calibrated for time_to_peak_first)");
  const auto sl = tw.number_optional("scaling_last", Range::positive(), "1",
                                     "rate scaling of unit n (absent: calibrated for time_to_peak_last)");
  std::optional<double> q;
  if (amplitudes)
    q = tw.number_optional(
        "kca_on_factor_last", Range::positive(), "1",
        "unit n's kCa_on over its scaling times the reference (absent: calibrated for force_ratio)");
  else if (tw.has("kca_on_factor_last"))
    tw.fail("kca_on_factor_last", "no value with amplitudes \"uniform\" (every rate times one scaling)");
  const bool given = sf && sl && (q || !amplitudes);
  if (sf || sl || q) {
    if (!given)
      tw.fail(sf ? (sl ? "kca_on_factor_last" : "scaling_last") : "scaling_first",
              std::string("scaling_first, scaling_last") + (amplitudes ? " and kca_on_factor_last" : "") +
                  " all given (the pool's rate sets) or none (calibrated)");
    s.span_given = SlowToFast{*sf, *sl, q ? *q : 1.0};
  } else {
    require_input(!amplitudes || t.ttp_last < t.ttp_first,
                  tw.where("time_to_peak_last") +
                      ": shorter than time_to_peak_first (unit n is the fastest) for "
                      "calibrated amplitudes");
  }
  s.rate_scaling = tw.numbers_optional(
      "rate_scaling", static_cast<size_t>(s.n_units), Range::positive(), "1",
      "per-unit rate scalings written by mu-activity calibrate (absent: linear from first to last)");
}

// The drive points [[t, E], ...] as given (or the default ramp, recorded).
void read_drive(Config& pc, Protocol& p) {
  const std::string pairs = "[time s, drive in [0, 1]] pairs";
  const auto pts = pc.number_arrays("drive", {2}, "", pairs,
                                    "drive points [[t, E], ...]: times [s] strictly increasing, E in [0, 1] "
                                    "(default: the masseter ramp)");
  if (!pts) {
    json def = json::array();
    for (size_t i = 0; i < p.drive.time().size(); ++i)
      def.push_back(json::array({p.drive.time()[i], p.drive.value()[i]}));
    pc.record("drive", def);
    return;
  }
  if (pts->empty()) pc.fail("drive", "a non-empty array of [time s, drive] points (the protocol is empty)");
  std::vector<double> t, e;
  for (size_t i = 0; i < pts->size(); ++i) {
    const auto& q = (*pts)[i];
    if (!(q[1] >= 0.0 && q[1] <= 1.0))
      pc.fail("drive", pairs + "; point " + std::to_string(i + 1) + " is not one");
    t.push_back(q[0]);
    e.push_back(q[1]);
    if (i && !(t[i] > t[i - 1]))
      pc.fail("drive", "points in strictly increasing time; point " + std::to_string(i + 1) + " at " +
                           num(t[i]) + " s does not follow " + num(t[i - 1]) + " s");
  }
  p.drive = Drive(t, e);
}

void read_discharges(Config& pc, Protocol& p, int n, double pulse) {
  const std::string per_unit =
      "an array of " + std::to_string(n) + " arrays of discharge times [s], one per unit";
  const auto d =
      pc.number_arrays("discharges", {0}, "s", per_unit, "one array of discharge times [s] per unit");
  if (!d || d->size() != static_cast<size_t>(n)) pc.fail("discharges", per_unit);
  p.duration = pc.number_required("duration", Range::positive(), "s", "protocol length");
  size_t total = 0;
  for (int i = 0; i < n; ++i) {
    const std::vector<double>& ti = (*d)[static_cast<size_t>(i)];
    for (double x : ti)
      if (!(x >= 0.0 && x < p.duration))
        pc.fail("discharges", "times in [0, duration) for unit " + std::to_string(i + 1));
    check_intervals(ti, pulse, pc.where("discharges") + ": unit " + std::to_string(i + 1));
    total += ti.size();
    p.discharges.push_back(ti);
  }
  if (total == 0) pc.fail("discharges", "at least one discharge (the protocol is empty)");
}

void read_protocol(Config pc, Settings& s) {
  const Settings d;
  const int n = s.n_units;
  const double pulse = s.model.stimulus.duration;
  Protocol& p = s.protocol;
  p.kind = pc.choice("kind", d.protocol.kind, kProtocolKinds,
                     "drive E(t) through Eq. 14, fixed per-unit rates, or given discharge times");
  if (p.kind == ProtocolKind::drive) {
    read_drive(pc, p);
    p.duration = pc.number("duration", p.drive.time().back(), Range::positive(), "s",
                           "protocol length (default: last drive point)");
    require_input(
        p.duration > 0.0,
        pc.where("duration") + ": the protocol has no length; give protocol.duration or a later drive point");
  } else if (p.kind == ProtocolKind::fixed_rates) {
    // The default's rates are the cuboid study's five: a larger pool gives its own.
    if (!pc.has("rates") && static_cast<size_t>(n) > d.protocol.rates.size())
      pc.fail("rates", "an array of " + std::to_string(n) + " numbers [Hz] (the default, the cuboid study's, is for " +
                           std::to_string(d.protocol.rates.size()) + " units)");
    p.rates = pc.numbers("rates", d.protocol.rates, static_cast<size_t>(n), Range::positive(), "Hz",
                         "firing rate of each unit (cuboid study: 28, 17, 14, 10, 7 Hz)");
    p.offset_step = pc.number("offset_step", d.protocol.offset_step, Range::at_least(0.0), "s",
                              "start of unit i + 1 after unit i (10 ms)");
    p.offsets =
        pc.numbers("offsets", interpolate_over_units(n, 0.0, p.offset_step * (n - 1)), static_cast<size_t>(n),
                   Range::at_least(0.0), "s", "first discharge of each unit (default: offset_step apart)");
    p.duration = pc.number_required("duration", Range::positive(), "s", "protocol length");
    for (int i = 0; i < n; ++i)
      require_input(1.0 / p.rates[i] > pulse, pc.where("rates") + ": unit " + std::to_string(i + 1) +
                                                  "'s interval is not longer than stimulus.duration");
  } else {
    read_discharges(pc, p, n, pulse);
  }
}

void read_output(Config out, Settings& s) {
  const Settings d;
  const int n = s.n_units;
  s.output_step =
      out.number("time_step", d.output_step, Range::positive(), "s", "time step of the alpha_i(t) samples");
  require_input(s.output_step <= s.protocol.duration, out.where("time_step") + ": longer than the protocol");
  // Bounds that keep a typo from asking for terabytes (the samples are held in memory).
  const double n_t = s.protocol.duration / s.output_step + 1.0;
  require_input(n_t <= kMaxSamples && n_t * n <= kMaxValues,
                out.where("time_step") + ": " + num(n_t) + " samples per unit for " + std::to_string(n) +
                    " units exceed the limits (" + num(kMaxSamples) + " per unit, " + num(kMaxValues) +
                    " in all)");
  std::vector<double> plot_def;
  for (int u : d.plot_units)
    if (u <= n) plot_def.push_back(u);
  const auto pu =
      out.numbers("plot_units", plot_def, 0, Range::closed(1, n), "1", "units drawn by --plot (1-based)");
  s.plot_units.clear();
  for (double u : pu) s.plot_units.push_back(static_cast<int>(std::lround(u)));
}

// Every key of the config, in the order of the schema; `rec` and `tw` receive the sections the
// derived values are recorded into (a section is taken once).
Settings parse(Config& cfg, const std::string& innervation_override, Config& rec, Config& tw) {
  const Settings d;
  Settings s;
  read_pool(cfg.child("pool"), s, innervation_override);
  rec = cfg.child("recruitment");
  read_recruitment(rec, cfg, s);
  read_membrane(cfg.child("membrane"), s.model.membrane);
  read_stimulus(cfg.child("stimulus"), s.model.stimulus);
  read_bridges(cfg.child("cross_bridges"), s.model.bridges);
  read_solver(cfg.child("solver"), s.solver);
  read_normalisation(cfg.child("normalisation"), s);
  tw = cfg.child("twitch");
  read_twitch(tw, s);
  read_protocol(cfg.child("protocol"), s);
  s.threads = static_cast<int>(
      cfg.integer("threads", d.threads, 1, 256, "worker threads (results do not depend on it)"));
  read_output(cfg.child("output"), s);
  Config ck = cfg.child("checkpoint");
  s.checkpoint_every =
      static_cast<int>(ck.integer("every_units", d.checkpoint_every, 0, kMaxUnits,
                                  "write a checkpoint after this many finished units (0: never)"));
  return s;
}

// --- derived values (after parsing).

// The size principle: thresholds proportional to the shape, scaled to largest_threshold or so that
// calibration_recruited units are recruited at calibration_drive.
void derive_thresholds(Settings& s, const Config& cfg) {
  const RecruitmentParams& r = s.recruitment;
  std::vector<double> shape =
      r.thresholds == ThresholdShape::size ? s.sizes : exponential_shape(s.n_units, r.range);
  if (r.largest_threshold) {
    const double mx = *std::max_element(shape.begin(), shape.end());
    require_input(mx > 0, cfg.where("recruitment.thresholds") + ": unit sizes must be positive");
    for (double& x : shape) x *= *r.largest_threshold / mx;
    s.thresholds = shape;
    return;
  }
  try {
    int achieved = 0;
    s.thresholds = calibrate_thresholds(shape, r.calibration_drive, r.calibration_recruited, &achieved);
    if (achieved != r.calibration_recruited)
      s.notes.push_back("units " + std::to_string(achieved) + " and " +
                        std::to_string(r.calibration_recruited) + " (by size) tie, so " +
                        std::to_string(achieved) + " rather than " + std::to_string(r.calibration_recruited) +
                        " units are recruited at drive " + num(r.calibration_drive));
  } catch (const InputError& e) {
    throw InputError(cfg.where("recruitment.calibration_recruited") + ": " + e.what());
  }
}

// The slowest and the fastest unit's rate sets (model.bridges.span): given, or calibrated to the
// times to peak and the twitch force ratio (Sect. 2.3.3).
void derive_twitch_span(Settings& s, const Config& cfg) {
  if (s.span_given) {
    s.model.bridges.span = *s.span_given;
    return;
  }
  try {
    s.span = calibrate_twitch_span(s.model, s.solver, s.tetanus, s.twitch, s.twitch_targets);
  } catch (const InputError& e) {
    throw InputError(cfg.where("twitch.force_ratio") + ": " + e.what() +
                     "; lower it or use amplitudes \"uniform\"");
  } catch (const RuntimeError& e) {
    throw InputError(cfg.where("twitch.time_to_peak_first") + ": the twitch calibration fails: " + e.what());
  }
  s.span_derived = true;
  s.model.bridges.span = s.span.span;
}

// The gain of Eq. 14 when the config has none, and for gain_from "force" the force figures of the
// pool as configured (Settings::force and a note).
void derive_gain(Settings& s, const Config& cfg) {
  const int n = s.n_units;
  const bool given = s.recruitment.gain.has_value();
  const double cal_drive = s.recruitment.calibration_drive;
  auto where = [&cfg](const std::string& key) { return cfg.where("recruitment." + key); };
  if (s.recruitment.gain_from == GainFrom::full_drive) {
    if (given) return;
    try {
      s.pool.gain = gain_for_full_drive(s.thresholds, s.peak_rates, s.pool.min_rate);
    } catch (const InputError& e) {
      throw InputError(where("gain") + ": " + e.what());
    }
    s.gain_derived = true;
    return;
  }
  const ForceCalibration& fc = s.force_calibration;
  ForceFigures& ff = s.force;
  int achieved = 0;
  double drive = 0.0;
  try {
    drive = drive_recruiting(s.thresholds, fc.recruited, &achieved);
  } catch (const InputError& e) {
    throw InputError(where("calibration_force_recruited") + ": " + e.what());
  }
  if (achieved != fc.recruited)
    s.notes.push_back("units " + std::to_string(achieved) + " and " + std::to_string(fc.recruited) +
                      " tie in threshold, so the force calibration recruits " + std::to_string(achieved) + " units");
  const auto [s_lo, s_hi] = std::minmax_element(s.scaling.begin(), s.scaling.end());
  const double f_hi = *std::max_element(s.peak_rates.begin(), s.peak_rates.end());
  std::shared_ptr<const MeanActivityTable> table;
  try {
    table = std::make_shared<const MeanActivityTable>(s.model, s.solver, s.tetanus, fc.table, s.pool.min_rate, f_hi,
                                                      *s_lo, *s_hi, s.threads);
  } catch (const RuntimeError& e) {
    throw InputError(where("gain_from") +
                     ": the force calibration needs steady trains of every rate from f^m to "
                     "the highest peak rate, which the model does not give: " +
                     e.what());
  }
  const std::vector<double> scaling = s.scaling;
  const ForcePool pool{s.sizes, s.thresholds, s.peak_rates, s.pool.min_rate,
                       [table, scaling](int unit, double rate) { return (*table)(rate, scaling[unit]); }};
  ff.reference = fc.reference;
  const double tetanic = tetanic_force(pool);
  const double reference = fc.reference == ForceReference::tetanic ? tetanic : peak_force(pool);
  ff.reference_share = reference / tetanic;
  ff.fraction = fc.fraction;
  if (!given) {
    try {
      s.pool.gain = gain_for_force(pool, drive, fc.fraction * reference, reference);
    } catch (const InputError& e) {
      throw InputError(where("calibration_force_fraction") + ": " + e.what() +
                       " (maximal force: every unit at " +
                       (fc.reference == ForceReference::tetanic ? "alpha = 1" : "its peak rate") +
                       "); change it, calibration_force_recruited or calibration_force_reference, or set "
                       "recruitment.gain or gain_from");
    }
    s.gain_derived = true;
  }
  ff.drive = drive_at_force(pool, s.pool.gain, fc.fraction * reference);
  ff.recruited = count_recruited(s.thresholds, ff.drive);
  ff.calibration_drive = cal_drive;
  ff.calibration_drive_share = pool_force(pool, s.pool.gain, cal_drive) / reference;
  ff.calibration_drive_recruited = count_recruited(s.thresholds, cal_drive);
  ff.computed = true;

  char ref[96], reached[128], buf[512];
  if (fc.reference == ForceReference::tetanic)
    std::snprintf(ref, sizeof ref, "every unit at alpha = 1");
  else
    std::snprintf(ref, sizeof ref, "every unit at its peak rate: %.1f %% of the tetanic force", 100.0 * ff.reference_share);
  if (ff.drive > 1.0)
    std::snprintf(reached, sizeof reached, "is not reached by drive 1");
  else
    std::snprintf(reached, sizeof reached, "is reached at drive %.4f, where %d of %d units are recruited", ff.drive,
                  ff.recruited, n);
  std::snprintf(buf, sizeof buf, "%s %.1f Hz, %g %% of the maximal force (%s) %s; at drive %g (%d units) the pool makes %.1f %%",
                s.gain_derived ? "force calibration: g_e =" : "force: with g_e =", s.pool.gain, 100.0 * fc.fraction, ref,
                reached, cal_drive, ff.calibration_drive_recruited, 100.0 * ff.calibration_drive_share);
  s.notes.push_back(buf);
}

// Checks that need the peak rates: the shortest interval of a drive protocol, the discharges per unit.
void check_rates(const Settings& s, const Config& cfg) {
  const Protocol& p = s.protocol;
  double fastest = 0.0;
  if (p.kind == ProtocolKind::drive) fastest = *std::max_element(s.peak_rates.begin(), s.peak_rates.end());
  if (p.kind == ProtocolKind::drive)
    require_input(
        (1.0 - s.pool.cv * s.pool.z_clip) / fastest > s.model.stimulus.duration,
        cfg.where("recruitment.cv") +
            ": the shortest possible interval at the highest peak rate is not longer than stimulus.duration");
  if (p.kind == ProtocolKind::fixed_rates) fastest = *std::max_element(p.rates.begin(), p.rates.end());
  require_input(fastest * p.duration <= kMaxSamples,
                cfg.where("protocol.duration") + ": more than " + num(kMaxSamples) + " discharges per unit");
}
}  // namespace

std::vector<double> interpolate_over_units(int n, double first, double last) {
  std::vector<double> v(static_cast<size_t>(n), first);
  for (int i = 0; i < n && n > 1; ++i) v[i] = first + (last - first) * i / (n - 1);
  return v;
}

std::vector<double> Settings::output_times() const {
  const long n = static_cast<long>(std::floor(protocol.duration / output_step * (1.0 + 1e-12)));
  std::vector<double> t(static_cast<size_t>(n) + 1);
  for (long k = 0; k <= n; ++k) t[k] = output_step * static_cast<double>(k);
  return t;
}

Settings parse_settings(Config& cfg, const std::string& innervation_override) {
  Config rec = Config::empty(), tw = Config::empty();
  return parse(cfg, innervation_override, rec, tw);
}

void derive_settings(Settings& s, const Config& cfg) {
  if (s.innervation.empty()) s.sizes = exponential_sizes(s.n_units, s.first_size, s.size_ratio);
  derive_thresholds(s, cfg);
  s.peak_rates = peak_rates(s.thresholds, s.recruitment.peak_rate_first, s.recruitment.peak_rate_last);
  if (s.recruitment.gain) s.pool.gain = *s.recruitment.gain;
  derive_twitch_span(s, cfg);
  const SlowToFast& span = s.model.bridges.span;
  s.scaling = s.rate_scaling ? *s.rate_scaling : interpolate_over_units(s.n_units, span.slow, span.fast);
  check_rates(s, cfg);
  if (s.protocol.kind == ProtocolKind::drive) derive_gain(s, cfg);
}

Settings read_settings(Config& cfg, const std::string& innervation_override) {
  Config rec = Config::empty(), tw = Config::empty();
  Settings s = parse(cfg, innervation_override, rec, tw);
  derive_settings(s, cfg);
  if (s.gain_derived) rec.record("gain", s.pool.gain);
  if (s.span_derived) {
    tw.record("scaling_first", s.span.span.slow);
    tw.record("scaling_last", s.span.span.fast);
    if (s.twitch_targets.amplitudes == TwitchAmplitudes::calibrated)
      tw.record("kca_on_factor_last", s.span.span.kca_on_fast);
  }
  return s;
}

json derived_twitch(const Settings& s) {
  if (!s.span_derived) return json::object();
  const TwitchSpan& c = s.span;
  auto end = [](const TwitchEnd& e) {
    return json{{"scaling", e.scaling},
                {"time_to_peak", e.twitch.time_to_peak},
                {"peak_a2", e.twitch.peak},
                {"a2max", e.a2max},
                {"peak_alpha", e.peak_alpha}};
  };
  return json{{"scaling_first", c.span.slow},
              {"scaling_last", c.span.fast},
              {"kca_on_factor_last", c.span.kca_on_fast},
              {"first", end(c.first)},
              {"last", end(c.last)},
              {"size_ratio", s.twitch_targets.size_ratio},
              {"force_ratio", c.force_ratio},
              {"twitches_simulated", c.evaluations}};
}

std::vector<std::vector<double>> discharge_trains(const Settings& s, std::uint64_t seed) {
  const Protocol& p = s.protocol;
  std::vector<std::vector<double>> trains(static_cast<size_t>(s.n_units));
  for (int i = 0; i < s.n_units; ++i) {
    if (p.kind == ProtocolKind::drive)
      trains[i] = drive_discharges(s.pool, p.drive, s.thresholds[i], s.peak_rates[i], p.duration, unit_seed(seed, i));
    else if (p.kind == ProtocolKind::fixed_rates)
      trains[i] = periodic_discharges(p.rates[i], p.offsets[i], p.duration);
    else
      trains[i] = p.discharges[i];
  }
  return trains;
}

}  // namespace mumodel::activity
