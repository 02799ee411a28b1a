// SPDX-License-Identifier: GPL-3.0-or-later
// Measures the articular eminence and the condyle on ArtiSynth dynjaw's surfaces (MUMODEL_DATA_DIR,
// skipped when absent) and checks the `metrics bite` method model against them: its eminence slope
// (best-fit line of the posterior slope) and its condyle point (centre of the condyle's curvature).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "masseter_test.hpp"
#include "mumodel/masseter/bite.hpp"
#include "obj_soup.hpp"
#include "run_tool.hpp"

using namespace mumodel;
using namespace mumodel::masseter;
using mumodel_test::read_obj;
using mumodel_test::Soup;

namespace {

using masseter_test::kDeg;
const std::string kDir = std::string(MUMODEL_DATA_DIR) + "/artisynth-dynjaw";

// The measuring procedure (all lengths mm, the files' unit), documented in docs/bite.md.
constexpr double kHalfWidth = 4.0;        // sagittal sections at the condyle's x +- this (its central ~half)
constexpr double kSectionStep = 1.0;      // between sections
constexpr double kAhead = 20.0, kBehind = 12.0;  // profile from condyle y - kAhead to + kBehind
constexpr double kBelow = 8.0, kAbove = 10.0;    // surface points kept: condyle z - kBelow .. + kAbove
constexpr double kRoofAhead = 6.0, kRoofBehind = 8.0;  // where the fossa roof is sought
constexpr double kBand = 0.2;  // the best-fit line uses the slope between 20 % and 80 % of its height
constexpr double kGrid = 0.25;  // profile sampling step

// Amira landmark points after the "@1" line, cm -> mm.
std::vector<Vec3> read_landmarks(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line.rfind("@1", 0) != 0) {
  }
  std::vector<Vec3> p;
  Vec3 q;
  while (in >> q[0] >> q[1] >> q[2]) p.push_back(10.0 * q);
  return p;
}

// Segments (u, z)-(u, z) where the surface crosses the vertical plane x[axis] = value; u is the
// other horizontal coordinate (y for a sagittal plane, axis 0; x for a coronal one, axis 1).
std::vector<std::array<double, 4>> section(const Soup& s, int axis, double value) {
  const int other = 1 - axis;
  std::vector<std::array<double, 4>> seg;
  for (const auto& t : s.f) {
    std::vector<double> uz;
    for (int a = 0; a < 3; ++a) {
      const Vec3 &p = s.v[t[a]], &q = s.v[t[(a + 1) % 3]];
      if ((p[axis] - value) * (q[axis] - value) < 0) {
        const double w = (value - p[axis]) / (q[axis] - p[axis]);
        uz.push_back(p[other] + w * (q[other] - p[other]));
        uz.push_back(p[2] + w * (q[2] - p[2]));
      }
    }
    if (uz.size() == 4) seg.push_back({uz[0], uz[1], uz[2], uz[3]});
  }
  return seg;
}

// The lowest surface of a section over u in [u0, u1] (sampled every kGrid), keeping only
// points with z in [zlo, zhi]: what faces the condyle from above.
std::vector<std::pair<double, double>> lower_envelope(const std::vector<std::array<double, 4>>& seg, double u0, double u1,
                                                      double zlo, double zhi) {
  std::vector<std::pair<double, double>> low;
  for (double u = u0; u <= u1 + 1e-9; u += kGrid) {
    double zmin = INFINITY;
    for (const auto& g : seg)
      if ((g[0] - u) * (g[2] - u) <= 0 && g[0] != g[2]) {
        const double z = g[1] + (u - g[0]) / (g[2] - g[0]) * (g[3] - g[1]);
        if (z >= zlo && z <= zhi) zmin = std::min(zmin, z);
      }
    if (std::isfinite(zmin)) low.emplace_back(u, zmin);
  }
  return low;
}

struct Profile {
  double roof_y = 0, roof_z = 0, crest_y = 0, crest_z = 0, best_fit_deg = 0, top_roof_deg = 0;
  int samples = 0;
  std::vector<Vec3> slope;  // the points of the best-fit band
};

