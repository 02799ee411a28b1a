// SPDX-License-Identifier: GPL-3.0-or-later
// mesh masseter: the parametric two-head masseter of one side (hex8, aponeurosis layers, a0
// along the lines of action; default lines: ArtiSynth dynjaw, Hannam et al. 2008).
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "mumodel/cli.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/masseter/geometry.hpp"
#include "mumodel/print_defaults.hpp"

namespace {

using namespace mumodel;

struct MasseterArgs {
  CommonOptions common;
  std::string side;
  double cell_size = 0;
};

std::function<void()> setup_masseter(CLI::App& sub) {
  auto a = std::make_shared<MasseterArgs>();
  add_common(sub, a->common, kOutput | kConfig | kQuiet | kPrintDefaults, false);
  sub.add_option("--side", a->side, "left or right (overrides config 'side'; right mirrors x)")
      ->check(CLI::IsMember({"left", "right"}));
  sub.add_option("--cell-size", a->cell_size, "target hex edge length [m] (overrides config 'cell_size')")
      ->check(mumodel::positive_finite());
  return [a]() {
    Config cfg = a->common.config.empty() ? Config::empty() : Config::from_file(a->common.config);
    masseter::MasseterSpec spec = masseter::masseter_spec_from_config(cfg, a->side);
    if (a->cell_size > 0) {
      spec.cell_size = a->cell_size;
      cfg.record("cell_size", a->cell_size);
    }
    cfg.finish();
    if (mumodel::print_defaults_if_asked(cfg, a->common)) return;
    if (a->common.output.empty()) throw InputError("-o: an output file is required");
    check_output_path(a->common.output);
    const Mesh m = masseter::make_masseter(spec);
    write_mesh(a->common.output, m, Provenance::current(cfg.effective()));
    std::ostringstream msg;
    msg.precision(4);
    msg << "masseter (" << spec.side << ", " << spec.architecture << "): " << m.n_cells() << " hex8 cells, " << m.n_nodes()
        << " nodes, cross-section " << masseter::total_cross_section(spec) * 1e6 << " mm^2; fibres to the occlusal plane:";
    for (const auto& h : spec.heads) {
      const auto [lo, hi] = masseter::head_angle_range(m, h.name, spec.occlusal_slope_deg);
      msg << " " << h.name << " " << lo << "-" << hi << " deg";
    }
    msg << " -> " << a->common.output;
    Progress(a->common.quiet, "masseter").message(msg.str());
  };
}

mumodel::Subcommand reg("masseter",
                        "parametric two-head masseter of one side along lines of action (hex8, SI units)",
                        setup_masseter);

}  // namespace
