// SPDX-License-Identifier: GPL-3.0-or-later
// Rigid-mandible bite equilibrium: reactions of a statically determinate support set and of the
// method's support model (molar fixed, condyles on the eminence) against hand statics, stiffness
// independence there, force and moment balance in general, symmetric sharing, mechanisms refused,
// the angle convention, and support-model config checks.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "mumodel/errors.hpp"
#include "mumodel/masseter/bite.hpp"
#include "mumodel/masseter/bite_run.hpp"
#include "run_tool.hpp"

using namespace mumodel;
using namespace mumodel::masseter;

namespace {

Support fixed(const std::string& n, Vec3 p, double k) { return {n, p, k * Mat3::Identity(), "fixed"}; }
Support guide(const std::string& n, Vec3 p, double k, Vec3 s) {
  s.normalize();
  return {n, p, k * (Mat3::Identity() - s * s.transpose()), "guide"};
}
Support plane(const std::string& n, Vec3 p, double k, Vec3 u) {
  u.normalize();
  return {n, p, k * u * u.transpose(), "plane"};
}

}  // namespace

TEST(BiteSupports, DeterminateSupportsMatchHandStatics) {
  // O fixed (3), A = (0, L, 0) guided along y (holds x, z), B = (L, L, 0) on a plane z (holds z):
  // six constraints. A weight W down at (a, b, 0) gives, by moments about O,
  // B_z = a W / L, A_z = (b - a) W / L, O_z = W - b W / L, all horizontal reactions 0.
  const double L = 0.05, W = 100, a = 0.3 * L, b = 0.6 * L;
  for (double kA : {1e5, 1e6, 3e7}) {
    SupportModel m{"det", "", {fixed("O", Vec3::Zero(), 1e6), guide("A", Vec3(0, L, 0), kA, Vec3::UnitY()),
                                 plane("B", Vec3(L, L, 0), 2e6, Vec3::UnitZ())}};
    Wrench w;
    w.force = Vec3(0, 0, -W);
    w.moment = Vec3(a, b, 0).cross(w.force);
    const auto s = solve_supports(m, w);
    EXPECT_NEAR(s.reactions[2][2], a * W / L, 1e-9 * W);
    EXPECT_NEAR(s.reactions[1][2], (b - a) * W / L, 1e-9 * W);
    EXPECT_NEAR(s.reactions[0][2], W - b * W / L, 1e-9 * W);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(s.reactions[i][0], 0.0, 1e-9 * W);
      EXPECT_NEAR(s.reactions[i][1], 0.0, 1e-9 * W);
    }
  }
}

