// SPDX-License-Identifier: GPL-3.0-or-later
// metrics fibre-angles: each head's fibre angles against the occlusal plane (sagittal and frontal
// projections, Gaudy et al. 2000's conventions) from the mesh's a0, beside its mean line from the
// insertion centroid to the origin centroid; JSON.
#include <iostream>
#include <memory>

#include "mumodel/artefact.hpp"
#include "mumodel/cli.hpp"
#include "mumodel/errors.hpp"
#include "mumodel/masseter/jaw.hpp"

namespace {

using namespace mumodel;

struct AnglesArgs {
  CommonOptions common;
  std::string mesh;
};

struct Head {
  std::string set, origin, insertion;
  int side = 1;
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

}  // namespace

static Subcommand reg_angles(
    "fibre-angles", "each head's fibre angles against the occlusal plane (Gaudy et al. 2000's projections)",
    [](CLI::App& sub) {
      auto a = std::make_shared<AnglesArgs>();
      sub.add_option("--mesh", a->mesh, "mesh.h5 with cell a0 (mesh fibres --laplace)");
      add_common(sub, a->common, kOutput | kConfig | kQuiet | kPrintDefaults, false);
      return [a]() {
        Config cfg = a->common.config.empty() ? Config::empty() : Config::from_file(a->common.config);
        // The BodyParts3D occlusal plane: through the lower incisal point and the mesiobuccal cusps of
        // both lower first molars (pipelines/masseter/jaw.md).
        const auto nv =
            cfg.numbers("occlusal_normal", {0.001, -0.172, 0.985}, 3, Range::any(), "1",
                        "upward normal of the occlusal plane (body frame: x left, y posterior, z up)");
        std::vector<Head> heads;
        for (Config h : cfg.children("heads")) {
          Head x;
          x.set = h.string("set", "", {}, "cell set of the head");
          x.origin = h.string("origin", "", {}, "node set of its origin");
          x.insertion = h.string("insertion", "", {}, "node set of its insertion");
          const std::string side =
              h.string("side", "left", {"left", "right"}, "side of the head (lateral direction)");
          x.side = side == "left" ? 1 : -1;
          if (x.set.empty() || x.origin.empty() || x.insertion.empty())
            h.fail("set", "'set', 'origin' and 'insertion' names");
          heads.push_back(x);
        }
        if (heads.empty())
          for (const char* side : {"left", "right"})
            for (const char* head : {"superficial", "deep"}) {
              const std::string s = std::string(side) + "_" + head;
              heads.push_back({s, s + "_origin", s + "_insertion", std::string(side) == "left" ? 1 : -1});
            }
        cfg.finish();
        if (a->common.print_defaults) {
          std::cout << cfg.effective().dump(2) << "\n";
          return;
        }
        const Vec3 n(nv[0], nv[1], nv[2]);
        require_input(n.norm() > 0, a->common.config + ": 'occlusal_normal' must not be zero");
        require_input(!a->mesh.empty(), "--mesh: a mesh.h5 is required");
        require_input(!a->common.output.empty(), "-o: an output angles.json is required");
        check_output_path(a->common.output);
        const Mesh m = read_mesh(a->mesh);
        json out = {{"mesh", a->mesh}, {"occlusal_normal", nv}, {"heads", json::object()}};
        std::string msg;
        for (const Head& h : heads) {
          const auto& cells = named(m.cell_sets, h.set, "cell set", a->mesh);
          const Vec3 d = masseter::mean_fibre_direction(m, cells, n);
          const Vec3 o = masseter::node_centroid(m, named(m.node_sets, h.origin, "node set", a->mesh));
          const Vec3 i = masseter::node_centroid(m, named(m.node_sets, h.insertion, "node set", a->mesh));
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
        TextWriter tw(a->common.output);
        tw.out() << out.dump(2) << "\n";
        tw.commit();
        Progress(a->common.quiet, "fibre-angles")
            .message("fibre-angles (sagittal/frontal): " + msg + " -> " + a->common.output);
      };
    });
