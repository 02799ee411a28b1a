// SPDX-License-Identifier: GPL-3.0-or-later
// `mesh fibres`: its config and its potentials applied one after the other (each head of a
// muscle between its own origin and insertion), over laplace_fibres().
#include "mumodel/errors.hpp"
#include "mumodel/geometry/fields.hpp"
#include "mumodel/geometry/laplace_fibres.hpp"

namespace mumodel::geometry {

std::vector<LaplaceRun> laplace_runs_from_config(Config& cfg, LaplaceOptions& opt, const std::string& from,
                                                 const std::string& to, const std::string& of) {
  opt.from_set = cfg.string("from", opt.from_set, {}, "node set held at phi = 0");
  opt.to_set = cfg.string("to", opt.to_set, {}, "node set held at phi = 1");
  opt.min_gradient = cfg.number("min_gradient", opt.min_gradient, Range::positive(), "1",
                                "|grad phi| times the cell diameter below which a cell's a0 is undefined");
  opt.location = cfg.choice("location", opt.location, kFieldLocations,
                            "cell: one a0 per cell; node: per node, tangent to the free surface");
  opt.of = cfg.string("of", opt.of, {}, "cell set the potential is solved on (empty: the whole mesh)");
  if (!from.empty()) {
    opt.from_set = from;
    cfg.record("from", from);
  }
  if (!to.empty()) {
    opt.to_set = to;
    cfg.record("to", to);
  }
  if (!of.empty()) {
    opt.of = of;
    cfg.record("of", of);
  }
  // `runs`: one potential per cell set (each head between its own origin and insertion).
  std::vector<LaplaceRun> runs;
  for (Config r : cfg.children("runs")) {
    LaplaceRun run;
    run.of = r.string("of", "", {}, "cell set of this potential");
    if (run.of.empty()) r.fail("of", "a cell set name");
    run.from = r.string("from", "", {}, "node set held at phi = 0");
    run.to = r.string("to", "", {}, "node set held at phi = 1");
    if (run.from.empty() || run.to.empty()) r.fail(run.from.empty() ? "from" : "to", "a node set name");
    runs.push_back(run);
  }
  if (!runs.empty() && (!from.empty() || !to.empty() || !of.empty() || !opt.of.empty()))
    cfg.fail("runs", "either 'runs' or one potential (--from, --to, --of / 'of'), not both");
  if (!runs.empty() && opt.location != FieldLocation::cell)
    cfg.fail("location", "'cell' with 'runs' (each cell set its own potential)");
  if (runs.empty()) runs.push_back({opt.of, opt.from_set, opt.to_set});
  return runs;
}

json apply_laplace_runs(Mesh& m, const std::vector<LaplaceRun>& runs, const LaplaceOptions& opt,
                        const std::string& source) {
  std::vector<char> done(static_cast<std::size_t>(m.n_cells()), 0);
  std::int64_t filled = 0;
  json per_run = json::array();
  for (const LaplaceRun& run : runs) {
    LaplaceOptions o = opt;
    o.of = run.of;
    o.from_set = run.from;
    o.to_set = run.to;
    const auto r = laplace_fibres(m, o, source);
    if (o.location == FieldLocation::node) {
      m.fibre_location = FieldLocation::node;
      m.fibre_direction = r.node_direction;
    } else {
      if (m.fibre_location != FieldLocation::cell || m.fibre_direction.rows() != m.n_cells()) {
        require_input(run.of.empty(), source + ": its a0 is stored per node; --of replaces cell a0 only");
        m.fibre_direction = MatX3::Zero(m.n_cells(), 3);
      }
      m.fibre_location = FieldLocation::cell;
      for (auto c : r.cells) {
        require_input(!done[c], source + ": cell " + std::to_string(c) + " lies in two runs' cell sets ('" +
                                    run.of + "' and an earlier one)");
        done[c] = 1;
        m.fibre_direction.row(c) = r.direction.row(c);
      }
    }
    filled += r.cells_from_neighbours;
    per_run.push_back(
        json{{"of", run.of}, {"cells", r.cells.size()}, {"cells_from_neighbours", r.cells_from_neighbours}});
  }
  return json{{"cells_from_neighbours", filled}, {"runs", per_run}};
}

}  // namespace mumodel::geometry