// The method's model on a hand-solved case: three supports, one load. Molar M fixed at the
// origin; condyles L = (75, 50, 40) mm and R = (-25, 50, 40) mm each slide along the eminence,
// slope atan(3/4) = 36.87 deg (s = (0, -0.8, -0.6)), held along n = (0, -0.6, 0.8) and x. Load
// F = (0, -40, 300) N at P = (25, 30, 30) mm. Reactions on the mandible: M = (Mx, My, Mz),
// L: (X_L, 0, 0) + N_L n, R: (X_R, 0, 0) + N_R n. Moments about M (forces along x have no x moment):
//   x: 0.064 (N_L + N_R) + 10.2 = 0                                  -> N_L + N_R = -159.375
//   y: 0.04 (X_L + X_R) - 0.06 N_L + 0.02 N_R - 7.5 = 0
//   z: -0.05 (X_L + X_R) - 0.045 N_L + 0.015 N_R - 1.0 = 0
// Eliminating S = X_L + X_R: 2.4 N_L - 0.8 N_R + 207.5 = 0 -> N_L = -104.6875, N_R = -54.6875,
// S = 57.8125. Forces: Mx = -S = -57.8125, My = 0.6 (N_L + N_R) + 40 = -55.625,
// Mz = -0.8 (N_L + N_R) - 300 = -172.5. Seven constraints for six motions: only S is fixed by
// statics; X_L - X_R is a self-equilibrated pair along the line LR that touches nothing else, so
// springs split S as k_L : k_R. Both contacts press (-N along n = +N along the push direction).
TEST(BiteSupports, MethodModelMatchesHandStatics) {
  const double slope = std::atan2(3.0, 4.0) * 180.0 / 3.14159265358979323846;
  const Vec3 molar(-57.8125, -55.625, -172.5);
  // Penalty stiffnesses from soft to stiff, equal and unequal (molar, left, right) [N/m].
  for (const auto& k : {std::array<double, 3>{1e3, 1e3, 1e3}, std::array<double, 3>{1e6, 2e6, 1e6},
                        std::array<double, 3>{1e9, 1e7, 3e8}, std::array<double, 3>{1e12, 1e12, 1e12}}) {
    std::ostringstream cfg;
    cfg.precision(17);
    cfg << R"({"bite_point": [0, 0, 0], "support_models": [{"name": "m", "supports": [)"
        << R"({"name": "molar", "point": [0, 0, 0], "stiffness": )" << k[0] << "},"
        << R"({"name": "L", "point": [0.075, 0.05, 0.04], "stiffness": )" << k[1] << R"(, "eminence_slope_deg": )" << slope << "},"
        << R"({"name": "R", "point": [-0.025, 0.05, 0.04], "stiffness": )" << k[2] << R"(, "eminence_slope_deg": )" << slope
        << "}]}]}";
    Config c(json::parse(cfg.str()), "bite.json");
    const BiteSettings st = read_bite_settings(c);
    c.finish();
    const SupportModel& m = st.models.at(0);
    Wrench w;
    w.force = Vec3(0, -40, 300);
    w.moment = Vec3(0.025, 0.03, 0.03).cross(w.force);
    const auto s = solve_supports(m, w);
    const double tol = 1e-9 * 300;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.reactions[0][i], molar[i], tol) << "k " << k[0] << " " << k[1] << " " << k[2];
    EXPECT_NEAR(s.reactions[1][1], 0.6 * 104.6875, tol);
    EXPECT_NEAR(s.reactions[1][2], -0.8 * 104.6875, tol);
    EXPECT_NEAR(s.reactions[2][1], 0.6 * 54.6875, tol);
    EXPECT_NEAR(s.reactions[2][2], -0.8 * 54.6875, tol);
    EXPECT_NEAR(s.reactions[1][0], 57.8125 * k[1] / (k[1] + k[2]), tol);
    EXPECT_NEAR(s.reactions[2][0], 57.8125 * k[2] / (k[1] + k[2]), tol);
    const auto p = contact_forces(m, s);
    EXPECT_EQ(p[0], 0.0);  // the molar declares no one-sided direction
    EXPECT_NEAR(p[1], 104.6875, tol);
    EXPECT_NEAR(p[2], 54.6875, tol);
    const Vec3 bite = bite_force(m, w, st.bite_point, st.bite_tolerance);
    EXPECT_LT((bite + molar).norm(), 1e-9 * molar.norm());
  }
}

// A single frictionless normal at each condyle with the molar fixed is 5 constraints for 6
// motions: the mandible can still turn about an axis through the molar, so it is refused.
TEST(BiteSupports, PlaneContactsAtBothCondylesLeaveAMechanism) {
  const json model = {{"name", "planes"},
                      {"supports",
                       {{{"name", "molar"}, {"point", {-0.0248, -0.0204, 0.047}}, {"stiffness", 1e6}},
                        {{"name", "l"}, {"point", {0.0518, 0.0315, 0.0796}}, {"stiffness", 1e6}, {"normal", {0, -0.64, 0.77}}},
                        {{"name", "r"}, {"point", {-0.0518, 0.0315, 0.0796}}, {"stiffness", 1e6}, {"normal", {0, -0.64, 0.77}}}}}};
  Config c(json{{"support_models", {model}}}, "bite.json");
  try {
    read_bite_settings(c);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("free to move"), std::string::npos) << e.what();
  }
}

