// SPDX-License-Identifier: GPL-3.0-or-later
// mesh import: Gmsh 4.1 ASCII .msh to mesh.h5; physical groups become named sets.
#include "commands.hpp"
#include "mumodel/geometry/fields.hpp"
#include "mumodel/geometry/gmsh.hpp"

namespace {

using namespace mumodel;

class Import : public Kernel {
 public:
  unsigned common_options() const override { return kOutput | kConfig | kQuiet | kPrintDefaults; }
  void declare(CLI::App& sub) override {
    sub.add_option("input", input_, "Gmsh mesh (MSH 4.1 ASCII: gmsh -format msh41)");
    sub.add_option("--scale", scale_option_,
                   "file units to metres, e.g. 1e-3 for mm (overrides config 'scale')")
        ->check(positive_finite());
  }
  void configure(Config& cfg, const CommonOptions& o) override {
    scale_ = cfg.number("scale", mesh_tool::kMetresPerFileUnit, Range::positive(), "m per file unit",
                        "factor from the file's length unit to metres");
    if (scale_option_) {
      scale_ = *scale_option_;
      cfg.record("scale", scale_);
    }
    fields_ = geometry::field_spec_from_config(cfg);
    fields_source_ = o.config;
  }
  void check_usage(const RunContext&) const override {
    if (input_.empty()) throw InputError("no input mesh given (mesh import FILE.msh -o mesh.h5)");
  }
  void run(RunContext& ctx) override {
    Mesh m = geometry::read_gmsh(input_, scale_);
    geometry::apply_fields(m, fields_, fields_source_.empty() ? input_ : fields_source_);
    ctx.add_input(input_);
    write_mesh(ctx.output(), m, ctx.provenance());
    ctx.message("import: " + std::to_string(m.n_cells()) + " " + to_string(m.cell_type) + " cells, " +
                std::to_string(m.n_nodes()) + " nodes, " + std::to_string(m.cell_sets.size()) +
                " cell sets, " + std::to_string(m.side_sets.size()) + " side sets -> " + ctx.output());
  }

 private:
  std::string input_, fields_source_;
  std::optional<double> scale_option_;
  double scale_ = 1.0;
  geometry::FieldSpec fields_;
};

}  // namespace

std::unique_ptr<mumodel::Kernel> mesh_tool::make_import() { return std::make_unique<Import>(); }
