// SPDX-License-Identifier: GPL-3.0-or-later
// The parametric two-head masseter: hex8 heads on the dynjaw lines, turned to the dissected
// fibre angles ("crossed") or kept on the lines, aponeurosis layers (gamma, Eq. 6) at both ends,
// a0 from a Laplace potential between the aponeuroses (the caller's solver) or along the blocks.
#include "mumodel/masseter/geometry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "mumodel/errors.hpp"
#include "text.hpp"

namespace mumodel::masseter {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 vec(const std::vector<double>& v) { return Vec3(v[0], v[1], v[2]); }
std::vector<double> vec(const Vec3& v) { return {v[0], v[1], v[2]}; }

HeadSpec read_head(Config& parent, const std::string& name, const HeadSpec& def) {
  Config c = parent.child(name);
  HeadSpec h = def;
  h.name = name;
  h.origin = vec(c.numbers("origin", vec(def.origin), 3, Range::any(), "m",
                           "origin of the line of action (left side; the right side mirrors x)"));
  h.insertion = vec(c.numbers("insertion", vec(def.insertion), 3, Range::any(), "m",
                              "insertion of the line of action (left side)"));
  h.width = c.number("width", def.width, Range::positive(), "m",
                     "block edge across the line of action in the sagittal plane");
  h.thickness = c.number("thickness", def.thickness, Range::positive(), "m",
                         "block edge along the mediolateral direction");
  h.lateral_offset = c.number("lateral_offset", def.lateral_offset, Range::any(), "m",
                              "shift of the block's axis along its lateral direction (+: lateral)");
  h.tilt_deg = c.number("tilt_deg", def.tilt_deg, Range::closed(-80.0, 80.0), "deg",
                        "extra rotation of the line about its midpoint in the sagittal plane; "
                        "+ moves the origin posteriorly");
  h.angle_lateral_deg = c.number("angle_lateral_deg", def.angle_lateral_deg, Range::closed(10.0, 170.0), "deg",
                                 "crossed: fibre angle to the occlusal plane at the head's lateral face "
                                 "(sagittal plane; 0 anterior, 90 perpendicular)");
  h.angle_medial_deg = c.number("angle_medial_deg", def.angle_medial_deg, Range::closed(10.0, 170.0), "deg",
                                "crossed: fibre angle to the occlusal plane at the head's medial face");
  return h;
}

// Rotation about +x by -tilt: a positive tilt turns a superior point towards +y (posterior).
Vec3 tilted(const Vec3& v, double tilt_deg) {
  return Eigen::AngleAxisd(-tilt_deg * kPi / 180.0, Vec3::UnitX()).toRotationMatrix() * v;
}

// Node coordinates along one block edge: tendon, muscle and tendon segments meshed separately
// so that the aponeurosis layers end on cell faces.
std::vector<double> axis_stations(double length, double t_ins, double t_orig, double h) {
  std::vector<double> s{0.0};
  auto segment = [&](double a, double b) {
    if (b - a <= 0) return;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / h - 1e-9)));
    for (int i = 1; i <= n; ++i) s.push_back(a + (b - a) * i / n);
  };
  segment(0.0, t_ins);
  segment(t_ins, length - t_orig);
  segment(length - t_orig, length);
  return s;
}

std::vector<double> uniform_stations(double length, double h) {
  const int n = std::max(1, static_cast<int>(std::ceil(length / h - 1e-9)));
  std::vector<double> s(n + 1);
  for (int i = 0; i <= n; ++i) s[i] = -0.5 * length + length * i / n;
  return s;
}

}  // namespace

const std::vector<std::pair<std::string, Side>> kSides = {{"left", Side::left}, {"right", Side::right}};
const std::vector<std::pair<std::string, Architecture>> kArchitectures = {
    {"crossed", Architecture::crossed}, {"dynjaw_lines", Architecture::dynjaw_lines}};
const std::vector<std::pair<std::string, FibreSource>> kFibreSources = {{"laplace", FibreSource::laplace},
                                                                        {"blocks", FibreSource::blocks}};

