// SPDX-License-Identifier: GPL-3.0-or-later
// mesh masseter: the parametric two-head masseter of one side (hex8, aponeurosis layers, a0
// along the lines of action; default lines: ArtiSynth dynjaw, Hannam et al. 2008).
#include <sstream>

#include "commands.hpp"
#include "mumodel/geometry/laplace_fibres.hpp"
#include "mumodel/masseter/geometry.hpp"

namespace {

using namespace mumodel;

// The masseter's a0 for fibres 'laplace': the geometry area's Laplace field between the two sets
// (the tool is where the two areas meet; the masseter area reaches only core).
MatX3 laplace_a0(const Mesh& m, const std::string& from_set, const std::string& to_set) {
  geometry::LaplaceOptions opt;
  opt.from_set = from_set;
  opt.to_set = to_set;
  return geometry::laplace_fibres(m, opt, "mesh masseter").direction;
}

class Masseter : public Kernel {
 public:
  unsigned common_options() const override { return kOutput | kConfig | kQuiet | kPrintDefaults; }
  void declare(CLI::App& sub) override {
    sub.add_option("--side", side_, "left or right (overrides config 'side'; right mirrors x)")
        ->check(CLI::IsMember({"left", "right"}));
    sub.add_option("--cell-size", cell_size_, "target hex edge length [m] (overrides config 'cell_size')")
        ->check(positive_finite());
  }
  void configure(Config& cfg, const CommonOptions&) override {
    spec_ = masseter::masseter_spec_from_config(cfg, side_);
    if (cell_size_ > 0) {
      spec_.cell_size = cell_size_;
      cfg.record("cell_size", cell_size_);
    }
  }
  void check_usage(const RunContext& ctx) const override {
    if (ctx.output().empty()) throw InputError("-o: an output file is required");
  }
  void run(RunContext& ctx) override {
    const Mesh m = masseter::make_masseter(spec_, laplace_a0);
    write_mesh(ctx.output(), m, ctx.provenance());
    std::ostringstream msg;
    msg.precision(4);
    msg << "masseter (" << name_of(spec_.side, masseter::kSides) << ", "
        << name_of(spec_.architecture, masseter::kArchitectures) << "): " << m.n_cells() << " hex8 cells, "
        << m.n_nodes() << " nodes, cross-section " << masseter::total_cross_section(spec_) * 1e6
        << " mm^2; fibres to the occlusal plane:";
    for (const auto& h : spec_.heads) {
      const auto [lo, hi] = masseter::head_angle_range(m, h.name, spec_.occlusal_slope_deg);
      msg << " " << h.name << " " << lo << "-" << hi << " deg";
    }
    msg << " -> " << ctx.output();
    ctx.message(msg.str());
  }

 private:
  std::string side_;
  double cell_size_ = 0;
  masseter::MasseterSpec spec_;
};

}  // namespace

std::unique_ptr<mumodel::Kernel> mesh_tool::make_masseter() { return std::make_unique<Masseter>(); }
