// SPDX-License-Identifier: GPL-3.0-or-later
// mesh fibres --laplace: replace a mesh's fibre field a0 by the normalised gradient of a Laplace
// potential between two node sets (phi = 0 on --from, 1 on --to), so any geometry gets a0.
#include <iostream>
#include <memory>

#include "mumodel/cli.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/geometry/laplace_fibres.hpp"
#include "mumodel/print_defaults.hpp"

namespace {

using namespace mumodel;

struct FibresArgs {
  CommonOptions common;
  std::string input;
  bool laplace = false;
  std::string from, to;
};

std::function<void()> setup_fibres(CLI::App& sub) {
  auto a = std::make_shared<FibresArgs>();
  add_common(sub, a->common, kOutput | kConfig | kQuiet | kPrintDefaults, false);
  sub.add_option("input", a->input, "mesh.h5 whose fibre field is replaced");
  sub.add_flag("--laplace", a->laplace, "a0 = grad phi / |grad phi|, phi harmonic between the two node sets (the only method)");
  sub.add_option("--from", a->from, "node set held at phi = 0 (overrides config 'from'; default origin)");
  sub.add_option("--to", a->to, "node set held at phi = 1 (overrides config 'to'; default insertion)");
  return [a]() {
    Config cfg = a->common.config.empty() ? Config::empty() : Config::from_file(a->common.config);
    geometry::LaplaceOptions opt;
    opt.from_set = cfg.string("from", opt.from_set, {}, "node set held at phi = 0");
    opt.to_set = cfg.string("to", opt.to_set, {}, "node set held at phi = 1");
    opt.min_gradient = cfg.number("min_gradient", opt.min_gradient, Range::positive(), "1",
                                  "|grad phi| times the cell diameter below which a cell's a0 is undefined");
    const std::string location = cfg.string("location", "cell", {"cell", "node"},
                                            "cell: one a0 per cell; node: per node, tangent to the free surface");
    opt.location = location == "node" ? FieldLocation::node : FieldLocation::cell;
    if (!a->from.empty()) {
      opt.from_set = a->from;
      cfg.record("from", a->from);
    }
    if (!a->to.empty()) {
      opt.to_set = a->to;
      cfg.record("to", a->to);
    }
    cfg.finish();
    if (mumodel::print_defaults_if_asked(cfg, a->common)) return;
    require_input(a->laplace, "--laplace: the fibre field method must be given (the only one is --laplace)");
    require_input(!a->input.empty(), "input: a mesh.h5 is required");
    require_input(!a->common.output.empty(), "-o: an output file is required");
    check_output_path(a->common.output);
    Mesh m = read_mesh(a->input);
    const auto r = geometry::laplace_fibres(m, opt, a->input);
    m.fibre_location = opt.location;
    m.fibre_direction = opt.location == FieldLocation::node ? r.node_direction : r.direction;
    cfg.record("derived", json{{"cells_from_neighbours", r.cells_from_neighbours}});
    Provenance prov = Provenance::current(cfg.effective());
    prov.add_input(a->input);
    write_mesh(a->common.output, m, prov);
    const std::string filled =
        r.cells_from_neighbours == 0
            ? ""
            : "; " + std::to_string(r.cells_from_neighbours) + " cells lie wholly in a set (phi constant) and take their neighbours' a0";
    const std::string where = opt.location == FieldLocation::node ? " (on the " + std::to_string(m.n_nodes()) + " nodes)" : "";
    Progress(a->common.quiet, "fibres").message("fibres: Laplace a0 on " + std::to_string(m.n_cells()) + " cells" + where +
                                                " ('" + opt.from_set + "' -> '" + opt.to_set + "')" + filled + " -> " +
                                                a->common.output);
  };
}

mumodel::Subcommand reg("fibres", "fibre field of any mesh: normalised gradient of a Laplace potential between two node sets",
                        setup_fibres);

}  // namespace
