// SPDX-License-Identifier: GPL-3.0-or-later
// mesh sets: adds node sets (boxes, or proximity to a surface file or a cell set) and, on
// request, the interface sets between cell sets to an existing mesh.h5.
#include <iostream>
#include <memory>
#include <sstream>

#include "mumodel/cli.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/geometry/node_sets.hpp"
#include "mumodel/print_defaults.hpp"

namespace {

using namespace mumodel;

struct SetsArgs {
  CommonOptions common;
  std::string input;
};

std::function<void()> setup_sets(CLI::App& sub) {
  auto a = std::make_shared<SetsArgs>();
  sub.add_option("input", a->input, "mesh.h5 to add the sets to (any mesh tool's output)");
  add_common(sub, a->common, kOutput | kConfig | kQuiet | kPrintDefaults, false);
  return [a]() {
    Config cfg = a->common.config.empty() ? Config::empty() : Config::from_file(a->common.config);
    const double scale = cfg.number("scale", 1.0, Range::positive(), "m per file unit",
                                    "default file length unit of the 'near' surfaces, to metres");
    const bool interfaces = cfg.boolean(
        "interfaces", false, "add node and side sets 'interface:A:B' for cell sets A, B that share faces");
    const auto specs = geometry::node_set_specs_from_config(cfg, "node_sets", scale);
    cfg.finish();
    if (mumodel::print_defaults_if_asked(cfg, a->common)) return;
    require_input(!a->input.empty(),
                  "input: a mesh file is required (mesh sets MESH.h5 -c sets.json -o out.h5)");
    require_input(!a->common.output.empty(), "-o: an output file is required");
    require_input(!specs.empty() || interfaces,
                  cfg.source() + ": no 'node_sets' and no 'interfaces': nothing to add");
    check_output_path(a->common.output);
    Mesh m = read_mesh(a->input);
    const std::size_t before = m.node_sets.size();
    if (interfaces) geometry::add_interface_sets(m);
    geometry::add_node_sets(m, specs, cfg.source());
    validate_mesh(m, a->input);
    Provenance prov = Provenance::current(cfg.effective());
    prov.add_input(a->input);
    for (const auto& s : specs)
      if (s.kind == geometry::NodeSetSpec::Kind::near_surface) prov.add_input(s.surface);
    write_mesh(a->common.output, m, prov);
    std::ostringstream msg;
    msg << "sets: " << m.node_sets.size() - before << " node sets added";
    for (const auto& s : specs) msg << ", '" << s.name << "' " << m.node_sets.at(s.name).size() << " nodes";
    msg << " -> " << a->common.output;
    Progress(a->common.quiet, "sets").message(msg.str());
  };
}

mumodel::Subcommand reg("sets", "add node sets (boxes, proximity to a surface or a cell set) to a mesh.h5",
                        setup_sets);

}  // namespace