MasseterSpec masseter_spec_from_config(Config& cfg, const std::string& side) {
  const MasseterSpec d;  // the defaults
  MasseterSpec s;
  s.side = cfg.choice("side", d.side, kSides, "which masseter; right mirrors x (frame: +x left)");
  if (!side.empty()) {
    require_input(side == "left" || side == "right", "--side: expected left or right, found '" + side + "'");
    s.side = side == "right" ? Side::right : Side::left;
    cfg.record("side", side);
  }
  s.architecture =
      cfg.choice("architecture", d.architecture, kArchitectures,
                 "crossed: heads turned to angle_lateral_deg/angle_medial_deg about their line's "
                 "midpoint; dynjaw_lines: heads along the lines as given");
  s.fibres =
      cfg.choice("fibres", d.fibres, kFibreSources,
                 "a0 from the Laplace potential between each head's aponeuroses, or along the blocks' edges");
  s.occlusal_slope_deg =
      cfg.number("occlusal_slope_deg", d.occlusal_slope_deg, Range::closed(-45.0, 45.0), "deg",
                 "rise of the occlusal plane towards posterior in the sagittal plane "
                 "(dynjaw incisor and molar points)");
  s.heads[0] = read_head(cfg, "superficial", d.heads[0]);
  s.heads[1] = read_head(cfg, "deep", d.heads[1]);
  s.tendon_origin = cfg.number("tendon_origin", d.tendon_origin, Range::at_least(0.0), "m",
                               "length of the aponeurosis layer at the origin of each head");
  s.tendon_insertion = cfg.number("tendon_insertion", d.tendon_insertion, Range::at_least(0.0), "m",
                                  "length of the aponeurosis layer at the insertion of each head");
  s.tendon_gamma = cfg.number("tendon_gamma", d.tendon_gamma, Range::closed(0.0, 1.0), "1",
                              "gamma of the aponeurosis cells (Eq. 6: 0 tendon)");
  s.muscle_gamma = cfg.number("muscle_gamma", d.muscle_gamma, Range::closed(0.0, 1.0), "1",
                              "gamma of the muscle cells (Eq. 6: 1 muscle)");
  s.cell_size = cfg.number("cell_size", d.cell_size, Range::positive(), "m", "target hex edge length");
  return s;
}

HeadBlock head_block(const HeadSpec& h, Side side, double tendon_sum) {
  const double sx = side == Side::right ? -1.0 : 1.0;
  const Vec3 mirror(sx, 1.0, 1.0);
  Vec3 o = h.origin.cwiseProduct(mirror), i = h.insertion.cwiseProduct(mirror);
  const double len = (o - i).norm();
  require_input(std::isfinite(len) && len > 1e-6,
                "key '" + h.name + ".origin'/'" + h.name + ".insertion': the line of action " + format_point(h.origin) +
                    " -> " + format_point(h.insertion) + " m has zero length");
  if (h.tilt_deg != 0) {
    const Vec3 mid = 0.5 * (o + i);
    o = mid + tilted(o - mid, h.tilt_deg);
    i = mid + tilted(i - mid, h.tilt_deg);
  }
  HeadBlock b;
  b.length = len;
  b.axis = (o - i) / len;
  const Vec3 lat = Vec3(sx, 0, 0);
  Vec3 t = lat - lat.dot(b.axis) * b.axis;
  require_input(t.norm() > 1e-3, "key '" + h.name + ".origin': the line of action runs mediolaterally; "
                                 "a head needs a line with a superior-inferior or anterior-posterior part");
  b.lateral = t.normalized();
  b.across = b.lateral.cross(b.axis);  // (across, lateral, axis) is right-handed
  b.width = h.width;
  b.thickness = h.thickness;
  b.centre = 0.5 * (o + i) + h.lateral_offset * b.lateral;
  require_input(tendon_sum < len, "key 'tendon_origin' + 'tendon_insertion' (" + std::to_string(tendon_sum) +
                                      " m) must be shorter than the " + h.name + " line of action (" +
                                      std::to_string(len) + " m)");
  return b;
}

