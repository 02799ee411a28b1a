// SPDX-License-Identifier: GPL-3.0-or-later
// A default-constructed Settings (and FibreSettings) is what parsing the empty config gives: the
// defaults live in the structs' initialisers and no reader keeps a literal of its own. Parsing
// derives nothing; derive_settings, called on its own, gives the thresholds, peak rates, gain and
// scalings computed here by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "mumodel/activity/fibres.hpp"
#include "mumodel/activity/settings.hpp"
#include "mumodel/config.hpp"
#include "mumodel/errors.hpp"

using namespace mumodel;
using namespace mumodel::activity;

TEST(ActivityConfigDefaults, SettingsAreTheParsedDefaults) {
  Config cfg = Config::empty();
  const Settings p = parse_settings(cfg), d;
  cfg.finish();
  EXPECT_EQ(p.n_units, d.n_units);
  EXPECT_EQ(p.innervation, d.innervation);
  EXPECT_EQ(p.first_size, d.first_size);
  EXPECT_EQ(p.size_ratio, d.size_ratio);
  const RecruitmentParams& r = p.recruitment;
  EXPECT_EQ(r.thresholds, d.recruitment.thresholds);
  EXPECT_EQ(r.range, d.recruitment.range);
  EXPECT_EQ(r.largest_threshold, d.recruitment.largest_threshold);
  EXPECT_EQ(r.calibration_drive, d.recruitment.calibration_drive);
  EXPECT_EQ(r.calibration_recruited, d.recruitment.calibration_recruited);
  EXPECT_EQ(r.peak_rate_first, d.recruitment.peak_rate_first);
  EXPECT_EQ(r.peak_rate_last, d.recruitment.peak_rate_last);
  EXPECT_EQ(r.gain, d.recruitment.gain);
  EXPECT_EQ(r.gain_from, d.recruitment.gain_from);
  EXPECT_EQ(p.pool.min_rate, d.pool.min_rate);
  EXPECT_EQ(p.pool.cv, d.pool.cv);
  EXPECT_EQ(p.pool.z_clip, d.pool.z_clip);
  EXPECT_EQ(p.force_calibration.fraction, d.force_calibration.fraction);
  EXPECT_EQ(p.force_calibration.recruited, d.force_calibration.recruited);
  EXPECT_EQ(p.force_calibration.reference, d.force_calibration.reference);
  EXPECT_EQ(p.force_calibration.table.rate_nodes, d.force_calibration.table.rate_nodes);
  EXPECT_EQ(p.force_calibration.table.scaling_nodes, d.force_calibration.table.scaling_nodes);
  const MembraneParams& m = p.model.membrane;
  EXPECT_EQ(m.k, d.model.membrane.k);
  EXPECT_EQ(m.a, d.model.membrane.a);
  EXPECT_EQ(m.eps0, d.model.membrane.eps0);
  EXPECT_EQ(m.mu1, d.model.membrane.mu1);
  EXPECT_EQ(m.mu2, d.model.membrane.mu2);
  EXPECT_EQ(m.time_unit, d.model.membrane.time_unit);
  EXPECT_EQ(p.model.stimulus.amplitude, d.model.stimulus.amplitude);
  EXPECT_EQ(p.model.stimulus.duration, d.model.stimulus.duration);
  const CrossBridgeParams& b = p.model.bridges;
  for (auto [got, want] : {std::pair{b.k0_on, d.model.bridges.k0_on},
                           {b.k0_off, d.model.bridges.k0_off},
                           {b.kCa_on, d.model.bridges.kCa_on},
                           {b.kCa_off, d.model.bridges.kCa_off},
                           {b.f, d.model.bridges.f},
                           {b.f_back, d.model.bridges.f_back},
                           {b.h, d.model.bridges.h},
                           {b.h_back, d.model.bridges.h_back},
                           {b.g, d.model.bridges.g},
                           {b.g_back, d.model.bridges.g_back},
                           {b.r0, d.model.bridges.r0},
                           {b.ca50, d.model.bridges.ca50}})
    EXPECT_EQ(got, want);
  EXPECT_EQ(p.solver.rtol, d.solver.rtol);
  EXPECT_EQ(p.solver.atol, d.solver.atol);
  EXPECT_EQ(p.solver.linear_solver, d.solver.linear_solver);
  EXPECT_EQ(p.solver.max_steps, d.solver.max_steps);
  EXPECT_EQ(p.solver.max_step, d.solver.max_step);
  EXPECT_EQ(p.tetanus.rate, d.tetanus.rate);
  EXPECT_EQ(p.tetanus.max_periods, d.tetanus.max_periods);
  EXPECT_EQ(p.tetanus.tolerance, d.tetanus.tolerance);
  EXPECT_EQ(p.tetanus.samples, d.tetanus.samples);
  EXPECT_EQ(p.twitch.window, d.twitch.window);
  EXPECT_EQ(p.twitch.sample_step, d.twitch.sample_step);
  const TwitchTargets& t = p.twitch_targets;
  EXPECT_EQ(t.ttp_first, d.twitch_targets.ttp_first);
  EXPECT_EQ(t.ttp_last, d.twitch_targets.ttp_last);
  EXPECT_EQ(t.force_ratio, d.twitch_targets.force_ratio);
  EXPECT_EQ(t.size_ratio, d.twitch_targets.size_ratio);
  EXPECT_EQ(t.amplitudes, d.twitch_targets.amplitudes);
  EXPECT_FALSE(p.span_given);
  EXPECT_FALSE(p.rate_scaling);
  EXPECT_EQ(p.protocol.kind, d.protocol.kind);
  EXPECT_EQ(p.protocol.drive.time(), d.protocol.drive.time());
  EXPECT_EQ(p.protocol.drive.value(), d.protocol.drive.value());
  EXPECT_EQ(p.protocol.duration, d.protocol.duration);
  EXPECT_EQ(p.output_step, d.output_step);
  EXPECT_EQ(p.plot_units, d.plot_units);
  EXPECT_EQ(p.threads, d.threads);
  EXPECT_EQ(p.checkpoint_every, d.checkpoint_every);
  // Parsing derives nothing.
  EXPECT_TRUE(p.sizes.empty());
  EXPECT_TRUE(p.thresholds.empty());
  EXPECT_TRUE(p.peak_rates.empty());
  EXPECT_TRUE(p.scaling.empty());
  EXPECT_FALSE(p.gain_derived);
  EXPECT_FALSE(p.span_derived);
  // The masseter pool of Sect. 2.3.3: 34 and 25 of 50 units, Eq. 9's 8 -> 53, the 0.375 ramp over
  // 0.6 s, and the discharge variability Fuglevand 1993 gives (docs/activity.md).
  EXPECT_EQ(d.recruitment.calibration_recruited, 34);
  EXPECT_EQ(d.force_calibration.recruited, 25);
  EXPECT_EQ(d.size_ratio, 6.625);
  EXPECT_EQ(d.twitch_targets.size_ratio, d.size_ratio);
  EXPECT_EQ(d.protocol.drive(0.3), d.recruitment.calibration_drive);
  EXPECT_EQ(d.protocol.duration, 0.6);
  EXPECT_EQ(d.pool.cv, 0.2);
}

