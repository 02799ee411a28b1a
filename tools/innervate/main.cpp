// SPDX-License-Identifier: GPL-3.0-or-later
// innervate: virtual innervation of fibre scaffolds into motor units (Steps 2-3, Eqs. 9-12).
//   innervate scaffolds.h5 -c innervate.json --seed 1 -o innervation.h5
#include <sstream>

#include "mumodel/anatomy/innervate.hpp"
#include "mumodel/anatomy/tool_support.hpp"
#include "mumodel/cli.hpp"
#include "mumodel/scaffolds.hpp"

using namespace mumodel;

int main(int argc, char** argv) {
  CommonOptions o;
  std::string input;
  return run_tool("innervate",
                  "Groups fibre scaffolds into motor units (Eq. 9 ratios, Eqs. 10-12 territories); writes innervation.h5",
                  argc, argv, [&](CLI::App& app) {
    app.add_option("scaffolds", input, "scaffolds.h5 (from fibre-track)");
    add_common(app, o, kAllCommon, false);
    return [&] {
      Config cfg = anatomy::load_config(o);
      anatomy::InnervateSettings s = anatomy::read_innervate_settings(cfg);
      if (anatomy::finish_config(cfg, o)) return;
      require_input(!input.empty(), "the scaffolds.h5 input is required");
      const Scaffolds sc = read_scaffolds(input);
      Vec3 rule_point;
      anatomy::with_file(input, [&] { return anatomy::resolve_anchor_rule(sc, s, &rule_point); });
      Progress progress(o.quiet, "innervate", s.pool.n_units);
      anatomy::InnervateReport rep;
      const Innervation v = anatomy::with_file(input, [&] {
        return anatomy::innervate_all(sc.seeds, s, o.seed, &progress, &rep);
      });
      const auto& r = rep.ratios;
      std::ostringstream msg;
      msg << sc.size() << " scaffolds, " << v.n_units << " units, r_IR = " << r.r_ir;
      if (r.shortfall > 0) msg << "; ceiling rounding overshoots by " << r.shortfall << ": the last units take what is left";
      if (r.uninnervated > 0) msg << "; " << r.uninnervated << " scaffolds stay uninnervated";
      msg << "; R grown " << rep.r_growths << " times, D " << rep.d_growths << " times";
      progress.message(msg.str());
      json derived{{"ir_1", r.ir_1}, {"ir_tot", r.ir_tot}, {"r_ir", r.r_ir},
                   {"n_scaffolds", sc.size()}, {"shortfall", r.shortfall},
                   {"uninnervated", r.uninnervated}, {"anchor_seed", rep.anchor_seed},
                   {"anchor", {v.anchor.x(), v.anchor.y(), v.anchor.z()}},
                   {"r_growths", rep.r_growths}, {"d_growths", rep.d_growths}, {"seed", o.seed}};
      if (s.anchor_rule) derived["anchor_rule_point"] = {rule_point.x(), rule_point.y(), rule_point.z()};
      cfg.record("derived", derived);
      Provenance prov = Provenance::current(cfg.effective());
      prov.add_input(input);
      write_innervation(o.output, v, prov);
    };
  });
}
