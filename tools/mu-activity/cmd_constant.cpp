// SPDX-License-Identifier: GPL-3.0-or-later
// `mu-activity constant`: the status-quo spatially constant activity (Sect. 2.3.3) from an
// activity artefact and the units' volume shares (kappa.h5 or innervation.h5); with --tetanic the
// maximal activation (every unit tetanic at the drive's peak) on the same protocol.
#include <iostream>

#include "commands.hpp"
#include "mumodel/activity/constant.hpp"
#include "mumodel/activity/output.hpp"
#include "mumodel/artefact.hpp"
#include "mumodel/cli.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/kappa.hpp"

namespace mu_activity {

Action setup_constant(CLI::App& sub) {
  struct Opts {
    mumodel::CommonOptions common;
    std::string activity, kappa, innervation, csv;
    bool tetanic = false;
  };
  auto o = std::make_shared<Opts>();
  mumodel::add_common(sub, o->common, mumodel::kOutput | mumodel::kQuiet, true);
  sub.add_option("--activity", o->activity, "activity.h5 of the motor units (kind motor-units)")->required();
  auto* k = sub.add_option("--kappa", o->kappa, "kappa.h5: shares from the volume fractions weighted by micro-point counts");
  auto* v = sub.add_option("--innervation", o->innervation, "innervation.h5: shares from the scaffolds per unit");
  k->excludes(v);
  auto* tet = sub.add_flag("--tetanic", o->tetanic,
                           "every unit tetanic at the drive's peak: alpha(t) = E(t) / max E (the maximal force; no shares)");
  tet->excludes(k);
  tet->excludes(v);
  sub.add_option("--csv", o->csv, "also write time, drive and alpha_const as CSV");
  return [o]() {
    mumodel::require_input(o->tetanic || !o->kappa.empty() || !o->innervation.empty(),
                           "constant: give --kappa or --innervation for the volume shares (or --tetanic)");
    mumodel::check_output_path(o->common.output);
    if (!o->csv.empty()) mumodel::check_output_path(o->csv);
    const mumodel::Activity units = mumodel::read_activity(o->activity);
    if (o->tetanic) {
      const mumodel::Activity c = mumodel::activity::tetanic_activity(units, o->activity);
      mumodel::Provenance prov = mumodel::Provenance::current({{"tetanic", true}});
      prov.add_input(o->activity);
      if (!o->csv.empty()) mumodel::activity::write_activity_csv(o->csv, c);
      mumodel::write_activity(o->common.output, c, prov);
      if (!o->common.quiet)
        std::cerr << "mu-activity: tetanic activity (every unit at alpha = 1 at the drive's peak); wrote "
                  << o->common.output << "\n";
      return;
    }
    std::vector<double> w;
    std::string source;
    if (!o->kappa.empty()) {
      w = mumodel::activity::kappa_volume_shares(mumodel::read_kappa(o->kappa));
      source = o->kappa;
    } else {
      w = mumodel::read_innervation(o->innervation).volume_shares();
      source = o->innervation;
    }
    const mumodel::Activity c = mumodel::activity::constant_activity(units, w, source);
    mumodel::json params = {{"weights_from", o->kappa.empty() ? "innervation" : "kappa"}};
    mumodel::Provenance prov = mumodel::Provenance::current(params);
    prov.add_input(o->activity);
    prov.add_input(source);
    if (!o->csv.empty()) mumodel::activity::write_activity_csv(o->csv, c);
    mumodel::write_activity(o->common.output, c, prov);
    if (!o->common.quiet)
      std::cerr << "mu-activity: constant activity from " << units.n_units() << " units, peak "
                << c.alpha.maxCoeff() << "; wrote " << o->common.output << "\n";
  };
}

}  // namespace mu_activity
