// SPDX-License-Identifier: GPL-3.0-or-later
// Boundary-condition config of fe-solve: Dirichlet tables, tractions, sliding sets, reaction sets.
#include "mumodel/mechanics/boundary.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "mumodel/errors.hpp"
#include "mumodel/mechanics/newton_system.hpp"

namespace mumodel::mechanics {

double TimeTable::at(double t) const {
  if (time.empty()) return 0.0;
  if (t <= time.front()) return value.front();
  if (t >= time.back()) return value.back();
  const size_t i = static_cast<size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin());
  const double s = (t - time[i - 1]) / (time[i] - time[i - 1]);
  return (1.0 - s) * value[i - 1] + s * value[i];
}

std::vector<std::int64_t> set_nodes(const Mesh& mesh, const std::string& name, const std::string& where) {
  std::vector<std::int64_t> nodes;
  if (auto it = mesh.node_sets.find(name); it != mesh.node_sets.end()) {
    nodes = it->second;
  } else if (auto is = mesh.side_sets.find(name); is != mesh.side_sets.end()) {
    for (const Side& s : is->second)
      for (int a : face_nodes(mesh.cell_type, s.face)) nodes.push_back(mesh.cells(s.cell, a));
  } else {
    std::string known;
    for (auto& kv : mesh.node_sets) known += (known.empty() ? "" : ", ") + kv.first;
    for (auto& kv : mesh.side_sets) known += (known.empty() ? "" : ", ") + kv.first;
    throw InputError(where + ": set '" + name +
                     "' is not in the mesh (its sets: " + (known.empty() ? "none" : known) + ")");
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  require_input(!nodes.empty(), where + ": set '" + name + "' is empty");
  return nodes;
}

namespace {

// The words of the messages and the schema, one place for each key the BC file has.
const char* const kFixedDoc = "sets held at zero displacement in their components";
const char* const kPrescribedDoc = "sets moved by a piecewise-linear displacement in their components";
const char* const kTractionDoc = "dead nominal tractions on side sets, times a piecewise-linear scale";
const char* const kReactionsDoc = "sets whose reaction force and moment are reported per step";
const char* const kSlidingDoc =
    "sets sliding without friction on a plane or a triangle surface (u . n = 0, small sliding); "
    "each entry takes exactly one of plane and surface";
const char* const kSetExpected = "the name of a node or side set";
const char* const kSetDoc = "a node set or a side set (its face nodes) of the mesh";
const char* const kTractionSetDoc = "a side set of the mesh (tractions act on faces)";
const char* const kReactionSetDoc =
    "a node or side set of the mesh, its name of letters, digits, '_', '-', '.' (it names an HDF5 group)";
const char* const kComponentsExpected = "a non-empty array of \"x\", \"y\", \"z\"";
const char* const kComponentsDoc = "the displacement components held";
const char* const kTimeDoc = "sample times, strictly increasing (the value is constant outside them)";
const char* const kValueDoc = "displacement at the sample times";
const char* const kScaleTableDoc = "factor on vector at the sample times";
const char* const kAnyNumbers = "numbers, each any finite";
const char* const kThreeNumbers = "3 numbers, each any finite";
const char* const kVectorDoc = "nominal (reference-area) traction at scale 1";
const char* const kPointDoc = "the point moments are taken about (in the current configuration)";
const char* const kToleranceDoc = "largest distance of a sliding node from its plane or surface";
const char* const kPlaneDoc = "the plane {point, normal} the set slides on";
const char* const kPlanePointDoc = "a point of the sliding plane";
const char* const kPlaneNormalDoc = "the sliding plane's normal (any length > 0)";
const char* const kSurfaceDoc =
    "triangle surface (.off or .stl) the set slides on, relative to the BC file's folder";
const char* const kSurfaceScaleDoc = "with surface: the surface file's unit";

// A piecewise-linear table: both keys or neither (then `def`, a constant).
TimeTable read_table(Config& c, const std::string& vkey, const std::string& unit, const std::string& vdoc,
                     const TimeTable& def) {
  auto t = c.numbers_optional("time", 0, Range::any(), "s", kTimeDoc);
  auto v = c.numbers_optional(vkey, 0, Range::any(), unit, vdoc);
  if (!t && !v) return def;
  if (!t || !v || t->size() != v->size() || t->empty())
    c.fail("time", "'time' and '" + vkey + "' arrays of the same non-zero length");
  for (size_t i = 1; i < t->size(); ++i)
    if (!((*t)[i] > (*t)[i - 1])) c.fail("time", "strictly increasing times");
  return TimeTable{*t, *v};
}

std::vector<int> read_components(Config& c) {
  const auto j = c.strings_optional("components", kComponentsExpected, kComponentsDoc);
  if (!j) return {0, 1, 2};
  std::vector<int> out;
  if (j->empty()) c.fail("components", kComponentsExpected);
  for (const auto& e : *j) {
    if (e != "x" && e != "y" && e != "z") c.fail("components", kComponentsExpected);
    const int k = e == "x" ? 0 : (e == "y" ? 1 : 2);
    if (std::find(out.begin(), out.end(), k) != out.end()) c.fail("components", "each component once");
    out.push_back(k);
  }
  return out;
}

std::string read_set(Config& c, const char* doc) {
  const auto s = c.string_optional("set", kSetExpected, doc);
  if (!s || s->empty()) c.fail("set", kSetExpected);
  return *s;
}

// A key every entry must have, absent: the message of Config::number_required.
std::vector<double> three_numbers(Config& c, const std::string& key, const std::string& unit,
                                  const std::string& doc) {
  const auto v = c.numbers_optional(key, 3, Range::any(), unit, doc);
  if (!v)
    c.fail(key, std::string("an array of 3 numbers") + (unit == "1" ? "" : " [" + unit + "]") +
                    " (required: " + doc + ")");
  return *v;
}

// The keys of a section's entries, for the schema of a file without the section: as the reads
// below declare them (the test ConfigSchema.BoundaryDeclaresWhatItReads holds them to it).
void declare_dirichlet(Config& cfg, const std::string& section, const char* set_doc) {
  cfg.required_in(section + "[].set", "string", "", kSetExpected, set_doc);
  cfg.optional(section + "[].components", "strings", "", kComponentsExpected, kComponentsDoc,
               json{"x", "y", "z"});
}

void declare_table(Config& cfg, const std::string& section, const std::string& vkey, const std::string& unit,
                   const char* vdoc, const TimeTable& def) {
  cfg.optional(section + "[].time", "numbers", "s", kAnyNumbers, kTimeDoc, json(def.time));
  cfg.optional(section + "[]." + vkey, "numbers", unit, kAnyNumbers, vdoc, json(def.value));
}

void declare_traction(Config& cfg) {
  cfg.required_in("traction[].set", "string", "", kSetExpected, kTractionSetDoc);
  cfg.required_in("traction[].vector", "numbers", "Pa", kThreeNumbers, kVectorDoc);
  declare_table(cfg, "traction", "scale", "1", kScaleTableDoc, TractionBC{}.scale);
}

void declare_reactions(Config& cfg) {
  const Vec3 p = ReactionSet{}.point;
  cfg.required_in("reactions[].set", "string", "", kSetExpected, kReactionSetDoc);
  cfg.optional("reactions[].point", "numbers", "m", kThreeNumbers, kPointDoc, json{p[0], p[1], p[2]});
}

void declare_sliding(Config& cfg) {
  const SlidingBC s;
  cfg.required_in("sliding[].set", "string", "", kSetExpected, kSetDoc);
  cfg.optional("sliding[].tolerance", "number", "m", ">= 0", kToleranceDoc, s.tolerance);
  cfg.optional("sliding[].plane", "object", "", "a JSON object", kPlaneDoc);
  cfg.required_in("sliding[].plane.point", "numbers", "m", kThreeNumbers, kPlanePointDoc);
  cfg.required_in("sliding[].plane.normal", "numbers", "1", kThreeNumbers, kPlaneNormalDoc);
  cfg.optional("sliding[].surface", "string", "", "any string", kSurfaceDoc);
  cfg.optional("sliding[].scale", "number", "m per file unit", "> 0", kSurfaceScaleDoc, s.surface_scale);
}

SlidingBC read_sliding(Config& c, const Mesh& mesh, const std::string& bc_file) {
  SlidingBC s;
  s.set = read_set(c, kSetDoc);
  s.nodes = set_nodes(mesh, s.set, c.where("set"));
  s.tolerance = c.number("tolerance", s.tolerance, Range::at_least(0), "m", kToleranceDoc);
  const double tol = s.tolerance;
  if (c.has("plane") == c.has("surface"))
    c.fail("plane", "exactly one of 'plane' ({\"point\", \"normal\"}) or 'surface' (a .off or .stl file)");
  MatX3 X(static_cast<Eigen::Index>(s.nodes.size()), 3);
  for (size_t i = 0; i < s.nodes.size(); ++i)
    X.row(static_cast<Eigen::Index>(i)) = mesh.nodes.row(s.nodes[i]);
  if (c.has("plane")) {
    Config p = c.child("plane");
    const auto pt = three_numbers(p, "point", "m", kPlanePointDoc);
    const auto nv = three_numbers(p, "normal", "1", kPlaneNormalDoc);
    const Vec3 o(pt[0], pt[1], pt[2]), n(nv[0], nv[1], nv[2]);
    if (!(n.norm() > 0)) p.fail("normal", "a normal of non-zero length");
    const Vec3 u = n.normalized();
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      const double d = std::abs((X.row(i).transpose() - o).dot(u));
      require_input(d <= tol, c.where("plane") + ": node " + std::to_string(s.nodes[static_cast<size_t>(i)]) +
                                  " of set '" + s.set + "' is " + std::to_string(d) +
                                  " m from the plane, farther than the tolerance " + std::to_string(tol) +
                                  " m");
    }
    s.normal.assign(s.nodes.size(), u);
  } else {
    std::filesystem::path path = c.string("surface", "", {}, kSurfaceDoc);
    s.surface_scale =
        c.number("scale", s.surface_scale, Range::positive(), "m per file unit", kSurfaceScaleDoc);
    if (path.is_relative()) path = std::filesystem::path(bc_file).parent_path() / path;
    const TriangleSurface surf = read_triangle_surface(path.string(), s.surface_scale);
    s.normal = closest_normals(surf, X, tol, c.where("surface") + " (set '" + s.set + "')");
  }
  return s;
}

void add_dirichlet(Boundary& bc, const std::string& set, const std::vector<std::int64_t>& nodes,
                   const std::vector<int>& components, const TimeTable& value) {
  for (int k : components) {
    DirichletBC d;
    d.set = set;
    d.nodes = nodes;
    d.component = k;
    d.value = value;
    bc.dirichlet.push_back(d);
  }
}

}  // namespace

