// SPDX-License-Identifier: GPL-3.0-or-later
// fibre-track: seeding plus two-way tracing of every scaffold (Eq. 8 or RK4).
#include "mumodel/geometry/fibre_track.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <set>

#include "mumodel/errors.hpp"
#include "mumodel/progress.hpp"

namespace mumodel::geometry {
namespace {

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (const auto& x : v) out += (out.empty() ? "" : sep) + x;
  return out;
}

const char* const kCentreForms =
    "3 numbers, \"centroid\", \"mid_height\" or {\"between\": [node set, node set]}";
const char* const kBetweenExpected = "two node-set names [below, above] (e.g. a head's insertion and origin)";

// `centre`: a point [x, y, z] in m, the rule "centroid" (the default) or "mid_height", or
// {"between": [lower node set, upper node set]}.
void read_centre(Config& cfg, SeedOptions& o, const std::string& doc) {
  switch (cfg.form("centre", kCentreForms, "m", doc)) {
    case Config::Form::absent:
      return;
    case Config::Form::object: {
      Config c = cfg.child("centre");
      const auto b =
          c.strings_optional("between", kBetweenExpected, "the node sets whose gap the plane halves");
      if (!b || b->size() != 2) c.fail("between", kBetweenExpected);
      o.between = *b;
      return;
    }
    case Config::Form::string:
      o.centre_rule = cfg.choice("centre", SeedOptions{}.centre_rule, kCentreRules,
                                 "centroid: the muscle's volume centroid; mid_height: moved along the normal "
                                 "to the middle of the seeded cells' extent");
      return;
    default: {  // a point, or refused as one
      const auto c = cfg.numbers_optional("centre", 3, Range::any(), "m", doc);
      o.centre = Vec3((*c)[0], (*c)[1], (*c)[2]);
    }
  }
}

const char* const kSetNames = "a non-empty array of distinct cell-set names (strings without commas)";
const char* const kWithinSetsDoc =
    "seed only in these cell sets and end every trace where it would leave them (a muscle bonded to bone)";
const char* const kPlanesDoc =
    "several seed planes instead of one, each seeding only its cell sets (not with a top-level axis or "
    "centre)";
const char* const kPlaneSetDoc = "cell set this plane seeds (and takes its default centre and axis from)";
const char* const kPlaneSetsDoc = "the cell sets this plane seeds together (instead of cell_set)";
const char* const kPlaneNameDoc =
    "name of the plane in the attribute seed_planes (default: its sets joined by '+')";
const char* const kPlaneAxisDoc = "plane normal (default: the sets' mean fibre direction)";
const char* const kPlaneCentreDoc =
    "point of the plane (default: the sets' muscle centroid), or a rule as centre";
const char* const kLayoutDoc =
    "with planes: a section every seed is recorded on, moved along its normal (planes parallel to it)";
const char* const kLayoutSetsDoc = "the cell sets whose section it is";
const char* const kLayoutAxisDoc = "normal of the layout section (default: the sets' mean fibre direction)";
const char* const kLayoutCentreDoc =
    "point of the layout section (default: the sets' muscle centroid), or a rule";

// The keys read only when present, so that --print-defaults=table shows them too.
void declare_optional(Config& cfg) {
  cfg.optional("within_sets", "strings", "", kSetNames, kWithinSetsDoc);
  cfg.optional("planes", "objects", "", "an array of JSON objects", kPlanesDoc);
  cfg.optional("planes[].cell_set", "string", "", "a cell set name", kPlaneSetDoc);
  cfg.optional("planes[].cell_sets", "strings", "", kSetNames, kPlaneSetsDoc);
  cfg.optional("planes[].name", "string", "", "a name without commas", kPlaneNameDoc);
  cfg.optional("planes[].axis", "numbers", "1", "3 numbers, each any finite", kPlaneAxisDoc);
  cfg.optional("planes[].centre", "forms", "m", kCentreForms, kPlaneCentreDoc);
  cfg.optional("layout", "object", "", "a JSON object", kLayoutDoc);
  cfg.optional("layout.cell_sets", "strings", "", kSetNames, kLayoutSetsDoc);
  cfg.optional("layout.axis", "numbers", "1", "3 numbers, each any finite", kLayoutAxisDoc);
  cfg.optional("layout.centre", "forms", "m", kCentreForms, kLayoutCentreDoc);
}

// A non-empty list of distinct cell-set names (no commas: names are stored comma-separated).
std::vector<std::string> set_names(Config& cfg, const std::string& key, const std::string& doc) {
  const std::string expected = kSetNames;
  const auto v = cfg.strings_optional(key, expected, doc);
  if (!v || v->empty()) cfg.fail(key, expected);
  std::vector<std::string> out;
  for (const auto& e : *v) {
    if (e.empty() || e.find(',') != std::string::npos) cfg.fail(key, expected);
    if (std::find(out.begin(), out.end(), e) != out.end()) cfg.fail(key, expected);
    out.push_back(e);
  }
  return out;
}

}  // namespace