// The fixed-rates keys, which the default (drive) protocol does not read.
TEST(ActivityConfigDefaults, FixedRatesAreTheParsedDefaults) {
  Config cfg(json::parse(R"({"pool": {"units": 5}, "protocol": {"kind": "fixed-rates", "duration": 0.5}})"),
             "test");
  const Settings p = parse_settings(cfg), d;
  cfg.finish();
  EXPECT_EQ(p.protocol.kind, ProtocolKind::fixed_rates);
  EXPECT_EQ(p.protocol.rates, d.protocol.rates);
  EXPECT_EQ(p.protocol.offset_step, d.protocol.offset_step);
  const std::vector<double> offsets = {0.0, 0.01, 0.02, 0.03, 0.04};
  ASSERT_EQ(p.protocol.offsets.size(), offsets.size());
  for (size_t i = 0; i < offsets.size(); ++i) EXPECT_DOUBLE_EQ(p.protocol.offsets[i], offsets[i]);
  EXPECT_EQ(p.plot_units, std::vector<int>({1}));     // the default's units within the pool
  EXPECT_EQ(p.recruitment.calibration_recruited, 3);  // round(0.68 * 5)
  EXPECT_EQ(p.force_calibration.recruited, 3);        // round(2.5), half away from zero
}

TEST(ActivityConfigDefaults, FibreSettingsAreTheParsedDefaults) {
  Config cfg = Config::empty();
  const FibreSettings p = read_fibre_settings(cfg, UnitModel{}), d;
  cfg.finish();
  EXPECT_EQ(p.mono.surface_to_volume, d.mono.surface_to_volume);
  EXPECT_EQ(p.mono.capacitance, d.mono.capacitance);
  EXPECT_EQ(p.mono.conductivity, d.mono.conductivity);
  EXPECT_EQ(p.mono.dx, d.mono.dx);
  EXPECT_EQ(p.mono.dt, d.mono.dt);
  EXPECT_EQ(p.mono.splitting, d.mono.splitting);
  EXPECT_EQ(p.mono.diffusion, d.mono.diffusion);
  EXPECT_EQ(p.mono.arrival_threshold, d.mono.arrival_threshold);
  EXPECT_EQ(p.stimulation, d.stimulation);
  EXPECT_EQ(p.junction_offset, d.junction_offset);
  EXPECT_EQ(p.zone_width, d.zone_width);
  EXPECT_EQ(p.fill_empty, d.fill_empty);
  EXPECT_EQ(p.voters, d.voters);
  EXPECT_EQ(p.per_unit, d.per_unit);
  EXPECT_EQ(p.threads, d.threads);
  const json e = cfg.effective();
  EXPECT_EQ(e["splitting"], "strang");
  EXPECT_EQ(e["diffusion"], "crank-nicolson");
  EXPECT_EQ(e["stimulation"], "central");
  EXPECT_EQ(e["voters"], "scaffold");
}