TEST(BiteSettings, EminenceSlopeIsAGuideAlongTheSagittalPath) {
  // Molar, the condyle under test and an isotropic third support (two would leave a hinge).
  const auto condyle_of = [](const json& condyle) {
    const json molar = {{"name", "molar"}, {"point", {-0.0248, -0.0204, 0.047}}, {"stiffness", 1e6}};
    const json other = {{"name", "d"}, {"point", {-0.05, 0.03, 0.08}}, {"stiffness", 1e6}};
    Config c(json{{"support_models", {{{"name", "m"}, {"supports", {molar, condyle, other}}}}}}, "bite.json");
    return read_bite_settings(c).models.at(0).supports.at(1);
  };
  const json base = {{"name", "c"}, {"point", {0.05, 0.03, 0.08}}, {"stiffness", 2e6}};
  json by_slope = base, by_vector = base;
  by_slope["eminence_slope_deg"] = 30.0;
  by_vector["free_direction"] = {0.0, -std::sqrt(3.0) / 2, -0.5};  // (0, -cos 30, -sin 30)
  const Support s1 = condyle_of(by_slope), s2 = condyle_of(by_vector);
  EXPECT_EQ(s1.kind, "guide");
  EXPECT_LT((s1.stiffness - s2.stiffness).norm(), 1e-9 * 2e6);
  EXPECT_LT((s1.stiffness * Vec3(0.0, -std::sqrt(3.0) / 2, -0.5)).norm(), 1e-9);  // free along the path
  EXPECT_LT((s1.push - Vec3(0.0, 0.5, -std::sqrt(3.0) / 2)).norm(), 1e-12);      // the fossa presses down and back
  EXPECT_EQ(s2.push.norm(), 0.0);                                                 // a bare free_direction declares none
  for (const auto& [key, value] : {std::pair<std::string, json>{"eminence_slope_deg", 90.0}, {"normal", {0, 0, 1}}}) {
    json bad = by_slope;
    bad[key] = value;
    EXPECT_THROW(condyle_of(bad), InputError) << key;
  }
}

TEST(BiteSupports, ReactionsBalanceAnyLoad) {
  SupportModel m{"springs", "", {fixed("m", Vec3(-0.025, -0.02, 0.047), 1e6), fixed("l", Vec3(0.052, 0.031, 0.084), 2e6),
                                 fixed("r", Vec3(-0.052, 0.031, 0.084), 5e5)}};
  Wrench w;
  w.force = Vec3(3.0, -40.0, 250.0);
  w.moment = Vec3(1.5, -2.0, 0.7);
  const auto s = solve_supports(m, w);
  Vec3 F = w.force, M = w.moment;
  for (size_t i = 0; i < m.supports.size(); ++i) {
    F += s.reactions[i];
    M += m.supports[i].point.cross(s.reactions[i]);
  }
  EXPECT_LT(F.norm(), 1e-9 * w.force.norm());
  EXPECT_LT(M.norm(), 1e-9 * w.moment.norm() + 1e-9);
}

TEST(BiteSupports, CentredLoadIsSharedEquallyByEqualSprings) {
  const Vec3 p[3] = {Vec3(0.03, 0, 0), Vec3(-0.015, 0.026, 0), Vec3(-0.015, -0.026, 0)};
  SupportModel m{"tri", "", {fixed("a", p[0], 1e6), fixed("b", p[1], 1e6), fixed("c", p[2], 1e6)}};
  Wrench w;
  w.force = Vec3(0, 0, 90);
  w.moment = ((p[0] + p[1] + p[2]) / 3).cross(w.force);
  const auto s = solve_supports(m, w);
  for (const auto& r : s.reactions) EXPECT_NEAR(r[2], -30.0, 1e-9);
  EXPECT_NEAR(s.rotation.norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.displacement[2], 90.0 / 3e6, 1e-15);
}

TEST(BiteSupports, MechanismsAreRefused) {
  // Two points leave the rotation about the line through them free.
  SupportModel m{"two", "", {fixed("a", Vec3::Zero(), 1e6), fixed("b", Vec3(0.05, 0, 0), 1e6)}};
  EXPECT_LT(support_conditioning(m), 1e-10);
  EXPECT_THROW(solve_supports(m, Wrench{}), InputError);
}

