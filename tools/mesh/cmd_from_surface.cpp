// SPDX-License-Identifier: GPL-3.0-or-later
// mesh from-surface: tet4 mesh of a closed surface (OBJ, OFF, STL, PLY), or of several as cell
// sets of one conforming mesh, by CGAL Mesh_3, with a size parameter, a unit scale, fields (a0,
// gamma by regions) and node sets by boxes or proximity.
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "mumodel/cli.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/geometry/fields.hpp"
#include "mumodel/geometry/surface_mesh.hpp"
#include "mumodel/print_defaults.hpp"

namespace {

using namespace mumodel;

struct SurfaceArgs {
  CommonOptions common;
  std::string input;
  double scale = 0, size = 0;
};

std::function<void()> setup_from_surface(CLI::App& sub) {
  auto a = std::make_shared<SurfaceArgs>();
  sub.add_option(
      "input", a->input,
      "closed triangulated surface: .obj, .off, .stl or .ply (several: config 'surfaces' instead)");
  add_common(sub, a->common, kOutput | kConfig | kSeed | kQuiet | kPrintDefaults, false);
  sub.add_option("--scale", a->scale, "file units to metres, e.g. 1e-3 for mm (overrides config 'scale')")
      ->check(mumodel::positive_finite());
  sub.add_option("--size", a->size,
                 "largest tet circumradius and surface facet size [m] (overrides config 'size')")
      ->check(mumodel::positive_finite());
  return [a]() {
    Config cfg = a->common.config.empty() ? Config::empty() : Config::from_file(a->common.config);
    geometry::SurfaceMeshOptions opt = geometry::surface_mesh_options_from_config(cfg);
    const geometry::FieldSpec fields = geometry::field_spec_from_config(cfg);
    if (a->scale > 0) {
      opt.scale = a->scale;
      cfg.record("scale", a->scale);
    }
    if (a->size > 0) {
      opt.size = a->size;
      cfg.record("size", a->size);
    }
    opt.seed = a->common.seed;
    cfg.finish();
    if (mumodel::print_defaults_if_asked(cfg, a->common)) return;
    require_input(a->input.empty() || opt.parts.empty(),
                  "input: give one surface on the command line or several in config 'surfaces', not both");
    require_input(!a->input.empty() || !opt.parts.empty(), "input: a surface file is required");
    require_input(!a->common.output.empty(), "-o: an output file is required");
    check_output_path(a->common.output);
    {
      std::vector<std::string> sets;
      for (const auto& p : opt.parts) sets.push_back(p.set);
      geometry::require_known_cell_sets(opt.node_sets, sets,
                                        a->common.config.empty() ? "<defaults>" : a->common.config);
    }
    Progress progress(a->common.quiet, "from-surface");
    geometry::SurfaceInfo info;
    const std::string source = a->common.config.empty() ? "<defaults>" : a->common.config;
    Mesh m = opt.parts.empty() ? geometry::mesh_surface(a->input, opt, &info)
                               : geometry::mesh_surfaces(opt, &info);
    geometry::add_node_sets(m, opt.node_sets, source);
    geometry::apply_fields(m, fields, source);
    validate_mesh(m, opt.parts.empty() ? a->input : source);
    json params = cfg.effective();
    if (const json rec = geometry::surface_repair_record(info); !rec.is_null())
      params["surface_repair"] = rec;
    Provenance prov = Provenance::current(params);
    if (opt.parts.empty()) prov.add_input(a->input);
    for (const auto& p : opt.parts) prov.add_input(p.path);
    write_mesh(a->common.output, m, prov);
    const double v = geometry::mesh_volume(m);
    std::ostringstream msg;
    msg.precision(5);
    msg << "from-surface: " << m.n_cells() << " tet4 cells, " << m.n_nodes() << " nodes, volume " << v
        << " m^3 (surface encloses " << info.enclosed_volume << " m^3, "
        << 100.0 * (v - info.enclosed_volume) / info.enclosed_volume << " %)";
    for (const auto& r : info.repairs)
      msg << ", " << r.path << " repaired (" << r.intersecting_pairs << " intersecting face pairs, "
          << r.method << ")";
    if (info.seeded_start && opt.parts.empty())
      msg << ", Mesh_3 started from surface points (its own start missed)";
    for (const auto& [name, cells] : m.cell_sets)
      msg << ", set '" << name << "' " << cells.size() << " cells";
    for (const auto& [name, nodes] : m.node_sets)
      if (name.rfind("interface:", 0) == 0) msg << ", '" << name << "' " << nodes.size() << " nodes";
    // The sets' node counts: the first check that each attachment region caught its face.
    for (const auto& s : opt.node_sets)
      msg << ", '" << s.name << "' " << m.node_sets.at(s.name).size() << " nodes";
    msg << " -> " << a->common.output;
    progress.message(msg.str());
  };
}

mumodel::Subcommand reg("from-surface", "tet4 mesh of a closed surface (OBJ, OFF, STL, PLY) by CGAL Mesh_3",
                        setup_from_surface);

}  // namespace