// The fossa-eminence profile of one section: the lowest surface over the condyle, its highest
// point (fossa roof), the lowest point in front of it (eminence crest), and the posterior slope's
// best-fit line (middle 60 % of its height) and top-roof line, both as angles to the horizontal.
Profile measure(const Soup& s, const Vec3& c, double x0) {
  const auto low = lower_envelope(section(s, 0, x0), c[1] - kAhead, c[1] + kBehind, c[2] - kBelow, c[2] + kAbove);
  Profile p;
  p.roof_z = -INFINITY;
  for (const auto& [y, z] : low)
    if (y >= c[1] - kRoofAhead && y <= c[1] + kRoofBehind && z > p.roof_z) p.roof_y = y, p.roof_z = z;
  p.crest_z = INFINITY;
  for (const auto& [y, z] : low)
    if (y <= p.roof_y && z < p.crest_z) p.crest_y = y, p.crest_z = z;
  const double h = p.roof_z - p.crest_z;
  double sy = 0, sz = 0, syy = 0, syz = 0;
  for (const auto& [y, z] : low)
    if (y >= p.crest_y && y <= p.roof_y && z >= p.crest_z + kBand * h && z <= p.roof_z - kBand * h) {
      ++p.samples;
      sy += y, sz += z, syy += y * y, syz += y * z;
      p.slope.emplace_back(x0, y, z);
    }
  const double n = p.samples;
  p.best_fit_deg = std::atan((n * syz - sy * sz) / (n * syy - sy * sy)) * kDeg;
  p.top_roof_deg = std::atan2(h, p.roof_y - p.crest_y) * kDeg;
  return p;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Angle below the horizontal, towards anterior, of a guide's free direction (the stiffness's
// null direction).
double guide_slope_deg(const Support& s) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(s.stiffness);
  const Vec3 d = es.eigenvectors().col(0);
  return std::atan2(std::abs(d[2]), std::abs(d[1])) * kDeg;
}

const SupportModel& method_model(const BiteSettings& s) {
  for (const auto& m : s.models)
    if (m.name == s.model) return m;
  throw std::runtime_error("no default model");
}

bool have_data() {
  return mumodel_test::exists(kDir + "/maxilla.obj") && mumodel_test::exists(kDir + "/jaw_smooth.obj") &&
         mumodel_test::exists(kDir + "/jawFixedMarkers.landmarkAscii");
}

// Condyle marker: the highest jaw marker (as dynjaw's JawModel takes it), left side.
Vec3 condyle_marker() {
  const auto m = read_landmarks(kDir + "/jawFixedMarkers.landmarkAscii");
  return *std::max_element(m.begin(), m.end(), [](const Vec3& a, const Vec3& b) { return a[2] < b[2]; });
}

}  // namespace

TEST(Eminence, MeasuredSlopeIsTheMethodModelsDefault) {
  if (!have_data())
    GTEST_SKIP() << "no " << kDir
                 << " (not distributed with mumodel: configure with -DMUMODEL_DATA_DIR=FOLDER)";
  const Soup maxilla = read_obj(kDir + "/maxilla.obj");
  ASSERT_EQ(maxilla.v.size(), 10155u);
  const Vec3 left = condyle_marker();
  ASSERT_NEAR(left[2], 83.637, 1e-3);
  std::vector<double> best_fit, top_roof;
  for (const double side : {1.0, -1.0}) {
    const Vec3 c(side * left[0], left[1], left[2]);
    std::vector<double> bf;
    std::vector<Vec3> band;
    for (double d = -kHalfWidth; d <= kHalfWidth + 1e-9; d += kSectionStep) {
      const Profile p = measure(maxilla, c, c[0] + d);
      // The fossa and the eminence are in the surface: a roof above the condyle, a crest in front
      // of it lower than the roof by a plausible eminence height (dry skulls: 5.8-6.9 mm on average).
      EXPECT_GT(p.roof_z, c[2]) << "x " << c[0] + d;
      EXPECT_LT(p.roof_z, c[2] + kAbove) << "x " << c[0] + d;
      EXPECT_GT(c[1] - p.crest_y, 3.0) << "x " << c[0] + d;
      EXPECT_GT(p.roof_z - p.crest_z, 3.0) << "x " << c[0] + d;
      EXPECT_GE(p.samples, 5) << "x " << c[0] + d;
      bf.push_back(p.best_fit_deg);
      band.insert(band.end(), p.slope.begin(), p.slope.end());
      best_fit.push_back(p.best_fit_deg);
      top_roof.push_back(p.top_roof_deg);
      if (std::abs(d) < 1e-9)
        std::cout << "[eminence] " << (side > 0 ? "left" : "right") << " condyle section x = " << c[0] << " mm: roof ("
                  << p.roof_y << ", " << p.roof_z << ") mm, crest (" << p.crest_y << ", " << p.crest_z << ") mm, height "
                  << p.roof_z - p.crest_z << " mm, best-fit " << p.best_fit_deg << " deg, top-roof " << p.top_roof_deg
                  << " deg\n";
    }
    // Orientation of the slope: a plane z = a + g_x x + g_y y through all band points.
    Eigen::MatrixXd A(band.size(), 3);
    Eigen::VectorXd zb(band.size());
    for (size_t i = 0; i < band.size(); ++i) {
      A.row(i) << 1, band[i][0], band[i][1];
      zb[i] = band[i][2];
    }
    const Eigen::Vector3d g = A.colPivHouseholderQr().solve(zb);
    const double rms = std::sqrt((A * g - zb).squaredNorm() / band.size());
    std::cout << "[eminence] " << (side > 0 ? "left" : "right") << ": best-fit median " << median(bf) << " deg over "
              << bf.size() << " sections (" << *std::min_element(bf.begin(), bf.end()) << " .. "
              << *std::max_element(bf.begin(), bf.end()) << "); plane through " << band.size() << " band points: sagittal "
              << std::atan(g[2]) * kDeg << " deg, rising laterally " << std::atan(side * g[1]) * kDeg
              << " deg, steepest ascent " << std::atan2(side * g[1], g[2]) * kDeg << " deg lateral of posterior, rms "
              << rms << " mm\n";
    // The fossa is concave across too: in the coronal section through the condyle, the surface
    // 8 mm medial of the roof is well below it (a medial wall holds the condyle mediolaterally).
    const auto across = lower_envelope(section(maxilla, 1, c[1]), c[0] - 12, c[0] + 12, c[2] - kBelow, c[2] + kAbove);
    double roof_x = 0, roof_z = -INFINITY;
    for (const auto& [x, z] : across)
      if (std::abs(x - c[0]) <= kHalfWidth && z > roof_z) roof_x = x, roof_z = z;
    const auto at = [&](double x) -> double {
      for (const auto& [u, z] : across)
        if (std::abs(u - x) < 0.5 * kGrid) return z;
      return NAN;
    };
    const double medial = at(roof_x - side * 8), lateral = at(roof_x + side * 8);
    std::cout << "[eminence] " << (side > 0 ? "left" : "right") << " coronal section y = " << c[1] << " mm: roof x = " << roof_x
              << " mm, z = " << roof_z << " mm; 8 mm medial " << roof_z - medial << " mm lower, 8 mm lateral "
              << roof_z - lateral << " mm lower\n";
    EXPECT_GT(roof_z - medial, 3.0);
  }
  const double measured = median(best_fit);
  // The occlusal plane through the lower incisor marker and both bite points (dynjaw): its
  // sagittal rise towards posterior, to state the slope against it too.
  Config none = Config::empty();
  const BiteSettings s = read_bite_settings(none);
  const auto marks = read_landmarks(kDir + "/jawFixedMarkers.landmarkAscii");
  const Vec3 incisor = *std::min_element(marks.begin(), marks.end(), [](const Vec3& a, const Vec3& b) { return a[1] < b[1]; });
  const Vec3 molar = 1e3 * s.bite_point;
  const double occlusal = std::atan2(molar[2] - incisor[2], molar[1] - incisor[1]) * kDeg;
  std::cout << "[eminence] best-fit median " << measured << " deg (both sides), top-roof median " << median(top_roof)
            << " deg to the horizontal; occlusal plane " << occlusal << " deg, so " << measured - occlusal
            << " deg to the occlusal plane\n";
  EXPECT_NEAR(occlusal, 11.15, 0.01);  // (47.0 - 41.764) / (46.958 - 20.4) mm
  const SupportModel& m = method_model(s);
  for (size_t i = 1; i < m.supports.size(); ++i) {
    EXPECT_EQ(m.supports[i].kind, "guide") << m.supports[i].name;
    // The default is the measurement rounded to a degree.
    EXPECT_NEAR(guide_slope_deg(m.supports[i]), measured, 0.5) << m.supports[i].name;
  }
}