TEST(BiteComponents, HorizontalAngleConvention) {
  // Frame: +x left, -y anterior, +z superior; 0 deg anterior, -90 deg left, -180 deg posterior.
  EXPECT_NEAR(bite_components(Vec3(0, -1, 0)).angle_deg, 0.0, 1e-12);
  EXPECT_NEAR(bite_components(Vec3(1, 0, 5)).angle_deg, -90.0, 1e-12);
  EXPECT_NEAR(bite_components(Vec3(0, 1, 0)).angle_deg, -180.0, 1e-12);
  EXPECT_NEAR(bite_components(Vec3(-1, 0, 0)).angle_deg, 90.0, 1e-12);
  EXPECT_NEAR(bite_components(Vec3(1, -1, 0)).angle_deg, -45.0, 1e-12);
  const auto b = bite_components(Vec3(3, -4, 12));
  EXPECT_DOUBLE_EQ(b.lr, 3);
  EXPECT_DOUBLE_EQ(b.pa, 4);
  EXPECT_DOUBLE_EQ(b.cc, 12);
  EXPECT_DOUBLE_EQ(b.magnitude, 13);
}

TEST(BiteSettings, DefaultIsTheMethodsModelWithItsSlopeVariantsAndTheAlternatives) {
  Config cfg = Config::empty();
  const BiteSettings s = read_bite_settings(cfg);
  cfg.finish();
  EXPECT_EQ(s.model, "method");
  std::vector<std::string> names;
  for (const auto& m : s.models) {
    names.push_back(m.name);
    EXPECT_GE(bite_support(m, s.bite_point, s.bite_tolerance), 0) << m.name;
    EXPECT_GT(support_conditioning(m), 1e-10) << m.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"method", "method_slope_minus_10deg", "method_slope_plus_10deg", "springs",
                                             "sliding_condyles"}));
  EXPECT_EQ(cfg.effective()["support_models"].size(), 5u);
  // The method's: molar fixed in every direction; the condyles' free directions 10 deg apart.
  const auto slope_of = [](const SupportModel& m) {
    const Support& c = m.supports.at(1);
    Eigen::SelfAdjointEigenSolver<Mat3> es(c.stiffness);
    const Vec3 free = es.eigenvectors().col(0);  // the zero eigenvalue's direction
    return std::atan2(std::abs(free[2]), std::abs(free[1])) * 180.0 / 3.14159265358979323846;
  };
  EXPECT_LT((s.models[0].supports[0].stiffness - 1e6 * Mat3::Identity()).norm(), 1e-6);
  EXPECT_NEAR(slope_of(s.models[1]), slope_of(s.models[0]) - 10, 1e-9);
  EXPECT_NEAR(slope_of(s.models[2]), slope_of(s.models[0]) + 10, 1e-9);
  // A masseter-like pull (up and forward) makes a cranial bite force under every model, and
  // presses both condyles onto their eminences under the method's.
  Wrench w;
  w.force = Vec3(0, -60, 300);
  w.moment = Vec3(0, 0.01, 0.06).cross(w.force);
  for (const auto& m : s.models) EXPECT_GT(bite_force(m, w, s.bite_point, s.bite_tolerance)[2], 0) << m.name;
  const auto p = contact_forces(s.models[0], solve_supports(s.models[0], w));
  EXPECT_GT(p[1], 0);
  EXPECT_GT(p[2], 0);
}