std::vector<int> frame_index(const NodeFrames& frames, const std::vector<std::int64_t>& nodes) {
  std::vector<int> f(nodes.size(), -1);
  if (frames.empty()) return f;
  for (size_t i = 0; i < nodes.size(); ++i) f[i] = frames.find(nodes[i]);
  return f;
}

Boundary read_boundary(Config& cfg, const Mesh& mesh) {
  Boundary bc;
  for (Config c : cfg.children("fixed", json(), kFixedDoc)) {
    const std::string name = read_set(c, kSetDoc);
    auto nodes = set_nodes(mesh, name, c.where("set"));
    add_dirichlet(bc, name, nodes, read_components(c), DirichletBC{}.value);
  }
  declare_dirichlet(cfg, "fixed", kSetDoc);
  for (Config c : cfg.children("prescribed", json(), kPrescribedDoc)) {
    const std::string name = read_set(c, kSetDoc);
    auto nodes = set_nodes(mesh, name, c.where("set"));
    const TimeTable tt = read_table(c, "value", "m", kValueDoc, DirichletBC{}.value);
    add_dirichlet(bc, name, nodes, read_components(c), tt);
  }
  declare_dirichlet(cfg, "prescribed", kSetDoc);
  declare_table(cfg, "prescribed", "value", "m", kValueDoc, DirichletBC{}.value);
  for (Config c : cfg.children("traction", json(), kTractionDoc)) {
    TractionBC t;
    t.set = read_set(c, kTractionSetDoc);
    auto it = mesh.side_sets.find(t.set);
    if (it == mesh.side_sets.end())
      c.fail("set", "the name of a side set of the mesh (tractions act on faces), not '" + t.set + "'");
    t.sides = it->second;
    require_input(!t.sides.empty(), c.where("set") + ": side set '" + t.set + "' is empty");
    auto v = three_numbers(c, "vector", "Pa", kVectorDoc);
    t.traction = Vec3(v[0], v[1], v[2]);
    t.scale = read_table(c, "scale", "1", kScaleTableDoc, t.scale);
    bc.traction.push_back(t);
  }
  declare_traction(cfg);
  for (Config c : cfg.children("reactions", json(), kReactionsDoc)) {
    ReactionSet r;
    r.set = read_set(c, kReactionSetDoc);
    for (char ch : r.set)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'))
        c.fail("set", "a set name of letters, digits, '_', '-', '.' (it names an HDF5 group)");
    r.nodes = set_nodes(mesh, r.set, c.where("set"));
    auto p = c.numbers("point", {r.point[0], r.point[1], r.point[2]}, 3, Range::any(), "m", kPointDoc);
    r.point = Vec3(p[0], p[1], p[2]);
    bc.reactions.push_back(r);
  }
  declare_reactions(cfg);
  for (Config c : cfg.children("sliding", json(), kSlidingDoc))
    bc.sliding.push_back(read_sliding(c, mesh, cfg.source()));
  declare_sliding(cfg);
  cfg.finish();
  {
    std::vector<std::int64_t> nodes;
    std::vector<Vec3> normals;
    for (const SlidingBC& s : bc.sliding) {
      nodes.insert(nodes.end(), s.nodes.begin(), s.nodes.end());
      normals.insert(normals.end(), s.normal.begin(), s.normal.end());
    }
    bc.frames = make_frames(nodes, normals);
    // A sliding node keeps all its components free of Dirichlet values (its frame is rotated).
    for (const auto& d : bc.dirichlet)
      for (std::int64_t n : d.nodes)
        if (bc.frames.find(n) >= 0)
          throw InputError(cfg.source() + ": node " + std::to_string(n) + " of set '" + d.set +
                           "' is fixed or prescribed and also sliding; give it one of the two");
  }
  // A component cannot be both fixed and prescribed differently: the later entry would win
  // silently, so refuse it.
  std::vector<int> owner(static_cast<size_t>(3 * mesh.n_nodes()), -1);
  for (size_t i = 0; i < bc.dirichlet.size(); ++i)
    for (std::int64_t n : bc.dirichlet[i].nodes) {
      int& o = owner[static_cast<size_t>(3 * n + bc.dirichlet[i].component)];
      if (o >= 0 && bc.dirichlet[o].set != bc.dirichlet[i].set &&
          (bc.dirichlet[o].value.time != bc.dirichlet[i].value.time ||
           bc.dirichlet[o].value.value != bc.dirichlet[i].value.value))
        throw InputError(cfg.source() + ": sets '" + bc.dirichlet[o].set + "' and '" + bc.dirichlet[i].set +
                         "' prescribe different displacements on the same node");
      o = static_cast<int>(i);
    }
  return bc;
}

