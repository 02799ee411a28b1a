// SPDX-License-Identifier: GPL-3.0-or-later
// mesh sets: adds cell sets (boxes), node sets (boxes, or proximity to a surface file or a cell
// set) and, on request, the interface sets between cell sets to an existing mesh.h5.
#include <sstream>

#include "commands.hpp"
#include "mumodel/geometry/cell_sets.hpp"
#include "mumodel/geometry/node_sets.hpp"

namespace {

using namespace mumodel;

// Without the key no interface sets are added (a mesh keeps the sets it has).
constexpr bool kAddInterfaces = false;

class Sets : public Kernel {
 public:
  unsigned common_options() const override { return kOutput | kConfig | kQuiet | kPrintDefaults; }
  void declare(CLI::App& sub) override {
    sub.add_option("input", input_, "mesh.h5 to add the sets to (any mesh tool's output)");
  }
  void configure(Config& cfg, const CommonOptions&) override {
    const double scale =
        cfg.number("scale", mesh_tool::kMetresPerFileUnit, Range::positive(), "m per file unit",
                   "default file length unit of the 'near' surfaces, to metres");
    interfaces_ = cfg.boolean("interfaces", kAddInterfaces,
                              "add node and side sets 'interface:A:B' for cell sets A, B that share faces");
    cell_specs_ = geometry::cell_set_specs_from_config(cfg, "cell_sets");
    specs_ = geometry::node_set_specs_from_config(cfg, "node_sets", scale);
  }
  void check_usage(const RunContext& ctx) const override {
    require_input(!input_.empty(),
                  "input: a mesh file is required (mesh sets MESH.h5 -c sets.json -o out.h5)");
    require_input(!ctx.output().empty(), "-o: an output file is required");
    require_input(
        !specs_.empty() || !cell_specs_.empty() || interfaces_,
        ctx.config().source() + ": no 'cell_sets', no 'node_sets' and no 'interfaces': nothing to add");
  }
  void run(RunContext& ctx) override {
    Mesh m = read_mesh(input_);
    const std::size_t before = m.node_sets.size();
    // Cell sets first: the interfaces and the node sets' 'of' and 'near_set' can use them.
    geometry::add_cell_sets(m, cell_specs_, ctx.config().source());
    if (interfaces_) geometry::add_interface_sets(m);
    geometry::add_node_sets(m, specs_, ctx.config().source());
    validate_mesh(m, input_);
    ctx.add_input(input_);
    for (const auto& s : specs_)
      if (s.kind == geometry::NodeSetSpec::Kind::near_surface) ctx.add_input(s.surface);
    write_mesh(ctx.output(), m, ctx.provenance());
    std::ostringstream msg;
    msg << "sets: ";
    if (!cell_specs_.empty()) {
      msg << cell_specs_.size() << " cell sets added";
      for (const auto& s : cell_specs_)
        msg << ", '" << s.name << "' " << m.cell_sets.at(s.name).size() << " cells";
      msg << "; ";
    }
    msg << m.node_sets.size() - before << " node sets added";
    for (const auto& s : specs_) msg << ", '" << s.name << "' " << m.node_sets.at(s.name).size() << " nodes";
    msg << " -> " << ctx.output();
    ctx.message(msg.str());
  }

 private:
  std::string input_;
  bool interfaces_ = false;
  std::vector<geometry::CellSetSpec> cell_specs_;
  std::vector<geometry::NodeSetSpec> specs_;
};

}  // namespace

std::unique_ptr<mumodel::Kernel> mesh_tool::make_sets() { return std::make_unique<Sets>(); }
