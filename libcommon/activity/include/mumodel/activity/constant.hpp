// SPDX-License-Identifier: GPL-3.0-or-later
// The status-quo, spatially constant activation of Sect. 2.3.3: alpha_const(t) = sum_i w_i alpha_i(t)
// with w_i the unit's share of the muscle volume, as a one-unit activity artefact (kind "constant");
// and the maximal activation (every unit tetanic, alpha = 1) on the same protocol.
#pragma once
#include <string>
#include <vector>

#include "mumodel/activity.hpp"
#include "mumodel/kappa.hpp"

namespace mumodel::activity {

// Volume shares from kappa: every evaluation point weighs by the micro points that voted for it.
std::vector<double> kappa_volume_shares(const Kappa& k);

// `weights` (one per unit, >= 0, not all 0) are normalised to sum 1; `source` names them in errors.
Activity constant_activity(const Activity& units, std::vector<double> weights, const std::string& source);

// Every unit tetanic at the drive's peak: alpha(t) = E(t) / max E, the same for every unit, so
// the volume shares do not matter (a one-unit activity of kind "constant"). The maximal force
// the force level is calibrated against (S_max, Eq. 4), reached along the submaximal protocol's
// time course so that the quasi-static path is loaded the same way. `source` names the activity.
Activity tetanic_activity(const Activity& units, const std::string& source);

}  // namespace mumodel::activity