TEST(Eminence, MethodCondylePointIsTheCondylesCentreOfCurvature) {
  if (!have_data())
    GTEST_SKIP() << "no " << kDir
                 << " (not distributed with mumodel: configure with -DMUMODEL_DATA_DIR=FOLDER)";
  const Soup jaw = read_obj(kDir + "/jaw_smooth.obj");
  const Vec3 c = condyle_marker();
  // Circle fit (algebraic, least squares) to the condyle head in its sagittal section: the points
  // within 4.5 mm of the top and 10 mm of the marker in y.
  Eigen::MatrixXd A(0, 3);
  Eigen::VectorXd b(0);
  for (const auto& g : section(jaw, 0, c[0]))
    for (int e = 0; e < 2; ++e) {
      const double y = g[2 * e], z = g[2 * e + 1];
      if (z < c[2] - 4.5 || std::abs(y - c[1]) > 10) continue;
      A.conservativeResize(A.rows() + 1, 3);
      b.conservativeResize(b.size() + 1);
      A.row(A.rows() - 1) << y, z, 1;
      b[b.size() - 1] = y * y + z * z;
    }
  ASSERT_GT(A.rows(), 20);
  const Eigen::Vector3d q = A.colPivHouseholderQr().solve(b);
  const double yc = q[0] / 2, zc = q[1] / 2, r = std::sqrt(q[2] + yc * yc + zc * zc);
  std::cout << "[condyle] sagittal circle fit: centre (" << yc << ", " << zc << ") mm, radius " << r << " mm, "
            << A.rows() << " points\n";
  Config none = Config::empty();
  const BiteSettings s = read_bite_settings(none);
  const Vec3 p = 1e3 * method_model(s).supports.at(1).point;  // left condyle, mm
  EXPECT_NEAR(p[0], c[0], 1e-6);
  const double dist = std::hypot(p[1] - yc, p[2] - zc);
  std::cout << "[condyle] method's condyle point (" << p[1] << ", " << p[2] << ") mm is " << dist << " mm from the centre\n";
  EXPECT_GT(r, 3.0);
  EXPECT_LT(r, 7.0);
  EXPECT_LT(dist, 0.5 * r);  // well inside the head: contact normals pass close to it
}
