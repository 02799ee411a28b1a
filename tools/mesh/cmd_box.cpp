// SPDX-License-Identifier: GPL-3.0-or-later
// mesh box: structured hex8/tet4/quad4 box with node/side sets per face and region fields.
#include <iostream>
#include <memory>

#include "mumodel/cli.hpp"
#include "mumodel/geometry/box.hpp"
#include "mumodel/print_defaults.hpp"

namespace {

using namespace mumodel;

struct BoxArgs {
  CommonOptions common;
  std::vector<long long> cells;
  std::vector<double> size;
  std::string cell_type;
};

std::function<void()> setup_box(CLI::App& sub) {
  auto a = std::make_shared<BoxArgs>();
  add_common(sub, a->common, kOutput | kConfig | kQuiet | kPrintDefaults, false);
  sub.add_option("--cells", a->cells, "cells per axis NX NY NZ (overrides config 'cells')")
      ->expected(3)->check(CLI::Range(1LL, 1000000LL));
  sub.add_option("--size", a->size, "edge lengths LX LY LZ [m] (overrides config 'size')")
      ->expected(3)->check(positive_finite());
  sub.add_option("--cell-type", a->cell_type, "hex8, tet4 or quad4 (overrides config 'cell_type')")
      ->check(CLI::IsMember({"hex8", "tet4", "quad4"}));
  return [a]() {
    Config cfg = a->common.config.empty() ? Config::empty() : Config::from_file(a->common.config);
    geometry::BoxSpec spec = geometry::box_spec_from_config(cfg);
    if (!a->cells.empty()) {
      for (int d = 0; d < 3; ++d) spec.cells[d] = a->cells[d];
      cfg.record("cells", a->cells);
    }
    if (!a->size.empty()) {
      for (int d = 0; d < 3; ++d) spec.size[d] = a->size[d];
      cfg.record("size", a->size);
    }
    if (!a->cell_type.empty()) {
      spec.cell_type = cell_type_from_string(a->cell_type);
      cfg.record("cell_type", a->cell_type);
    }
    cfg.finish();
    if (mumodel::print_defaults_if_asked(cfg, a->common)) return;
    check_output_path(a->common.output);
    const Mesh m = geometry::make_box(spec);
    write_mesh(a->common.output, m, Provenance::current(cfg.effective()));
    Progress(a->common.quiet, "box").message(
        "box: " + std::to_string(m.n_cells()) + " " + to_string(m.cell_type) + " cells, " +
        std::to_string(m.n_nodes()) + " nodes -> " + a->common.output);
  };
}

mumodel::Subcommand reg("box", "structured box mesh: hex8, tet4 (6 per hex) or quad4 cross-section (z = 0)",
                        setup_box);

}  // namespace