// Every choice is an enum whose names the config accepts and records.
TEST(ActivityConfigDefaults, ChoicesAreEnums) {
  Config cfg(json::parse(R"({"recruitment": {"thresholds": "exponential", "gain_from": "full-drive",
                                             "calibration_force_reference": "tetanic"},
                             "solver": {"linear_solver": "band"}, "twitch": {"amplitudes": "uniform"},
                             "protocol": {"kind": "discharges", "discharges": [[0.1], [], [0.2]], "duration": 0.3},
                             "pool": {"units": 3}})"),
             "test");
  const Settings p = parse_settings(cfg);
  cfg.finish();
  EXPECT_EQ(p.recruitment.thresholds, ThresholdShape::exponential);
  EXPECT_EQ(p.recruitment.gain_from, GainFrom::full_drive);
  EXPECT_EQ(p.force_calibration.reference, ForceReference::tetanic);
  EXPECT_EQ(p.solver.linear_solver, LinearSolver::band);
  EXPECT_EQ(p.twitch_targets.amplitudes, TwitchAmplitudes::uniform);
  EXPECT_EQ(p.protocol.kind, ProtocolKind::discharges);
  EXPECT_EQ(cfg.effective()["protocol"]["kind"], "discharges");
  Config fc(
      json::parse(R"({"splitting": "godunov", "diffusion": "backward-euler", "stimulation": "instantaneous",
                            "voters": "nodes"})"),
      "test");
  const FibreSettings f = read_fibre_settings(fc, UnitModel{});
  EXPECT_EQ(f.mono.splitting, Splitting::godunov);
  EXPECT_EQ(f.mono.diffusion, Diffusion::backward_euler);
  EXPECT_EQ(f.stimulation, Stimulation::instantaneous);
  EXPECT_EQ(f.voters, Voters::nodes);
}

// derive_settings on its own, against values by hand: Eq. 9's sizes 2, 4, 8 (first 2, ratio 4
// over 3 units); thresholds proportional to them with the largest 0.8 (0.2, 0.4, 0.8); peak rates
// linear in threshold from 30 to 60 Hz (30, 40, 60); Fuglevand's gain (60 - 7) / (1 - 0.8) = 265
// Hz; the given span's scalings linear over the units (0.5, 1.25, 2).
TEST(ActivityDeriveSettings, ThresholdsRatesGainAndScalingsByHand) {
  Settings s;
  s.n_units = 3;
  s.first_size = 2.0;
  s.size_ratio = 4.0;
  s.recruitment.largest_threshold = 0.8;
  s.recruitment.peak_rate_first = 30.0;
  s.recruitment.peak_rate_last = 60.0;
  s.recruitment.gain_from = GainFrom::full_drive;
  s.span_given = SlowToFast{0.5, 2.0, 3.0};
  derive_settings(s, Config::empty("test"));
  const double sizes[] = {2, 4, 8}, thresholds[] = {0.2, 0.4, 0.8}, rates[] = {30, 40, 60},
               scaling[] = {0.5, 1.25, 2};
  ASSERT_EQ(s.thresholds.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.sizes[i], sizes[i], 1e-14);
    EXPECT_NEAR(s.thresholds[i], thresholds[i], 1e-15);
    EXPECT_NEAR(s.peak_rates[i], rates[i], 1e-12);
    EXPECT_NEAR(s.scaling[i], scaling[i], 1e-15);
  }
  EXPECT_NEAR(s.pool.gain, 265.0, 1e-9);
  EXPECT_TRUE(s.gain_derived);
  EXPECT_FALSE(s.span_derived);
  EXPECT_EQ(s.model.bridges.span.kca_on_fast, 3.0);
  EXPECT_FALSE(s.force.computed);  // full-drive: no force figures
  EXPECT_TRUE(s.notes.empty());

  // A given gain stays; the thresholds calibrated instead: 2 of 3 recruited at E = 0.5, which sits
  // at the geometric mean of R_2 and R_3, R_i = size_i * 0.5 / sqrt(4 * 8).
  s.recruitment.largest_threshold.reset();
  s.recruitment.calibration_drive = 0.5;
  s.recruitment.calibration_recruited = 2;
  s.recruitment.gain = 100.0;
  s.gain_derived = false;
  derive_settings(s, Config::empty("test"));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.thresholds[i], sizes[i] * 0.5 / std::sqrt(32.0), 1e-15);
  EXPECT_EQ(s.pool.gain, 100.0);
  EXPECT_FALSE(s.gain_derived);
}

// The messages of the derive step name the config's keys.
TEST(ActivityDeriveSettings, FailuresNameTheKey) {
  Settings s;
  s.n_units = 3;
  s.recruitment.calibration_recruited = 4;  // more than the pool has
  s.span_given = SlowToFast{};
  try {
    derive_settings(s, Config::empty("run.json"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("run.json: key 'recruitment.calibration_recruited': ", 0), 0u)
        << e.what();
  }
}