FibreTrackOptions fibre_track_options_from_config(Config& cfg, std::uint64_t seed) {
  const FibreTrackOptions d;  // the defaults
  FibreTrackOptions o;
  o.trace.method =
      cfg.choice("method", d.trace.method, {{"rk4", TrackMethod::rk4}, {"euler", TrackMethod::euler}},
                 "rk4, or euler (explicit Euler, Eq. 8)");
  o.trace.step =
      cfg.number("step", d.trace.step, Range::positive(), "m", "step Delta_f along the scaffold (Eq. 8)");
  o.trace.max_steps = cfg.integer("max_steps", d.trace.max_steps, 1, 100000000,
                                  "steps per direction after which a trace stops (closed streamlines)");
  o.trace.end_at_boundary = cfg.boolean("end_at_boundary", d.trace.end_at_boundary,
                                        "end each trace with a shortened step onto the mesh boundary");
  o.seeds.random = cfg.choice("seeding", d.seeds.random, {{"lattice", false}, {"random", true}},
                              "seeds on a regular lattice, or count uniform random points (--seed)");
  o.seeds.spacing =
      cfg.number("spacing", d.seeds.spacing, Range::positive(), "m", "lattice spacing of the seeds");
  o.seeds.lattice_offset = cfg.number("lattice_offset", d.seeds.lattice_offset, {0.0, 1.0, false, true}, "1",
                                      "lattice shift from the centre, in spacings");
  o.seeds.count = cfg.integer("count", d.seeds.count, 1, 100000000, "number of random seeds");
  if (auto a = cfg.numbers_optional("axis", 3, Range::any(), "1",
                                    "normal of the seed plane (default: mean fibre direction)")) {
    o.seeds.axis = Vec3((*a)[0], (*a)[1], (*a)[2]);
    if (!(o.seeds.axis->norm() > 0)) cfg.fail("axis", "a non-zero vector");
  }
  read_centre(cfg, o.seeds,
              "point of the seed plane (default: centroid of the muscle); or \"centroid\", \"mid_height\" "
              "(that centroid moved to the middle of the cells' extent along the normal) or "
              "{\"between\": [below, above]} (the middle of the gap between two node sets)");
  o.seeds.muscle_only =
      cfg.boolean("muscle_only", d.seeds.muscle_only, "seed only in cells with gamma > muscle_threshold");
  o.seeds.muscle_threshold = cfg.number("muscle_threshold", d.seeds.muscle_threshold, Range::closed(0.0, 1.0),
                                        "1", "gamma above which a cell is muscle");
  o.stop_outside_muscle = cfg.boolean("stop_outside_muscle", d.stop_outside_muscle,
                                      "end traces at the muscle boundary (gamma <= muscle_threshold) "
                                      "instead of the mesh boundary");
  if (o.stop_outside_muscle && !o.seeds.muscle_only)
    cfg.fail("stop_outside_muscle",
             "false unless muscle_only is true (a tendon seed would have no scaffold)");
  declare_optional(cfg);
  if (cfg.has("within_sets"))
    o.within_sets = o.seeds.within_sets = set_names(cfg, "within_sets", kWithinSetsDoc);
  o.seeds.seed = seed;
  if (cfg.has("planes")) {
    if (cfg.has("axis") || cfg.has("centre"))
      cfg.fail("planes", "either 'planes' or a top-level 'axis'/'centre', not both");
    std::set<std::string> seeded;
    for (Config pc : cfg.children("planes")) {
      SeedOptions p = o.seeds;
      p.axis.reset();
      p.centre.reset();
      p.centre_rule = CentreRule::centroid;
      p.between.clear();
      if (pc.has("cell_sets")) {
        if (pc.has("cell_set")) pc.fail("cell_sets", "either 'cell_set' or 'cell_sets', not both");
        p.cell_sets = set_names(pc, "cell_sets", kPlaneSetsDoc);
        o.seed_sets = true;
      } else {
        const auto set = pc.string("cell_set", "", {}, kPlaneSetDoc);
        if (set.empty() || set.find(',') != std::string::npos)
          pc.fail("cell_set", "the name of a cell set of the mesh (no commas)");
        p.cell_sets = {set};
      }
      for (const auto& set : p.cell_sets)
        if (!seeded.insert(set).second)
          pc.fail(pc.has("cell_sets") ? "cell_sets" : "cell_set",
                  "a cell set not seeded by another plane ('" + set + "')");
      std::string name = join(p.cell_sets, "+");
      if (pc.has("name")) {
        name = pc.string("name", "", {}, kPlaneNameDoc);
        if (name.empty() || name.find(',') != std::string::npos)
          pc.fail("name", "a non-empty name without commas");
        for (const auto& q : o.plane_names)
          if (q == name) pc.fail("name", "a name no other plane has");
      }
      o.plane_names.push_back(name);
      if (auto a = pc.numbers_optional("axis", 3, Range::any(), "1", kPlaneAxisDoc)) {
        p.axis = Vec3((*a)[0], (*a)[1], (*a)[2]);
        if (!(p.axis->norm() > 0)) pc.fail("axis", "a non-zero vector");
      }
      read_centre(pc, p, kPlaneCentreDoc);
      o.planes.push_back(p);
    }
    if (o.planes.empty()) cfg.fail("planes", "at least one plane {\"cell_set\": ...}");
  }
  if (cfg.has("layout")) {
    if (o.planes.empty()) cfg.fail("layout", "a layout section only together with 'planes'");
    Config lc = cfg.child("layout");
    SeedOptions l = o.seeds;
    l.axis.reset();
    l.centre.reset();
    l.centre_rule = CentreRule::centroid;
    l.between.clear();
    l.within_sets.clear();  // a section to lay the seeds out on, not seeded itself
    l.cell_sets = set_names(lc, "cell_sets", kLayoutSetsDoc);
    if (auto a = lc.numbers_optional("axis", 3, Range::any(), "1", kLayoutAxisDoc)) {
      l.axis = Vec3((*a)[0], (*a)[1], (*a)[2]);
      if (!(l.axis->norm() > 0)) lc.fail("axis", "a non-zero vector");
    }
    read_centre(lc, l, kLayoutCentreDoc);
    o.layout = l;
  }
  return o;
}

