// SPDX-License-Identifier: GPL-3.0-or-later
// metrics territory: MUNI, MUTA (+ 10th/90th percentiles) and d_c of an innervation
// (Sect. 2.3.3, REFERENCE readings 8-9), as JSON, a per-unit CSV and a per-fibre CSV.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "mumodel/activity.hpp"
#include "mumodel/anatomy/territory.hpp"
#include "mumodel/anatomy/tool_support.hpp"
#include "mumodel/cli.hpp"
#include "mumodel/innervation.hpp"
#include "mumodel/scaffolds.hpp"

using namespace mumodel;

namespace {

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// Parses "1,3,5" (1-based unit numbers) into flags.
std::vector<char> parse_active_list(const std::string& list, int n_units) {
  std::vector<char> a(n_units, 0);
  std::stringstream ss(list);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    std::size_t used = 0;
    long long u = 0;
    try {
      u = std::stoll(tok, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    require_input(used == tok.size() && used > 0 && u >= 1 && u <= n_units,
                  "--active: '" + tok + "' is not a unit number in 1.." + std::to_string(n_units));
    a[u - 1] = 1;
  }
  return a;
}

std::vector<char> active_from_activity(const std::string& path, const anatomy::TerritorySettings& s, int n_units) {
  const Activity act = read_activity(path);
  require_input(act.n_units() == n_units, path + ": " + std::to_string(act.n_units()) +
                                              " units, but the innervation has " + std::to_string(n_units));
  std::vector<char> a(n_units, 0);
  if (s.activity_time) {
    const std::vector<double> alpha = act.at(*s.activity_time);
    for (int u = 0; u < n_units; ++u) a[u] = alpha[u] > s.active_threshold;
  } else {
    for (Eigen::Index t = 0; t < act.alpha.rows(); ++t)
      for (int u = 0; u < n_units; ++u) a[u] = a[u] || act.alpha(t, u) > s.active_threshold;
  }
  return a;
}

struct Args {
  CommonOptions o;
  std::string scaffolds, innervation, activity, active, units_csv, fibres_csv;
};

void run(const Args& a) {
  Config cfg = anatomy::load_config(a.o);
  const anatomy::TerritorySettings s = anatomy::read_territory_settings(cfg);
  if (anatomy::finish_config(cfg, a.o)) return;
  require_input(!a.scaffolds.empty() && !a.innervation.empty(), "two inputs are required: scaffolds.h5 innervation.h5");
  require_input(a.activity.empty() || a.active.empty(), "give --activity or --active, not both");
  if (!a.units_csv.empty()) check_output_path(a.units_csv);
  if (!a.fibres_csv.empty()) check_output_path(a.fibres_csv);
  const Scaffolds sc = read_scaffolds(a.scaffolds);
  const Innervation inn = read_innervation(a.innervation);
  anatomy::with_file(a.innervation, [&] { validate_innervation(inn, sc.size(), a.innervation); });
  std::vector<char> active(inn.n_units, 1);
  std::string active_source = "all units";
  if (!a.active.empty()) {
    active = parse_active_list(a.active, inn.n_units);
    active_source = "--active " + a.active;
  } else if (!a.activity.empty()) {
    active = active_from_activity(a.activity, s, inn.n_units);
    active_source = a.activity;
  }
  const anatomy::TerritoryResult r = anatomy::with_file(a.scaffolds, [&] {
    return anatomy::territory(sc.seeds, sc.points, sc.offsets, inn.unit, inn.n_units, active, s, a.o.seed);
  });

  json j;
  j["producer"] = producer();
  j["inputs"] = json::array({a.scaffolds, a.innervation});
  if (!a.activity.empty()) j["inputs"].push_back(a.activity);
  j["parameters"] = cfg.effective();
  j["seed"] = a.o.seed;
  j["n_scaffolds"] = sc.size();
  j["n_units"] = inn.n_units;
  j["cross_section"] = {{"area_m2", r.area}, {"area_from", r.area_from_hull ? "convex hull of all seeds" : "config"},
                        {"normal", {r.plane.n.x(), r.plane.n.y(), r.plane.n.z()}}};
  j["muni"] = {{"mean", r.muni}, {"windows", r.window_units}, {"window_m", s.window},
               {"counts", s.count_active_only ? "active units" : "all units"}};
  if (s.per_fibre) {
    std::vector<double> f(r.fibre_muni.begin(), r.fibre_muni.end());
    double mean = 0;
    for (double x : f) mean += x / static_cast<double>(f.size());
    j["muni_per_fibre"] = {{"mean", mean}, {"p10", anatomy::percentile(f, 10)}, {"p90", anatomy::percentile(f, 90)},
                           {"max", f.empty() ? 0.0 : *std::max_element(f.begin(), f.end())}};
  }
  j["muta"] = {{"mean", r.muta_mean}, {"p10", r.muta_p10}, {"p90", r.muta_p90}};
  j["d_c"] = {{"value_m", number_or_null(r.d_c)}, {"active_units", r.n_active}, {"active_from", active_source},
              {"centre_of_mass", {r.centre_of_mass.x(), r.centre_of_mass.y(), r.centre_of_mass.z()}},
              {"active_centroid", {r.active_centroid.x(), r.active_centroid.y(), r.active_centroid.z()}}};

  // Where the recruited fibres lie, per seed plane (e.g. per head of the masseter).
  if (!sc.seed_plane_names.empty()) {
    json planes = json::object();
    for (std::size_t p = 0; p < sc.seed_plane_names.size(); ++p) {
      std::int64_t fibres = 0, active_fibres = 0;
      for (std::int64_t k = 0; k < sc.size(); ++k) {
        if (sc.seed_plane[k] != std::int64_t(p)) continue;
        ++fibres;
        active_fibres += inn.unit[k] >= 0 && active[inn.unit[k]];
      }
      planes[sc.seed_plane_names[p]] = {{"fibres", fibres}, {"active_fibres", active_fibres}};
    }
    j["seed_planes"] = planes;
  }
  // Per cell set of the seeds (e.g. per head, when one plane crossed both): fibres and units there.
  if (!sc.seed_set.empty()) {
    json sets = json::object();
    for (std::size_t i = 0; i < sc.seed_set_names.size(); ++i) {
      std::int64_t fibres = 0, active_fibres = 0;
      std::vector<char> has(inn.n_units, 0);
      for (std::int64_t k = 0; k < sc.size(); ++k) {
        if (sc.seed_set[k] != std::int64_t(i)) continue;
        ++fibres;
        if (inn.unit[k] < 0) continue;
        has[inn.unit[k]] = 1;
        active_fibres += active[inn.unit[k]];
      }
      int units = 0, active_units = 0;
      for (int u = 0; u < inn.n_units; ++u) {
        units += has[u];
        active_units += has[u] && active[u];
      }
      sets[sc.seed_set_names[i]] = {{"fibres", fibres}, {"active_fibres", active_fibres},
                                    {"units", units}, {"active_units", active_units}};
    }
    j["seed_sets"] = sets;
  }

  TextWriter out(a.o.output);
  out.out() << std::setprecision(17) << j.dump(2) << "\n";
  std::unique_ptr<TextWriter> units, fibres;
  if (!a.units_csv.empty()) {
    units = std::make_unique<TextWriter>(a.units_csv);
    auto& u = units->out();
    u << std::setprecision(10) << "unit,fibres,hull_area_m2,muta,active,centroid_x_m,centroid_y_m,centroid_z_m\n";
    for (int i = 0; i < inn.n_units; ++i) {
      const auto& t = r.units[i];
      u << i + 1 << "," << t.fibres << "," << t.hull_area << "," << t.muta << "," << int(t.active) << ","
        << t.centroid.x() << "," << t.centroid.y() << "," << t.centroid.z() << "\n";
    }
  }
  if (!a.fibres_csv.empty()) {
    fibres = std::make_unique<TextWriter>(a.fibres_csv);
    auto& f = fibres->out();
    const bool planes = !sc.seed_plane_names.empty(), sets = !sc.seed_set.empty();
    f << std::setprecision(10) << "fibre,x_m,y_m,z_m,u_m,v_m,unit,active" << (s.per_fibre ? ",muni" : "")
      << (planes ? ",seed_plane" : "") << (sets ? ",seed_set" : "") << "\n";
    for (std::int64_t k = 0; k < sc.size(); ++k) {
      const Vec3 x = sc.seeds.row(k).transpose();
      const Eigen::Vector2d p = r.plane.project(x);
      f << k << "," << x.x() << "," << x.y() << "," << x.z() << "," << p.x() << "," << p.y() << ","
        << (inn.unit[k] >= 0 ? inn.unit[k] + 1 : 0) << "," << int(inn.unit[k] >= 0 && active[inn.unit[k]]);
      if (s.per_fibre) f << "," << r.fibre_muni[k];
      if (planes) f << "," << sc.seed_plane_names[sc.seed_plane[k]];
      if (sets) f << "," << sc.seed_set_names[sc.seed_set[k]];
      f << "\n";
    }
  }
  out.commit();
  if (units) units->commit();
  if (fibres) fibres->commit();
}

mumodel::Subcommand reg("territory", "MUNI, MUTA and d_c of a motor-unit territory distribution", [](CLI::App& sub) {
  auto a = std::make_shared<Args>();
  sub.add_option("scaffolds", a->scaffolds, "scaffolds.h5");
  sub.add_option("innervation", a->innervation, "innervation.h5");
  sub.add_option("--activity", a->activity, "activity.h5: recruited units are those with alpha above active_threshold");
  sub.add_option("--active", a->active, "recruited units as a list of 1-based unit numbers, e.g. 1,2,3");
  sub.add_option("--units-csv", a->units_csv, "per-unit CSV: fibres, hull area [m^2], MUTA, active, centroid [m]");
  sub.add_option("--fibres-csv", a->fibres_csv, "per-fibre CSV: seed x, y, z and cross-section u, v [m], unit (1-based, 0: none), active (0/1), MUNI, seed plane");
  add_common(sub, a->o, kAllCommon, false);
  return [a] { run(*a); };
});

}  // namespace
