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
  std::string from, to, of;
};

// One potential: its cell set (empty: the whole mesh) and its two node sets.
struct Run {
  std::string of, from, to;
};

std::function<void()> setup_fibres(CLI::App& sub) {
  auto a = std::make_shared<FibresArgs>();
  add_common(sub, a->common, kOutput | kConfig | kQuiet | kPrintDefaults, false);
  sub.add_option("input", a->input, "mesh.h5 whose fibre field is replaced");
  sub.add_flag("--laplace", a->laplace,
               "a0 = grad phi / |grad phi|, phi harmonic between the two node sets (the only method)");
  sub.add_option("--from", a->from, "node set held at phi = 0 (overrides config 'from'; default origin)");
  sub.add_option("--to", a->to, "node set held at phi = 1 (overrides config 'to'; default insertion)");
  sub.add_option("--of", a->of,
                 "cell set the potential is solved on; a0 is replaced there only (overrides config 'of')");
  return [a]() {
    Config cfg = a->common.config.empty() ? Config::empty() : Config::from_file(a->common.config);
    geometry::LaplaceOptions opt;
    opt.from_set = cfg.string("from", opt.from_set, {}, "node set held at phi = 0");
    opt.to_set = cfg.string("to", opt.to_set, {}, "node set held at phi = 1");
    opt.min_gradient = cfg.number("min_gradient", opt.min_gradient, Range::positive(), "1",
                                  "|grad phi| times the cell diameter below which a cell's a0 is undefined");
    const std::string location =
        cfg.string("location", "cell", {"cell", "node"},
                   "cell: one a0 per cell; node: per node, tangent to the free surface");
    opt.location = location == "node" ? FieldLocation::node : FieldLocation::cell;
    opt.of = cfg.string("of", "", {}, "cell set the potential is solved on (empty: the whole mesh)");
    if (!a->from.empty()) {
      opt.from_set = a->from;
      cfg.record("from", a->from);
    }
    if (!a->to.empty()) {
      opt.to_set = a->to;
      cfg.record("to", a->to);
    }
    if (!a->of.empty()) {
      opt.of = a->of;
      cfg.record("of", a->of);
    }
    // `runs`: one potential per cell set (each head between its own origin and insertion).
    std::vector<Run> runs;
    for (Config r : cfg.children("runs")) {
      Run run;
      run.of = r.string("of", "", {}, "cell set of this potential");
      if (run.of.empty()) r.fail("of", "a cell set name");
      run.from = r.string("from", "", {}, "node set held at phi = 0");
      run.to = r.string("to", "", {}, "node set held at phi = 1");
      if (run.from.empty() || run.to.empty()) r.fail(run.from.empty() ? "from" : "to", "a node set name");
      runs.push_back(run);
    }
    if (!runs.empty() && (!a->from.empty() || !a->to.empty() || !a->of.empty() || !opt.of.empty()))
      cfg.fail("runs", "either 'runs' or one potential (--from, --to, --of / 'of'), not both");
    if (!runs.empty() && opt.location != FieldLocation::cell)
      cfg.fail("location", "'cell' with 'runs' (each cell set its own potential)");
    if (runs.empty()) runs.push_back({opt.of, opt.from_set, opt.to_set});
    cfg.finish();
    if (mumodel::print_defaults_if_asked(cfg, a->common)) return;
    require_input(a->laplace, "--laplace: the fibre field method must be given (the only one is --laplace)");
    require_input(!a->input.empty(), "input: a mesh.h5 is required");
    require_input(!a->common.output.empty(), "-o: an output file is required");
    check_output_path(a->common.output);
    Mesh m = read_mesh(a->input);
    std::vector<char> done(static_cast<std::size_t>(m.n_cells()), 0);
    std::int64_t filled = 0;
    json per_run = json::array();
    for (const Run& run : runs) {
      geometry::LaplaceOptions o = opt;
      o.of = run.of;
      o.from_set = run.from;
      o.to_set = run.to;
      const auto r = geometry::laplace_fibres(m, o, a->input);
      if (o.location == FieldLocation::node) {
        m.fibre_location = FieldLocation::node;
        m.fibre_direction = r.node_direction;
      } else {
        if (m.fibre_location != FieldLocation::cell || m.fibre_direction.rows() != m.n_cells()) {
          require_input(run.of.empty(), a->input + ": its a0 is stored per node; --of replaces cell a0 only");
          m.fibre_direction = MatX3::Zero(m.n_cells(), 3);
        }
        m.fibre_location = FieldLocation::cell;
        for (auto c : r.cells) {
          require_input(!done[c], a->input + ": cell " + std::to_string(c) +
                                      " lies in two runs' cell sets ('" + run.of + "' and an earlier one)");
          done[c] = 1;
          m.fibre_direction.row(c) = r.direction.row(c);
        }
      }
      filled += r.cells_from_neighbours;
      per_run.push_back(json{
          {"of", run.of}, {"cells", r.cells.size()}, {"cells_from_neighbours", r.cells_from_neighbours}});
    }
    cfg.record("derived", json{{"cells_from_neighbours", filled}, {"runs", per_run}});
    Provenance prov = Provenance::current(cfg.effective());
    prov.add_input(a->input);
    write_mesh(a->common.output, m, prov);
    std::string what;
    for (const Run& run : runs)
      what += std::string(what.empty() ? "" : ", ") + "'" + run.from + "' -> '" + run.to + "'" +
              (run.of.empty() ? "" : " on '" + run.of + "'");
    const std::string note =
        filled == 0 ? ""
                    : "; " + std::to_string(filled) +
                          " cells lie wholly in a set (phi constant) and take their neighbours' a0";
    const std::string where =
        opt.location == FieldLocation::node ? " (on the " + std::to_string(m.n_nodes()) + " nodes)" : "";
    Progress(a->common.quiet, "fibres")
        .message("fibres: Laplace a0 on " + std::to_string(m.n_cells()) + " cells" + where + " (" + what +
                 ")" + note + " -> " + a->common.output);
  };
}

mumodel::Subcommand reg(
    "fibres", "fibre field of any mesh: normalised gradient of a Laplace potential between two node sets",
    setup_fibres);

}  // namespace
