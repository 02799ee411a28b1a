// SPDX-License-Identifier: GPL-3.0-or-later
// metrics fibre-angles: each head's fibre angles against the occlusal plane (sagittal and frontal
// projections, Gaudy et al. 2000's conventions) from the mesh's a0, beside its mean line from the
// insertion centroid to the origin centroid; JSON.
#include <cstdio>

#include "commands.hpp"
#include "mumodel/masseter/jaw.hpp"

namespace {

using namespace mumodel;

struct Head {
  std::string set, origin, insertion;
  int side = 1;  // +1 left, -1 right: the config's default "left"
};

json angles_json(const masseter::LineAngles& a, const Vec3& d) {
  return {{"sagittal_deg", a.sagittal_deg},
          {"frontal_deg", a.frontal_deg},
          {"plane_deg", a.plane_deg},
          {"direction", {d[0], d[1], d[2]}}};
}

const std::vector<std::int64_t>& named(const std::map<std::string, std::vector<std::int64_t>>& sets,
                                       const std::string& name, const std::string& what,
                                       const std::string& path) {
  auto it = sets.find(name);
  require_input(it != sets.end() && !it->second.empty(),
                path + ": no (or an empty) " + what + " '" + name + "'");
  return it->second;
}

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
  std::vector<Config> heads = cfg.children(
      "heads", json(),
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
  const Vec3 n(nv_[0], nv_[1], nv_[2]);
  const Mesh m = read_mesh(mesh_);
  json out = {{"mesh", mesh_}, {"occlusal_normal", nv_}, {"heads", json::object()}};
  std::string msg;
  for (const Head& h : heads_) {
    const auto& cells = named(m.cell_sets, h.set, "cell set", mesh_);
    const Vec3 d = masseter::mean_fibre_direction(m, cells, n);
    const Vec3 o = masseter::node_centroid(m, named(m.node_sets, h.origin, "node set", mesh_));
    const Vec3 i = masseter::node_centroid(m, named(m.node_sets, h.insertion, "node set", mesh_));
    const auto fa = masseter::line_angles(d, n, h.side), la = masseter::line_angles(o - i, n, h.side);
    out["heads"][h.set] = {{"fibres", angles_json(fa, d)},
                           {"line", angles_json(la, (o - i).normalized())},
                           {"origin_centroid_m", {o[0], o[1], o[2]}},
                           {"insertion_centroid_m", {i[0], i[1], i[2]}},
                           {"line_length_m", (o - i).norm()},
                           {"cells", cells.size()}};
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s%s %.1f/%.1f deg (line %.1f/%.1f)", msg.empty() ? "" : ", ",
                  h.set.c_str(), fa.sagittal_deg, fa.frontal_deg, la.sagittal_deg, la.frontal_deg);
    msg += buf;
  }
  TextWriter tw(ctx.output());
  tw.out() << out.dump(2) << "\n";
  tw.commit();
  ctx.message("fibre-angles (sagittal/frontal): " + msg + " -> " + ctx.output());
}

}  // namespace

std::unique_ptr<mumodel::Kernel> metrics_tool::make_fibre_angles() { return std::make_unique<FibreAngles>(); }
