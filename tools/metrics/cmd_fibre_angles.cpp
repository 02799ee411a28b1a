// SPDX-License-Identifier: GPL-3.0-or-later
// metrics fibre-angles: each head's fibre angles against the occlusal plane (sagittal and frontal
// projections, Gaudy et al. 2000's conventions) from the mesh's a0, beside its mean line from the
// insertion centroid to the origin centroid; JSON.
#include "commands.hpp"
#include "mumodel/masseter/fibre_angles.hpp"

namespace {

using namespace mumodel;

// A head's sets and side; the config's default side is "left" (+1).
using Head = masseter::HeadSets;

class FibreAngles : public Kernel {
 public:
  unsigned common_options() const override { return kOutput | kConfig | kQuiet | kPrintDefaults; }
  void declare(CLI::App& sub) override {
    sub.add_option("--mesh", mesh_, "mesh.h5 with cell a0 (mesh fibres --laplace)");
  }
  void configure(Config& cfg, const CommonOptions&) override;
  void check_usage(const RunContext& ctx) const override {
    require_input(Vec3(nv_[0], nv_[1], nv_[2]).norm() > 0,
                  ctx.options().config + ": 'occlusal_normal' must not be zero");
    require_input(!mesh_.empty(), "--mesh: a mesh.h5 is required");
    require_input(!ctx.output().empty(), "-o: an output angles.json is required");
  }
  void run(RunContext& ctx) override;

 private:
  std::string mesh_;
  std::vector<double> nv_;
  std::vector<Head> heads_;
};

void FibreAngles::configure(Config& cfg, const CommonOptions&) {
  // The BodyParts3D occlusal plane: through the lower incisal point and the mesiobuccal cusps of
  // both lower first molars (pipelines/masseter/jaw.md).
  static const std::vector<double> kBodyParts3dOcclusalNormal = {0.001, -0.172, 0.985};
  nv_ = cfg.numbers("occlusal_normal", kBodyParts3dOcclusalNormal, 3, Range::any(), "1",
                    "upward normal of the occlusal plane (body frame: x left, y posterior, z up)");
  const char* const set_doc = "cell set of the head";
  const char* const origin_doc = "node set of its origin";
  const char* const insertion_doc = "node set of its insertion";
  const char* const side_doc = "side of the head (lateral direction)";
  std::vector<Config> heads =
      cfg.children("heads", json(),
                   "the heads (empty: the jaw's four, left_superficial with left_superficial_origin and "
                   "left_superficial_insertion, left_deep, right_superficial, right_deep)");
  cfg.optional("heads[].set", "string", "", "a cell set name", set_doc);
  cfg.optional("heads[].origin", "string", "", "a node set name", origin_doc);
  cfg.optional("heads[].insertion", "string", "", "a node set name", insertion_doc);
  cfg.optional("heads[].side", "string", "", "\"left\", \"right\"", side_doc, "left");
  for (Config h : heads) {
    Head x;
    x.set = h.string("set", "", {}, set_doc);
    x.origin = h.string("origin", "", {}, origin_doc);
    x.insertion = h.string("insertion", "", {}, insertion_doc);
    x.side = h.choice("side", x.side, {{"left", 1}, {"right", -1}}, side_doc);
    if (x.set.empty() || x.origin.empty() || x.insertion.empty())
      h.fail("set", "'set', 'origin' and 'insertion' names");
    heads_.push_back(x);
  }
  if (heads_.empty())
    for (const char* side : {"left", "right"})
      for (const char* head : {"superficial", "deep"}) {
        const std::string s = std::string(side) + "_" + head;
        heads_.push_back({s, s + "_origin", s + "_insertion", std::string(side) == "left" ? 1 : -1});
      }
}

void FibreAngles::run(RunContext& ctx) {
  const Mesh m = read_mesh(mesh_);
  const masseter::FibreAngles r = masseter::fibre_angles(m, heads_, Vec3(nv_[0], nv_[1], nv_[2]), mesh_);
  TextWriter tw(ctx.output());
  tw.out() << r.summary.dump(2) << "\n";
  tw.commit();
  ctx.message("fibre-angles (sagittal/frontal): " + r.line + " -> " + ctx.output());
}

}  // namespace

std::unique_ptr<mumodel::Kernel> metrics_tool::make_fibre_angles() { return std::make_unique<FibreAngles>(); }