Scaffolds track_fibres(const Mesh& m, const FibreTrackOptions& opt, bool quiet, FibreTrackStats* stats) {
  PointLocator loc(m);
  Scaffolds s;
  s.dim = m.dim();
  const std::vector<SeedOptions> planes =
      opt.planes.empty() ? std::vector<SeedOptions>{opt.seeds} : opt.planes;
  std::vector<MatX3> per_plane;
  std::vector<std::vector<std::int64_t>> per_plane_set;
  std::vector<Vec3> plane_axes;
  std::int64_t n = 0;
  for (std::size_t p = 0; p < planes.size(); ++p) {
    const CrossSection cs = cross_section(m, planes[p]);
    plane_axes.push_back(cs.axis);
    per_plane_set.emplace_back();
    per_plane.push_back(make_seeds(loc, cs, planes[p], &per_plane_set.back()));
    const auto& sets = planes[p].cell_sets;
    const std::string where = sets.empty()       ? ""
                              : sets.size() == 1 ? " of cell set '" + sets[0] + "'"
                                                 : " of cell sets '" + join(sets, "', '") + "'";
    require_input(per_plane.back().rows() > 0,
                  "no seed point lies inside the muscle on the cross-section" + where +
                      " (key 'spacing' too large, or 'centre'/'axis' off the mesh?)");
    n += per_plane.back().rows();
    if (s.dim == 3) {
      char buf[300];
      std::snprintf(buf, sizeof buf,
                    "seed plane%s through (%.6g, %.6g, %.6g) m, normal (%.4f, %.4f, %.4f): %lld seeds",
                    where.c_str(), cs.centre[0], cs.centre[1], cs.centre[2], cs.axis[0], cs.axis[1],
                    cs.axis[2], (long long)per_plane.back().rows());
      std::string msg = buf;
      if (sets.size() > 1) {
        std::vector<std::int64_t> count(sets.size(), 0);
        for (const auto k : per_plane_set.back()) ++count[k];
        for (std::size_t i = 0; i < sets.size(); ++i)
          msg += (i ? ", " : " (") + std::to_string(count[i]) + " in '" + sets[i] + "'" +
                 (i + 1 == sets.size() ? ")" : "");
      }
      Progress(quiet, "seeding").message(msg);
    }
  }
  s.seeds.resize(n, 3);
  for (std::int64_t p = 0, row = 0; p < std::int64_t(planes.size()); row += per_plane[p].rows(), ++p) {
    s.seeds.middleRows(row, per_plane[p].rows()) = per_plane[p];
    if (!opt.planes.empty()) {
      s.seed_plane_names.push_back(opt.plane_names.empty() ? planes[p].cell_sets[0] : opt.plane_names[p]);
      s.seed_plane.insert(s.seed_plane.end(), std::size_t(per_plane[p].rows()), p);
    }
    if (opt.seed_sets) {
      const auto first = std::int64_t(s.seed_set_names.size());
      s.seed_set_names.insert(s.seed_set_names.end(), planes[p].cell_sets.begin(), planes[p].cell_sets.end());
      for (const auto k : per_plane_set[p]) s.seed_set.push_back(first + k);
    }
  }
  // The layout section: every plane parallel to it (a seed moved along its normal keeps its
  // in-plane coordinates, so the planes' lattices stay lattices on it).
  std::optional<CrossSection> layout;
  if (opt.layout) {
    require_input(s.dim == 3, "key 'layout': a layout section needs a 3D mesh");
    layout = cross_section(m, *opt.layout);
    for (std::size_t p = 0; p < planes.size(); ++p)
      require_input(plane_axes[p].cross(layout->axis).norm() <= 1e-9,
                    "key 'layout': seed plane " + std::to_string(p) +
                        " is not parallel to the layout section (normals must agree)");
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "layout section of cell sets '%s' through (%.6g, %.6g, %.6g) m: seeds recorded on it",
                  join(opt.layout->cell_sets, "', '").c_str(), layout->centre[0], layout->centre[1],
                  layout->centre[2]);
    Progress(quiet, "seeding").message(buf);
  }
  s.offsets.assign(1, 0);
  FibreTrackStats st;
  if (s.dim == 2) {
    s.points = s.seeds;
    for (std::int64_t k = 0; k < n; ++k) s.offsets.push_back(k + 1);
    s.seed_index.assign(std::size_t(n), 0);
    Progress(quiet, "seeding")
        .message(std::to_string(n) + " seeds on the 2D cross-section (each is its scaffold)");
    if (stats) *stats = st;
    return s;
  }
  Progress progress(quiet, "tracing", double(n));
  MeshDirectionField field(
      loc, opt.stop_outside_muscle ? std::optional<double>(opt.seeds.muscle_threshold) : std::nullopt,
      opt.within_sets.empty() ? std::vector<char>{} : cells_in_sets(m, opt.within_sets, "within_sets"));
  const auto f = field.as_function();
  std::vector<Vec3> pts;
  double total_length = 0.0;
  for (std::int64_t k = 0; k < n; ++k) {
    const Vec3 seed = s.seeds.row(k).transpose();
    Vec3 a0;
    if (!field(seed, a0)) throw RuntimeError("seed " + std::to_string(k) + " left the mesh");
    auto fwd = trace(f, seed, a0, opt.trace);
    auto bwd = trace(f, seed, -a0, opt.trace);
    st.hit_max_steps += fwd.hit_max_steps + bwd.hit_max_steps;
    std::reverse(bwd.points.begin(), bwd.points.end());
    s.seed_index.push_back(std::int64_t(bwd.points.size()));
    const std::size_t first = pts.size();
    pts.insert(pts.end(), bwd.points.begin(), bwd.points.end());
    pts.push_back(seed);
    pts.insert(pts.end(), fwd.points.begin(), fwd.points.end());
    for (std::size_t i = first + 1; i < pts.size(); ++i) total_length += (pts[i] - pts[i - 1]).norm();
    s.offsets.push_back(std::int64_t(pts.size()));
    progress.update(double(k + 1));
  }
  s.points.resize(std::int64_t(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) s.points.row(i) = pts[i].transpose();
  if (layout)
    for (std::int64_t k = 0; k < n; ++k) {
      const Vec3 x = s.seeds.row(k).transpose();
      s.seeds.row(k) = (x - (x - layout->centre).dot(layout->axis) * layout->axis).transpose();
    }
  st.mean_length = total_length / double(n);
  progress.done(std::to_string(n) + " scaffolds, " + std::to_string(pts.size()) + " points");
  if (st.hit_max_steps > 0)
    progress.message("warning: " + std::to_string(st.hit_max_steps) +
                     " trace(s) stopped at max_steps (closed or very long streamlines)");
  if (stats) *stats = st;
  return s;
}

}  // namespace mumodel::geometry