// The pipeline's config spells out the built-in defaults.
TEST(BiteSettings, PipelineConfigIsTheDefault) {
  Config file = Config::from_file(std::string(MUMODEL_SOURCE) + "/pipelines/masseter/config/bite.json");
  Config none = Config::empty();
  const BiteSettings a = read_bite_settings(file), b = read_bite_settings(none);
  file.finish();
  EXPECT_EQ(a.model, b.model);
  EXPECT_LT((a.bite_point - b.bite_point).norm(), 1e-12);
  ASSERT_EQ(a.models.size(), b.models.size());
  for (size_t i = 0; i < a.models.size(); ++i) {
    EXPECT_EQ(a.models[i].name, b.models[i].name);
    EXPECT_EQ(a.models[i].doc, b.models[i].doc);
    ASSERT_EQ(a.models[i].supports.size(), b.models[i].supports.size());
    for (size_t j = 0; j < a.models[i].supports.size(); ++j) {
      const Support &x = a.models[i].supports[j], &y = b.models[i].supports[j];
      EXPECT_EQ(x.name, y.name);
      EXPECT_EQ(x.kind, y.kind);
      EXPECT_LT((x.point - y.point).norm(), 1e-12) << a.models[i].name << " " << x.name;
      EXPECT_LT((x.stiffness - y.stiffness).norm(), 1e-9 * y.stiffness.norm()) << a.models[i].name << " " << x.name;
      EXPECT_LT((x.push - y.push).norm(), 1e-12) << a.models[i].name << " " << x.name;
    }
  }
}

TEST(BiteSettings, BitePointOutsideEverySupportModelIsAnInputError) {
  Config cfg(json{{"bite_point", {0.0, -0.05, 0.04}}}, "bite.json");
  try {
    read_bite_settings(cfg);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bite_point"), std::string::npos) << e.what();
  }
  Config two(json{{"support_models",
                   {{{"name", "two"},
                     {"supports",
                      {{{"name", "molar"}, {"point", {-0.0248, -0.0204, 0.047}}, {"stiffness", 1e6}},
                       {{"name", "c"}, {"point", {0.05, 0.03, 0.08}}, {"stiffness", 1e6}}}}}}}},
             "bite.json");
  EXPECT_THROW(read_bite_settings(two), InputError);
}

TEST(MetricsBiteTool, BitePointOutsideTheSupportsExitsTwoAndWritesNothing) {
  mumodel_test::TempDir dir("bite-bad");
  std::ofstream(dir / "bite.json") << R"({"bite_point": [0.0, -0.05, 0.04]})";
  const auto r = mumodel_test::run(mumodel_test::bin("metrics") + " bite --config " + (dir / "bite.json") + " --left " +
                                   (dir / "l.h5") + " --right " + (dir / "r.h5") + " --summary " + (dir / "s.json") +
                                   " -o " + (dir / "bite.csv"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("metrics: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside"), std::string::npos) << r.err;
  EXPECT_FALSE(mumodel_test::exists(dir / "bite.csv"));
  EXPECT_FALSE(mumodel_test::exists(dir / "s.json"));
}

// Two reaction sets (both heads' origins) as one load on the mandible: the force is minus the sum
// of the reactions on the muscle, the moment about the origin minus sum (M_i + p_i x F_i), by hand.
TEST(MandibleLoad, SetsSummedWithTheirMomentsAboutTheOrigin) {
  const ReactionSeries a{{0.0, 1.0}, {1, 0, 0, 2, 0, 0}, {0, 0, 0.5, 0, 0, 1}, Vec3(0, 1, 0)};
  const ReactionSeries b{{0.0, 1.0}, {0, 0, 3, 0, 0, 6}, {0, 0, 0, 0, 0, 0}, Vec3(2, 0, 0)};
  const LoadSeries sum = mandible_load(std::vector<ReactionSeries>{a, b}, true);
  ASSERT_EQ(sum.load.size(), 2u);
  // Step 1: F = -(1,0,0) - (0,0,3); M = -[(0,0,0.5) + (0,1,0) x (1,0,0)] - [(2,0,0) x (0,0,3)]
  //   = -(0,0,0.5) - (0,0,-1) - (0,-6,0) = (0, 6, 0.5).
  EXPECT_EQ(sum.load[1].force, Vec3(-2, 0, -6));
  EXPECT_EQ(sum.load[0].force, Vec3(-1, 0, -3));
  EXPECT_EQ(sum.load[0].moment, Vec3(0, 6, 0.5));
  // Each part alone is the one-set load; the sum is theirs.
  const LoadSeries la = mandible_load(a, true), lb = mandible_load(b, true);
  EXPECT_EQ(sum.load[1].moment, la.load[1].moment + lb.load[1].moment);
}
