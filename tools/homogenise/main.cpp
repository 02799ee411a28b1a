// SPDX-License-Identifier: GPL-3.0-or-later
// homogenise: motor-unit volume fractions kappa_i at evaluation points (Step 4, Eq. 13).
//   homogenise mesh.h5 scaffolds.h5 innervation.h5 -c homogenise.json -o kappa.h5
//   homogenise mesh.h5 --part left_a,left_b sc-left.h5 inn-left.h5 --part right sc-right.h5 inn-right.h5 -o
//   kappa.h5
#include <sstream>

#include "mumodel/anatomy/homogenise.hpp"
#include "mumodel/anatomy/tool_support.hpp"
#include "mumodel/cli.hpp"

using namespace mumodel;

namespace {

std::vector<std::string> split_sets(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    require_input(!name.empty(), "--part: '" + list + "' is not a comma-separated list of cell-set names");
    out.push_back(name);
  }
  require_input(!out.empty() && list.back() != ',',
                "--part: '" + list + "' is not a comma-separated list of cell-set names");
  return out;
}

// What a run left out, after its count of micro points.
std::string tail(const anatomy::HomogeniseReport& rep) {
  std::ostringstream msg;
  if (rep.uninnervated_points > 0)
    msg << "; " << rep.uninnervated_points << " uninnervated micro points ignored";
  if (rep.empty_points > 0) {
    msg << "; " << rep.empty_points << " evaluation points received no micro point";
    msg << (rep.filled_points > 0 ? " (filled from the nearest)" : " (passive)");
  }
  return msg.str();
}

json derived(const anatomy::HomogeniseReport& rep) {
  return json{{"micro_points", rep.micro_points},
              {"uninnervated_points", rep.uninnervated_points},
              {"empty_points", rep.empty_points},
              {"filled_points", rep.filled_points}};
}

}  // namespace

int main(int argc, char** argv) {
  CommonOptions o;
  std::string mesh_path, sc_path, inn_path;
  std::vector<std::string> part_args;
  return run_tool(
      "homogenise",
      "Motor-unit volume fractions kappa_i by nearest-evaluation-point voting (Eq. 13); writes kappa.h5",
      argc, argv, [&](CLI::App& app) {
        app.add_option("mesh", mesh_path, "mesh.h5");
        app.add_option("scaffolds", sc_path, "scaffolds.h5 (one muscle: the whole mesh)");
        app.add_option("innervation", inn_path, "innervation.h5");
        app.add_option("--part", part_args,
                       "SETS SCAFFOLDS INNERVATION: one muscle of several in the mesh, on the cells of the "
                       "comma-separated "
                       "cell sets SETS (repeat per muscle; cells in no part get no motor unit)")
            ->expected(3)
            ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
        add_common(app, o, kOutput | kConfig | kQuiet | kPrintDefaults, false);
        return [&] {
          Config cfg = anatomy::load_config(o);
          const anatomy::HomogeniseSettings s = anatomy::read_homogenise_settings(cfg);
          if (anatomy::finish_config(cfg, o)) return;
          if (!part_args.empty()) {
        require_input(part_args.size() % 3 == 0, "--part takes three values each time: SETS SCAFFOLDS INNERVATION");
            require_input(
                sc_path.empty() && inn_path.empty(),
                "give either scaffolds.h5 innervation.h5 or --part SETS SCAFFOLDS INNERVATION, not both");
            require_input(!mesh_path.empty(), "the mesh.h5 input is required");
          } else {
            require_input(!mesh_path.empty() && !sc_path.empty() && !inn_path.empty(),
                          "three inputs are required: mesh.h5 scaffolds.h5 innervation.h5");
          }
          const Mesh mesh = read_mesh(mesh_path);
          Provenance prov;
          Kappa k;
          std::ostringstream msg;
          if (part_args.empty()) {
            const Scaffolds sc = read_scaffolds(sc_path);
            const Innervation inn = read_innervation(inn_path);
            anatomy::with_file(inn_path, [&] { validate_innervation(inn, sc.size(), inn_path); });
            anatomy::HomogeniseReport rep;
            k = anatomy::homogenise(mesh, sc, inn, s, &rep);
            msg << rep.micro_points << " micro points onto " << k.size() << " evaluation points (" << k.rule
                << ")" << tail(rep);
            cfg.record("derived", derived(rep));
            prov = Provenance::current(cfg.effective());
            prov.add_input(mesh_path);
            prov.add_input(sc_path);
            prov.add_input(inn_path);
          } else {
            const std::size_t n = part_args.size() / 3;
            std::vector<Scaffolds> sc(n);
            std::vector<Innervation> inn(n);
            std::vector<anatomy::HomogenisePart> parts(n);
            json recorded = json::array();
            for (std::size_t p = 0; p < n; ++p) {
              parts[p].cell_sets = split_sets(part_args[3 * p]);
              sc[p] = read_scaffolds(part_args[3 * p + 1]);
              inn[p] = read_innervation(part_args[3 * p + 2]);
              anatomy::with_file(part_args[3 * p + 2],
                                 [&] { validate_innervation(inn[p], sc[p].size(), part_args[3 * p + 2]); });
              parts[p].scaffolds = &sc[p];
              parts[p].innervation = &inn[p];
              recorded.push_back({{"cell_sets", parts[p].cell_sets},
                                  {"scaffolds", part_args[3 * p + 1]},
                                  {"innervation", part_args[3 * p + 2]}});
            }
            std::vector<anatomy::HomogeniseReport> reps;
            k = anatomy::with_file(mesh_path,
                                   [&] { return anatomy::homogenise_parts(mesh, parts, s, &reps); });
            msg << n << " parts onto " << k.size() << " evaluation points (" << k.rule << ")";
            json d = json::array();
            for (std::size_t p = 0; p < n; ++p) {
              msg << "; part " << p + 1 << " (" << part_args[3 * p] << "): " << reps[p].micro_points
                  << " micro points" << tail(reps[p]);
              d.push_back(derived(reps[p]));
            }
            cfg.record("parts", recorded);
            cfg.record("derived", json{{"parts", d}});
            prov = Provenance::current(cfg.effective());
            prov.add_input(mesh_path);
            for (std::size_t p = 0; p < n; ++p) {
              prov.add_input(part_args[3 * p + 1]);
              prov.add_input(part_args[3 * p + 2]);
            }
          }
          Progress progress(o.quiet, "homogenise");
          progress.message(msg.str());
          write_kappa(o.output, k, prov);
        };
      });
}
