// SPDX-License-Identifier: GPL-3.0-or-later
// mesh fibres --laplace: replace a mesh's fibre field a0 by the normalised gradient of a Laplace
// potential between two node sets (phi = 0 on --from, 1 on --to), so any geometry gets a0.
#include "commands.hpp"
#include "mumodel/geometry/laplace_fibres.hpp"
#include "mumodel/geometry/tendon_bands.hpp"

namespace {

using namespace mumodel;

class Fibres : public Kernel {
 public:
  unsigned common_options() const override { return kOutput | kConfig | kQuiet | kPrintDefaults; }
  void declare(CLI::App& sub) override {
    sub.add_option("input", input_, "mesh.h5 whose fibre field is replaced");
    sub.add_flag("--laplace", laplace_,
                 "a0 = grad phi / |grad phi|, phi harmonic between the two node sets (the only method)");
    sub.add_option("--from", from_, "node set held at phi = 0 (overrides config 'from'; default origin)");
    sub.add_option("--to", to_, "node set held at phi = 1 (overrides config 'to'; default insertion)");
    sub.add_option("--of", of_,
                   "cell set the potential is solved on; a0 is replaced there only (overrides config 'of')");
  }
  void configure(Config& cfg, const CommonOptions&) override {
    runs_ = geometry::laplace_runs_from_config(cfg, opt_, from_, to_, of_);
    tendon_ = geometry::tendon_bands_from_config(cfg);
  }
  void check_usage(const RunContext& ctx) const override {
    require_input(laplace_, "--laplace: the fibre field method must be given (the only one is --laplace)");
    require_input(!input_.empty(), "input: a mesh.h5 is required");
    require_input(!ctx.output().empty(), "-o: an output file is required");
  }
  void run(RunContext& ctx) override {
    Mesh m = read_mesh(input_);
    json derived = geometry::apply_laplace_runs(m, runs_, opt_, input_);
    std::string tendon;
    if (!tendon_.empty()) {
      const auto counts = geometry::apply_tendon_bands(m, tendon_, ctx.config().source());
      derived["tendon_cells"] = counts;
      for (size_t i = 0; i < counts.size(); ++i)
        tendon += std::string(i ? ", " : "; tendon (gamma 0): ") + std::to_string(counts[i]) + " cells of '" +
                  tendon_[i].of + "'";
    }
    ctx.config().record("derived", derived);
    ctx.add_input(input_);
    write_mesh(ctx.output(), m, ctx.provenance());
    std::string what;
    for (const geometry::LaplaceRun& run : runs_)
      what += std::string(what.empty() ? "" : ", ") + "'" + run.from + "' -> '" + run.to + "'" +
              (run.of.empty() ? "" : " on '" + run.of + "'");
    const std::int64_t filled = derived.at("cells_from_neighbours").get<std::int64_t>();
    std::string note = filled == 0
                           ? ""
                           : "; " + std::to_string(filled) +
                                 " cells lie wholly in a set (phi constant) and take their neighbours' a0";
    note += tendon;
    const std::string where =
        opt_.location == FieldLocation::node ? " (on the " + std::to_string(m.n_nodes()) + " nodes)" : "";
    ctx.message("fibres: Laplace a0 on " + std::to_string(m.n_cells()) + " cells" + where + " (" + what +
                ")" + note + " -> " + ctx.output());
  }

 private:
  std::string input_, from_, to_, of_;
  bool laplace_ = false;
  geometry::LaplaceOptions opt_;
  std::vector<geometry::LaplaceRun> runs_;
  std::vector<geometry::TendonBand> tendon_;
};

}  // namespace

std::unique_ptr<mumodel::Kernel> mesh_tool::make_fibres() { return std::make_unique<Fibres>(); }
