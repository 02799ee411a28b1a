// SPDX-License-Identifier: GPL-3.0-or-later
// Static bite on a rigid mandible (Sect. 2.3.3, Step 3): spring supports (fixed, frictionless plane,
// frictionless guide, eminence guide), the 6x6 rigid-body equilibrium and the bite force components.
#include "mumodel/masseter/bite.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "mumodel/errors.hpp"
#include "text.hpp"

namespace mumodel::masseter {
namespace {

constexpr double kPi = 3.14159265358979323846;

Mat3 skew(const Vec3& r) {
  Mat3 s;
  s << 0, -r[2], r[1], r[2], 0, -r[0], -r[1], r[0], 0;
  return s;
}

Vec3 reference_point(const SupportModel& m) {
  Vec3 c = Vec3::Zero();
  for (const auto& s : m.supports) c += s.point;
  return m.supports.empty() ? c : Vec3(c / double(m.supports.size()));
}

// G_s maps (u, theta) at the reference point to the displacement of support s: u + theta x r.
Eigen::Matrix<double, 3, 6> support_map(const Vec3& r) {
  Eigen::Matrix<double, 3, 6> G;
  G.leftCols<3>() = Mat3::Identity();
  G.rightCols<3>() = -skew(r);
  return G;
}

// Stiffness with rotations scaled by a length so that forces and moments are comparable.
Eigen::Matrix<double, 6, 6> support_stiffness(const SupportModel& m, double* length) {
  const Vec3 c = reference_point(m);
  double L = 0;
  for (const auto& s : m.supports) L = std::max(L, (s.point - c).norm());
  if (L <= 0) L = 1;
  if (length) *length = L;
  Eigen::Matrix<double, 6, 6> K = Eigen::Matrix<double, 6, 6>::Zero();
  for (const auto& s : m.supports) {
    Eigen::Matrix<double, 3, 6> G = support_map(s.point - c);
    G.rightCols<3>() *= L;
    K += G.transpose() * s.stiffness * G;
  }
  return K;
}

Vec3 read_point(Config& c, const std::string& key, const std::string& doc) {
  const auto v = c.numbers_optional(key, 3, Range::any(), "m", doc);
  if (!v) c.fail(key, "a point [x, y, z] in metres");
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

Vec3 unit(Config& c, const std::string& key, const std::vector<double>& v) {
  const Vec3 d(v[0], v[1], v[2]);
  if (!(d.norm() > 0)) c.fail(key, "a non-zero direction vector");
  return d.normalized();
}

// Dynjaw landmarks (Hannam et al. 2008), in metres, beside the bite point kDynjawRightMolar:
// condyle marker = the highest jaw marker (on the condyle's anterosuperior surface); the TMJ
// point 4 mm below it, dynjaw's own joint point (VERTICAL_TMJ_OFFSET, "approx centre of condyle").
const Vec3 kLeftCondyleMarker(0.0517785, 0.0314501, 0.083637);
constexpr double kTmjOffset = 0.004;  // [m]
// Posterior slope of the articular eminence below the horizontal, measured on dynjaw's maxilla
// surface (best-fit line, tests/masseter/test_eminence.cpp, docs/tools/metrics-bite.md), and the
// span of the sensitivity variants.
constexpr double kEminenceSlopeDeg = 44.0;
constexpr double kSlopeSpanDeg = 10.0;
constexpr double kPenaltyStiffness = 1.0e6;  // [N/m] about 0.1 mm under 100 N; results do not depend on it

json point_json(const Vec3& p) { return {p[0], p[1], p[2]}; }

json support_json(const std::string& name, const Vec3& p) {
  return {{"name", name}, {"point", point_json(p)}, {"stiffness", kPenaltyStiffness}};
}

// The method's model: molar fixed, each condyle (at its TMJ point, the centre of the condyle
// through which a frictionless contact's normal passes) held by its fossa in all directions but
// the eminence path (see docs/tools/metrics-bite.md for why both walls of the fossa count).
json method_model(const std::string& name, double slope_deg, const std::string& doc) {
  const Vec3 lc = kLeftCondyleMarker - Vec3(0, 0, kTmjOffset);
  const Vec3 rc(-lc[0], lc[1], lc[2]);
  json l = support_json("left_condyle", lc), r = support_json("right_condyle", rc);
  l["eminence_slope_deg"] = slope_deg;
  r["eminence_slope_deg"] = slope_deg;
  return {{"name", name}, {"doc", doc}, {"supports", {support_json("right_molar", kDynjawRightMolar), l, r}}};
}

json default_models() {
  const Vec3 rc(-kLeftCondyleMarker[0], kLeftCondyleMarker[1], kLeftCondyleMarker[2]);
  const json molar = support_json("right_molar", kDynjawRightMolar);
  json lcs = support_json("left_condyle", kLeftCondyleMarker), rcs = support_json("right_condyle", rc);
  const json springs = {{"name", "springs"},
                        {"doc", "alternative: isotropic linear springs at the right molar and both condyle markers"},
                        {"supports", {molar, lcs, rcs}}};
  lcs["eminence_slope_deg"] = 40.0;
  rcs["eminence_slope_deg"] = 40.0;
  const json sliding = {{"name", "sliding_condyles"},
                        {"doc", "alternative (the earlier variant): molar fixed; condyle markers slide along a chosen 40 deg slope"},
                        {"supports", {molar, lcs, rcs}}};
  return json::array(
      {method_model("method", kEminenceSlopeDeg,
                    "the method's: molar fixed; condyles slide without friction along the measured eminence slope"),
       method_model("method_slope_minus_10deg", kEminenceSlopeDeg - kSlopeSpanDeg, "sensitivity: the method's, eminence 10 deg flatter"),
       method_model("method_slope_plus_10deg", kEminenceSlopeDeg + kSlopeSpanDeg, "sensitivity: the method's, eminence 10 deg steeper"),
       springs, sliding});
}

}  // namespace

const std::vector<std::pair<std::string, ReactionSign>> kReactionSigns = {
    {"on_muscle", ReactionSign::on_muscle}, {"on_mandible", ReactionSign::on_mandible}};

BiteSettings read_bite_settings(Config& cfg) {
  const BiteSettings d;  // the defaults
  BiteSettings s;
  const auto bp = cfg.numbers("bite_point", {d.bite_point[0], d.bite_point[1], d.bite_point[2]}, 3,
                              Range::any(), "m", "where the bite force is measured (right molar, dynjaw)");
  s.bite_point = Vec3(bp[0], bp[1], bp[2]);
  s.bite_tolerance = cfg.number("bite_tolerance", d.bite_tolerance, Range::positive(), "m",
                                "largest distance between the bite point and the molar support");
  s.reaction_sign = cfg.choice("reaction_sign", d.reaction_sign, kReactionSigns,
                               "what the insertion reaction in result.h5 is: the force on the muscle "
                               "(the mandible gets minus it) or already the force on the mandible");
  std::vector<Config> models = cfg.children(
      "support_models", default_models(),
      "how the mandible is held (default: the method's model, its slope variants and two alternatives)");
  for (Config& mc : models) {
    SupportModel m;
    m.name = mc.string("name", "", {}, "name of the support model");
    if (m.name.empty()) mc.fail("name", "a non-empty name");
    m.doc = mc.string("doc", "", {}, "what the model assumes");
    for (Config sc :
         mc.children("supports", json(), "the springs, contacts and guides holding the mandible")) {
      Support sp;
      sp.name = sc.string("name", "", {}, "name of the support");
      sp.point = read_point(sc, "point", "support point on the mandible");
      const double k = sc.number_required("stiffness", Range::positive(), "N/m", "spring stiffness");
      const auto n = sc.numbers_optional("normal", 3, Range::any(), "1",
                                         "frictionless contact: held only along this normal");
      const auto f = sc.numbers_optional("free_direction", 3, Range::any(), "1",
                                         "frictionless guide: slides freely along this direction");
      const auto b = sc.number_optional("eminence_slope_deg", Range{-90.0, 90.0, true, true}, "deg",
                                        "frictionless guide along the articular eminence: slides in the sagittal plane, "
                                        "this far below the horizontal towards anterior");
      if (int(bool(n)) + int(bool(f)) + int(bool(b)) > 1)
        sc.fail(n ? "normal" : "free_direction", "only one of normal, free_direction and eminence_slope_deg");
      if (n) {
        const Vec3 u = unit(sc, "normal", *n);
        sp.stiffness = k * u * u.transpose();
        sp.kind = "plane";
      } else if (f || b) {
        const Vec3 u = f ? unit(sc, "free_direction", *f) : eminence_direction(*b);
        sp.stiffness = k * (Mat3::Identity() - u * u.transpose());
        sp.kind = "guide";
        if (b) sp.push = eminence_push(*b);
      } else {
        sp.stiffness = k * Mat3::Identity();
      }
      m.supports.push_back(sp);
    }
    if (m.supports.empty()) mc.fail("supports", "at least one support");
    for (const auto& o : s.models)
      if (o.name == m.name) mc.fail("name", "a name not used by another support model");
    s.models.push_back(m);
  }
  if (s.models.empty()) cfg.fail("support_models", "at least one support model");
  s.model =
      cfg.string("support_model", s.models.front().name, {}, "support model of the written time series");
  bool found = false;
  for (const auto& m : s.models) {
    found = found || m.name == s.model;
    if (bite_support(m, s.bite_point, s.bite_tolerance) < 0) {
      std::string list;
      for (const auto& sp : m.supports) list += (list.empty() ? "" : ", ") + sp.name + " " + format_point(sp.point);
      cfg.fail("bite_point", "a support point of support model '" + m.name + "' (it has " + list +
                                 "); the bite point " + format_point(s.bite_point) + " m is outside it");
    }
    if (support_conditioning(m) < 1e-10)
      throw InputError(cfg.where("support_models") + ": support model '" + m.name +
                       "' leaves the mandible free to move (a rigid motion meets no spring); add supports or directions");
  }
  if (!found) cfg.fail("support_model", "the name of one of the support_models");
  return s;
}

Vec3 eminence_direction(double slope_deg) {
  const double b = slope_deg * kPi / 180.0;
  return Vec3(0.0, -std::cos(b), -std::sin(b));
}

Vec3 eminence_push(double slope_deg) {
  const double b = slope_deg * kPi / 180.0;
  return Vec3(0.0, std::sin(b), -std::cos(b));
}

std::vector<double> contact_forces(const SupportModel& model, const SupportSolution& sol) {
  std::vector<double> f;
  for (std::size_t i = 0; i < model.supports.size(); ++i) f.push_back(model.supports[i].push.dot(sol.reactions[i]));
  return f;
}

double support_conditioning(const SupportModel& model) {
  const auto K = support_stiffness(model, nullptr);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(K);
  const auto ev = es.eigenvalues();
  return ev[5] > 0 ? ev[0] / ev[5] : 0.0;
}

int bite_support(const SupportModel& model, const Vec3& bite_point, double tolerance) {
  int best = -1;
  double dmin = tolerance;
  for (std::size_t i = 0; i < model.supports.size(); ++i) {
    const double d = (model.supports[i].point - bite_point).norm();
    if (d <= dmin) {
      dmin = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

SupportSolution solve_supports(const SupportModel& model, const Wrench& load) {
  double L = 1;
  const auto K = support_stiffness(model, &L);
  const Vec3 c = reference_point(model);
  Eigen::Matrix<double, 6, 1> f;
  f.head<3>() = load.force;
  f.tail<3>() = (load.moment - c.cross(load.force)) * L;  // moment about c, work-conjugate to theta / L
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(K);
  if (ldlt.info() != Eigen::Success || support_conditioning(model) < 1e-10)
    throw InputError("support model '" + model.name + "' leaves the mandible free to move");
  Eigen::Matrix<double, 6, 1> q = ldlt.solve(f);
  q.tail<3>() *= L;
  SupportSolution sol;
  sol.displacement = q.head<3>();
  sol.rotation = q.tail<3>();
  for (const auto& s : model.supports) sol.reactions.push_back(-s.stiffness * (support_map(s.point - c) * q));
  return sol;
}

BiteComponents bite_components(const Vec3& f) {
  BiteComponents b;
  b.lr = f[0];
  b.pa = -f[1];
  b.cc = f[2];
  b.magnitude = f.norm();
  double a = std::atan2(-b.lr, b.pa) * 180.0 / kPi;
  if (a >= 180.0) a = -180.0;  // posterior is -180 deg by convention
  b.angle_deg = a;
  return b;
}

Vec3 bite_force(const SupportModel& model, const Wrench& load, const Vec3& bite_point, double tolerance) {
  const int i = bite_support(model, bite_point, tolerance);
  require_input(i >= 0, "bite point " + format_point(bite_point) + " m is not a support of support model '" + model.name + "'");
  return -solve_supports(model, load).reactions[i];
}

}  // namespace mumodel::masseter
