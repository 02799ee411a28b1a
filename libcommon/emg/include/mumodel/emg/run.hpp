// SPDX-License-Identifier: GPL-3.0-or-later
// The emg tool's work as one function: read mesh, scaffolds, innervation and activity; compute
// MUAP templates and signals with the settings the kernel read; write emg.h5 (+ CSV, PNG, BDF,
// summary).
#pragma once
#include <string>

#include "mumodel/emg/simulate.hpp"

namespace mumodel {
class RunContext;
}

namespace mumodel::emg {

// The run's files besides -o (the run context's output): the four inputs, all required, and
// the optional extra outputs (empty: not written).
struct Files {
  std::string mesh, scaffolds, innervation, activity;
  std::string csv, plot, summary, bdf;
};

// Every input checked before anything is written; `ctx` gives -o, the seed, progress, the config
// (its keys name what is wrong, the derived values are recorded into it) and the provenance.
void run(RunContext& ctx, const Settings& s, const Files& f);

}  // namespace mumodel::emg