Eigen::VectorXd external_forces(const Mesh& mesh, const Boundary& bc, double t) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * mesh.n_nodes());
  if (bc.traction.empty()) return f;
  // Faces are integrated with the cell's own quadrature mapped to the face: for hex8 faces a
  // 2x2 Gauss rule on the bilinear quad, for tet4 faces the exact one-point centroid rule.
  for (const TractionBC& tr : bc.traction) {
    const Vec3 tv = tr.traction * tr.scale.at(t);
    for (const Side& s : tr.sides) {
      auto fn = face_nodes(mesh.cell_type, s.face);
      std::vector<Vec3> X;
      for (int a : fn) X.push_back(mesh.nodes.row(mesh.cells(s.cell, a)).transpose());
      if (fn.size() == 3) {
        const double area = 0.5 * (X[1] - X[0]).cross(X[2] - X[0]).norm();
        for (int a = 0; a < 3; ++a) f.segment<3>(3 * mesh.cells(s.cell, fn[a])) += tv * area / 3.0;
      } else {
        const double g = 1.0 / std::sqrt(3.0);
        for (double r : {-g, g})
          for (double q : {-g, g}) {
            const double N[4] = {0.25 * (1 - r) * (1 - q), 0.25 * (1 + r) * (1 - q), 0.25 * (1 + r) * (1 + q),
                                 0.25 * (1 - r) * (1 + q)};
            const Vec3 dr = 0.25 * (-(1 - q) * X[0] + (1 - q) * X[1] + (1 + q) * X[2] - (1 + q) * X[3]);
            const Vec3 dq = 0.25 * (-(1 - r) * X[0] - (1 + r) * X[1] + (1 + r) * X[2] + (1 - r) * X[3]);
            const double dA = dr.cross(dq).norm();
            for (int a = 0; a < 4; ++a) f.segment<3>(3 * mesh.cells(s.cell, fn[a])) += tv * N[a] * dA;
          }
      }
    }
  }
  return f;
}

std::vector<char> constrained_dofs(const Boundary& bc, int n_dof) {
  std::vector<char> c(static_cast<size_t>(n_dof), 0);
  for (const auto& d : bc.dirichlet)
    for (std::int64_t a : d.nodes) c[static_cast<size_t>(3 * a + d.component)] = 1;
  return c;
}

std::vector<char> rotated_constrained_dofs(const Boundary& bc, int n_dof) {
  std::vector<char> c = constrained_dofs(bc, n_dof);
  for (size_t f = 0; f < bc.frames.node.size(); ++f)
    for (int k = 3 - bc.frames.k[f]; k < 3; ++k) c[static_cast<size_t>(3 * bc.frames.node[f] + k)] = 1;
  return c;
}

}  // namespace mumodel::mechanics
