// SPDX-License-Identifier: GPL-3.0-or-later
// Electrode montages from the config: grid geometry, needle points, wire segments, detection
// surfaces as point averages, and the derivation matrix of the channels.
#include "mumodel/emg/electrodes.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "mumodel/errors.hpp"

namespace mumodel::emg {

namespace {

Vec3 vec(const std::vector<double>& v) { return Vec3(v[0], v[1], v[2]); }
std::vector<double> numbers(const Vec3& v) { return {v[0], v[1], v[2]}; }

// A disc of `diameter` in the plane spanned by e1, e2: the 7-point rule exact to degree 5
// (centre weight 1/4, six points at radius sqrt(2/3) R weight 1/8); a point when diameter is 0.
void disc(Site& s, const Vec3& c, const Vec3& e1, const Vec3& e2, double diameter) {
  s.centre = c;
  if (diameter <= 0.0) {
    s.points = {c};
    s.weights = {1.0};
    return;
  }
  const double r = std::sqrt(2.0 / 3.0) * diameter / 2.0;
  s.points = {c};
  s.weights = {0.25};
  for (int k = 0; k < 6; ++k) {
    const double a = k * M_PI / 3.0;
    s.points.push_back(c + r * (std::cos(a) * e1 + std::sin(a) * e2));
    s.weights.push_back(0.125);
  }
}

std::string two(int i) {
  char b[16];
  std::snprintf(b, sizeof b, "%02d", i + 1);
  return b;
}

}  // namespace

const std::vector<std::pair<std::string, ElectrodeKind>> kElectrodeKinds = {
    {"grid", ElectrodeKind::grid}, {"needle", ElectrodeKind::needle}, {"wire", ElectrodeKind::wire}};
const std::vector<std::pair<std::string, Derivation>> kDerivations = {
    {"monopolar", Derivation::monopolar},
    {"single-differential", Derivation::single_differential},
    {"double-differential", Derivation::double_differential}};

// Points along a grid electrode's inward normal tried against the conductor (tolerance / 16 apart).
constexpr int kProbes = 16;
constexpr int kWireSamples = 8;
const char* const kPointsDoc = "needle: the detection points [[x, y, z], ...] [m]";
const char* const kPointsExpected = "a non-empty array of [x, y, z] points [m]";
const char* const kSegmentsDoc = "wire: the bare segments [[[x, y, z], [x, y, z]], ...] [m]";
const char* const kSegmentsExpected = "a non-empty array of [[x,y,z], [x,y,z]] segments [m]";
const char* const kSamplesDoc = "points averaged along each segment";

Montage read_montage(Config& cfg) {
  Montage m;
  m.surface_tolerance = cfg.number("surface_tolerance", m.surface_tolerance, Range::at_least(0), "m",
                                   "how far outside the muscle the foot of a grid electrode may lie");
  // Without the key, one grid of defaults: --print-defaults then shows a complete template.
  auto list = cfg.children("electrodes", json::array({json::object()}),
                           "electrode groups (default: one grid of the defaults below)");
  require_input(!list.empty(), cfg.where("electrodes") + ": expected at least one electrode group");
  // The keys of the other kinds, which the default grid does not read.
  cfg.optional("electrodes[].points", "arrays", "m", kPointsExpected, kPointsDoc);
  cfg.optional("electrodes[].segments", "arrays", "m", kSegmentsExpected, kSegmentsDoc);
  cfg.optional("electrodes[].samples", "integer", "", "[1, 10000]", std::string("wire: ") + kSamplesDoc,
               kWireSamples);
  std::vector<std::vector<std::pair<int, double>>> rows_of_terms;
  for (size_t gi = 0; gi < list.size(); ++gi) {
    Config& e = list[gi];
    Group g;
    g.kind = e.choice("kind", g.kind, kElectrodeKinds, "grid, needle (points) or wire (segments)");
    g.name = e.string("name", name_of(g.kind, kElectrodeKinds) + std::to_string(gi + 1), {},
                      "group name, the prefix of its channel names");
    g.derivation =
        e.choice("derivation", g.derivation, kDerivations,
                 "channels from neighbouring sites along the rows (grids) or the list (needles, wires)");
    const GridDefaults d;
    const double diameter = e.number("diameter", d.diameter, Range::at_least(0), "m",
                                     "detection disc diameter of grid electrodes (0: points)");
    g.first_site = static_cast<int>(m.sites.size());
    std::vector<Site> sites;
    if (g.kind == ElectrodeKind::grid) {
      g.rows = static_cast<int>(e.integer("rows", d.rows, 0, 1024, "electrodes along `direction`"));
      g.columns = static_cast<int>(e.integer("columns", d.columns, 0, 1024, "electrodes across it"));
      require_input(g.rows > 0 && g.columns > 0, e.where("rows") + ": an empty grid (rows x columns = " +
                                                     std::to_string(g.rows * g.columns) +
                                                     "), expected at least one electrode");
      const double spacing =
          e.number("spacing", d.spacing, Range::positive(), "m", "inter-electrode distance");
      const Vec3 centre = vec(
          e.numbers("centre", numbers(d.centre), 3, Range::any(), "m", "grid centre on the muscle surface"));
      Vec3 normal = vec(e.numbers("normal", numbers(d.normal), 3, Range::any(), "1",
                                  "outward normal of the muscle surface"));
      Vec3 dir = vec(e.numbers("direction", numbers(d.direction), 3, Range::any(), "1",
                               "row direction (usually along the fibres)"));
      const double offset =
          e.number("offset", d.offset, Range::at_least(0), "m",
                   "distance of the electrodes from the muscle surface along the normal (fat + skin)");
      require_input(normal.norm() > 0, e.where("normal") + ": expected a non-zero vector");
      normal.normalize();
      g.spacing = spacing;
      g.normal = normal;
      dir -= dir.dot(normal) * normal;
      require_input(dir.norm() > 1e-9,
                    e.where("direction") + ": expected a vector not parallel to the normal");
      dir.normalize();
      const Vec3 across = normal.cross(dir);
      for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.columns; ++c) {
          Site s;
          const Vec3 foot = centre + (r - 0.5 * (g.rows - 1)) * spacing * dir +
                            (c - 0.5 * (g.columns - 1)) * spacing * across;
          disc(s, foot + offset * normal, dir, across, diameter);
          for (int k = 0; k <= kProbes; ++k)
            s.probes.push_back(foot - m.surface_tolerance * k / kProbes * normal);
          s.any_probe = true;
          s.name = g.name + "-R" + two(r) + "C" + two(c);
          sites.push_back(s);
        }
    } else if (g.kind == ElectrodeKind::needle) {
      const auto pts = e.number_arrays("points", {3}, "m", kPointsExpected, kPointsDoc);
      if (!pts || pts->empty()) e.fail("points", kPointsExpected);
      for (const auto& xyz : *pts) {
        const Vec3 p = vec(xyz);
        Site s;
        disc(s, p, Vec3::UnitX(), Vec3::UnitY(), 0.0);
        s.probes = {p};
        sites.push_back(s);
      }
    } else {
      const auto segs = e.number_arrays("segments", {2, 3}, "m", kSegmentsExpected, kSegmentsDoc);
      const int samples = static_cast<int>(e.integer("samples", kWireSamples, 1, 10000, kSamplesDoc));
      if (!segs || segs->empty()) e.fail("segments", kSegmentsExpected);
      for (const auto& sg : *segs) {
        const Vec3 ends[2] = {Vec3(sg[0], sg[1], sg[2]), Vec3(sg[3], sg[4], sg[5])};
        Site s;
        for (int q = 0; q < samples; ++q) {  // midpoint rule: the mean over the bare wire
          s.points.push_back(ends[0] + (q + 0.5) / samples * (ends[1] - ends[0]));
          s.weights.push_back(1.0 / samples);
        }
        s.centre = 0.5 * (ends[0] + ends[1]);
        s.probes = s.points;
        sites.push_back(s);
      }
    }
    if (g.kind != ElectrodeKind::grid) {
      g.rows = static_cast<int>(sites.size());
      g.columns = 1;
      for (int r = 0; r < g.rows; ++r) sites[r].name = g.name + "-" + two(r);
    }
    const int order = order_of(g.derivation);
    g.channel_rows = g.rows - order;
    require_input(g.channel_rows > 0, e.where("derivation") + ": " + name_of(g.derivation, kDerivations) +
                                          " needs at least " + std::to_string(order + 1) +
                                          " rows of sites, group '" + g.name + "' has " +
                                          std::to_string(g.rows));
    g.first_channel = static_cast<int>(m.channels.size());
    g.n_channels = g.channel_rows * g.columns;
    for (int r = 0; r < g.channel_rows; ++r)
      for (int c = 0; c < g.columns; ++c) {
        const int site = g.first_site + r * g.columns + c;
        std::vector<std::pair<int, double>> terms;
        if (order == 0) terms = {{site, 1.0}};
        if (order == 1) terms = {{site + g.columns, 1.0}, {site, -1.0}};
        if (order == 2) terms = {{site + 2 * g.columns, 1.0}, {site + g.columns, -2.0}, {site, 1.0}};
        Channel ch;
        ch.group = static_cast<int>(gi);
        ch.row = r;
        ch.column = c;
        ch.name = sites[r * g.columns + c].name + (order == 0 ? "" : order == 1 ? "-sd" : "-dd");
        m.channels.push_back(ch);
        rows_of_terms.push_back(terms);
      }
    for (auto& s : sites) m.sites.push_back(s);
    m.groups.push_back(g);
  }
  m.derivation = MatXd::Zero(m.channels.size(), m.sites.size());
  for (size_t c = 0; c < rows_of_terms.size(); ++c)
    for (auto [s, w] : rows_of_terms[c]) m.derivation(c, s) = w;
  return m;
}

}  // namespace mumodel::emg
