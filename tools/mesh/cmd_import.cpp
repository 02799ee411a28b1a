// SPDX-License-Identifier: GPL-3.0-or-later
// mesh import: Gmsh 4.1 ASCII .msh to mesh.h5; physical groups become named sets.
#include <iostream>
#include <memory>

#include "mumodel/cli.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/geometry/fields.hpp"
#include "mumodel/geometry/gmsh.hpp"
#include "mumodel/print_defaults.hpp"

namespace {

using namespace mumodel;

struct ImportArgs {
  CommonOptions common;
  std::string input;
  std::optional<double> scale;
};

std::function<void()> setup_import(CLI::App& sub) {
  auto a = std::make_shared<ImportArgs>();
  sub.add_option("input", a->input, "Gmsh mesh (MSH 4.1 ASCII: gmsh -format msh41)");
  add_common(sub, a->common, kOutput | kConfig | kQuiet | kPrintDefaults, false);
  sub.add_option("--scale", a->scale, "file units to metres, e.g. 1e-3 for mm (overrides config 'scale')")
      ->check(positive_finite());
  return [a]() {
    Config cfg = a->common.config.empty() ? Config::empty() : Config::from_file(a->common.config);
    double scale = cfg.number("scale", 1.0, Range::positive(), "m per file unit",
                              "factor from the file's length unit to metres");
    if (a->scale) {
      scale = *a->scale;
      cfg.record("scale", scale);
    }
    const geometry::FieldSpec fields = geometry::field_spec_from_config(cfg);
    cfg.finish();
    if (mumodel::print_defaults_if_asked(cfg, a->common)) return;
    if (a->input.empty()) throw InputError("no input mesh given (mesh import FILE.msh -o mesh.h5)");
    check_output_path(a->common.output);
    Mesh m = geometry::read_gmsh(a->input, scale);
    geometry::apply_fields(m, fields, a->common.config.empty() ? a->input : a->common.config);
    Provenance prov = Provenance::current(cfg.effective());
    prov.add_input(a->input);
    write_mesh(a->common.output, m, prov);
    Progress(a->common.quiet, "import").message(
        "import: " + std::to_string(m.n_cells()) + " " + to_string(m.cell_type) + " cells, " +
        std::to_string(m.n_nodes()) + " nodes, " + std::to_string(m.cell_sets.size()) + " cell sets, " +
        std::to_string(m.side_sets.size()) + " side sets -> " + a->common.output);
  };
}

mumodel::Subcommand reg("import", "import a Gmsh 4.1 ASCII mesh (hex8, tet4, quad4, tri3); physical groups "
                        "become named sets", setup_import);

}  // namespace