namespace {

// Separating-axis test of two convex hulls given by their corners, over candidate axes (for two
// boxes: their 3 + 3 face normals and 9 edge cross products, which is exact). Returns the largest
// separation found (negative: the smallest penetration among the axes).
double hull_separation(const std::vector<Vec3>& pa, const std::vector<Vec3>& pb, const std::vector<Vec3>& frame_a,
                       const std::vector<Vec3>& frame_b) {
  std::vector<Vec3> axes(frame_a);
  axes.insert(axes.end(), frame_b.begin(), frame_b.end());
  for (const Vec3& p : frame_a)
    for (const Vec3& q : frame_b) {
      const Vec3 c = p.cross(q);
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  double best = -std::numeric_limits<double>::infinity();
  for (const Vec3& n : axes) {
    double amin = std::numeric_limits<double>::infinity(), amax = -amin, bmin = amin, bmax = -amin;
    for (const Vec3& p : pa) amin = std::min(amin, p.dot(n)), amax = std::max(amax, p.dot(n));
    for (const Vec3& p : pb) bmin = std::min(bmin, p.dot(n)), bmax = std::max(bmax, p.dot(n));
    best = std::max(best, std::max(bmin - amax, amin - bmax));
  }
  return best;
}

std::vector<Vec3> box_corners(const HeadBlock& b) {
  std::vector<Vec3> c;
  for (int k = 0; k < 8; ++k)
    c.push_back(b.centre + ((k & 1) ? 0.5 : -0.5) * b.width * b.across + ((k & 2) ? 0.5 : -0.5) * b.thickness * b.lateral +
                ((k & 4) ? 0.5 : -0.5) * b.length * b.axis);
  return c;
}

// Trilinear map of the eight corners (index i + 2 j + 4 k) at parameters in [0, 1]^3.
Vec3 trilinear(const std::array<Vec3, 8>& c, double u, double v, double w) {
  Vec3 x = Vec3::Zero();
  for (int k = 0; k < 8; ++k)
    x += ((k & 1) ? u : 1 - u) * ((k & 2) ? v : 1 - v) * ((k & 4) ? w : 1 - w) * c[k];
  return x;
}

}  // namespace

bool blocks_overlap(const HeadBlock& a, const HeadBlock& b, double* gap) {
  const double best = hull_separation(box_corners(a), box_corners(b), {a.across, a.lateral, a.axis},
                                      {b.across, b.lateral, b.axis});
  if (gap) *gap = best;
  // Touching faces (gap 0 up to rounding) do not share volume.
  return best < -1e-9;
}

double occlusal_angle_deg(const Vec3& d, double occlusal_slope_deg) {
  // Angle above the anterior horizontal (-y), plus the slope: the occlusal plane's anterior
  // direction points below the horizontal by that much.
  return std::atan2(d[2], -d[1]) * 180.0 / kPi + occlusal_slope_deg;
}

std::pair<double, double> head_angle_range(const Mesh& m, const std::string& head, double occlusal_slope_deg) {
  const auto it = m.cell_sets.find(head);
  require_input(it != m.cell_sets.end() && !it->second.empty(), "mesh has no cell set '" + head + "'");
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const std::int64_t c : it->second) {
    if (m.gamma.size() && m.gamma[c] <= 0.5) continue;  // aponeurosis cells: not fibres
    const double a = occlusal_angle_deg(m.fibre_direction.row(c).transpose(), occlusal_slope_deg);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  return {lo, hi};
}

std::array<Vec3, 8> head_corners(const HeadSpec& h, Side side, double tendon_sum, double tilt_medial,
                                 double tilt_lateral) {
  HeadSpec mid_spec = h;
  mid_spec.tilt_deg = 0.5 * (tilt_medial + tilt_lateral);
  const HeadBlock mid =
      head_block(mid_spec, side, tendon_sum);  // validates the line; its lateral axis is shared
  const double sx = side == Side::right ? -1.0 : 1.0;
  const Vec3 mirror(sx, 1.0, 1.0);
  const Vec3 line = ((h.origin - h.insertion).cwiseProduct(mirror)).normalized();
  std::array<Vec3, 8> c;
  for (int j = 0; j < 2; ++j) {
    const Vec3 axis = tilted(line, j ? tilt_lateral : tilt_medial);
    const Vec3 across = mid.lateral.cross(axis).normalized();
    for (int k = 0; k < 8; ++k) {
      if (((k & 2) != 0) != (j == 1)) continue;
      c[k] = mid.centre + (j ? 0.5 : -0.5) * mid.thickness * mid.lateral + ((k & 1) ? 0.5 : -0.5) * mid.width * across +
             ((k & 4) ? 0.5 : -0.5) * mid.length * axis;
    }
  }
  return c;
}

double total_cross_section(const MasseterSpec& spec) {
  return spec.heads[0].width * spec.heads[0].thickness + spec.heads[1].width * spec.heads[1].thickness;
}

Mesh make_masseter(const MasseterSpec& spec, const PotentialFibres& potential) {
  require_input(spec.cell_size > 0, "key 'cell_size': expected a positive length");
  const double tendon_sum = spec.tendon_origin + spec.tendon_insertion;
  std::array<std::array<Vec3, 8>, 2> corners;
  std::array<std::vector<Vec3>, 2> frames;
  std::array<double, 2> length{};
  for (int h = 0; h < 2; ++h) {
    const HeadSpec& hs = spec.heads[h];
    double tm = hs.tilt_deg, tl = hs.tilt_deg;
    if (spec.architecture == Architecture::crossed) {
      // Turn the line about its midpoint until its faces make the asked angles to the occlusal plane.
      const double line_angle = occlusal_angle_deg(hs.origin - hs.insertion, spec.occlusal_slope_deg);
      tm += hs.angle_medial_deg - line_angle;
      tl += hs.angle_lateral_deg - line_angle;
    }
    corners[h] = head_corners(hs, spec.side, tendon_sum, tm, tl);
    for (const double t : {tm, tl}) {
      HeadSpec f = hs;
      f.tilt_deg = t;
      const HeadBlock b = head_block(f, spec.side, tendon_sum);
      frames[h].insert(frames[h].end(), {b.across, b.lateral, b.axis});
      length[h] = b.length;
    }
  }
  const double gap = hull_separation({corners[0].begin(), corners[0].end()}, {corners[1].begin(), corners[1].end()},
                                     frames[0], frames[1]);
  if (gap < -1e-9) {
    std::ostringstream msg;
    msg.precision(3);
    msg << "keys 'superficial' and 'deep': the heads overlap by " << -gap * 1e3
        << " mm (move them apart with lateral_offset, or make them thinner)";
    throw InputError(msg.str());
  }

  Mesh m;
  m.cell_type = CellType::hex8;
  std::vector<Vec3> nodes;
  std::vector<std::array<std::int64_t, 8>> cells;
  std::vector<double> gamma;
  static const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                   {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (int h = 0; h < 2; ++h) {
    const HeadSpec& hs = spec.heads[h];
    const std::string& name = hs.name;
    const auto si = uniform_stations(hs.width, spec.cell_size);
    const auto sj = uniform_stations(hs.thickness, spec.cell_size);
    const auto sk = axis_stations(length[h], spec.tendon_insertion, spec.tendon_origin, spec.cell_size);
    const std::int64_t ni = si.size(), nj = sj.size(), nk = sk.size();
    const std::int64_t base = nodes.size();
    for (std::int64_t k = 0; k < nk; ++k)
      for (std::int64_t j = 0; j < nj; ++j)
        for (std::int64_t i = 0; i < ni; ++i)
          nodes.push_back(trilinear(corners[h], si[i] / hs.width + 0.5, sj[j] / hs.thickness + 0.5, sk[k] / length[h]));
    auto id = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return base + i + ni * (j + nj * k); };
    auto& ins_nodes = m.node_sets[name + "_insertion"];
    auto& org_nodes = m.node_sets[name + "_origin"];
    for (std::int64_t j = 0; j < nj; ++j)
      for (std::int64_t i = 0; i < ni; ++i) {
        ins_nodes.push_back(id(i, j, 0));
        org_nodes.push_back(id(i, j, nk - 1));
      }
    auto& head_cells = m.cell_sets[name];
    for (std::int64_t k = 0; k + 1 < nk; ++k)
      for (std::int64_t j = 0; j + 1 < nj; ++j)
        for (std::int64_t i = 0; i + 1 < ni; ++i) {
          std::array<std::int64_t, 8> c{};
          for (int a = 0; a < 8; ++a) c[a] = id(i + corner[a][0], j + corner[a][1], k + corner[a][2]);
          const std::int64_t ci = cells.size();
          cells.push_back(c);
          head_cells.push_back(ci);
          const double mid = 0.5 * (sk[k] + sk[k + 1]);
          const bool tendon = mid < spec.tendon_insertion || mid > length[h] - spec.tendon_origin;
          gamma.push_back(tendon ? spec.tendon_gamma : spec.muscle_gamma);
          m.cell_sets[tendon ? "tendon" : "muscle"].push_back(ci);
          // Face 0 of face_nodes() is the k = 0 face (insertion), face 1 the k = top face (origin).
          if (k == 0) m.side_sets[name + "_insertion"].push_back({ci, 0});
          if (k + 2 == nk) m.side_sets[name + "_origin"].push_back({ci, 1});
        }
  }
  for (const char* end : {"origin", "insertion"}) {
    auto& nu = m.node_sets[end];
    auto& su = m.side_sets[end];
    for (const auto& h : spec.heads) {
      const auto& n = m.node_sets[h.name + "_" + end];
      nu.insert(nu.end(), n.begin(), n.end());
      const auto& s = m.side_sets[h.name + "_" + end];
      su.insert(su.end(), s.begin(), s.end());
    }
  }
  m.nodes.resize(nodes.size(), 3);
  for (std::size_t n = 0; n < nodes.size(); ++n) m.nodes.row(n) = nodes[n].transpose();
  m.cells.resize(cells.size(), 8);
  m.fibre_direction.resize(cells.size(), 3);
  m.gamma.resize(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    for (int a = 0; a < 8; ++a) m.cells(c, a) = cells[c][a];
    // Along the block: the mean of the cell's four insertion-to-origin edges.
    Vec3 e = Vec3::Zero();
    for (int a = 0; a < 4; ++a) e += nodes[cells[c][a + 4]] - nodes[cells[c][a]];
    m.fibre_direction.row(c) = e.normalized().transpose();
    m.gamma[c] = gamma[c];
  }
  m.fibre_location = FieldLocation::cell;
  if (spec.fibres == FibreSource::laplace) {
    if (!potential) throw std::invalid_argument("make_masseter: fibres 'laplace' needs a potential field");
    // phi = 0 on the insertions and 1 on the origins: grad phi runs insertion -> origin like the blocks.
    m.fibre_direction = potential(m, "insertion", "origin");
  }
  validate_mesh(m, "mesh masseter");
  return m;
}

}  // namespace mumodel::masseter
