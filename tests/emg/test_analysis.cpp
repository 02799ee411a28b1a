// SPDX-License-Identifier: GPL-3.0-or-later
// The cuboid study at reduced size: the conduction velocity recovered from the delay between
// single-differential channels along one fibre within 2 %, and MUAP amplitude falling with depth.
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"
#include "mumodel/emg/analysis.hpp"
#include "mumodel/emg/simulate.hpp"

using namespace mumodel;
using namespace mumodel::emg;

namespace {

using emg_test::kLead;

// One fibre along x over [x0, x1] m with its innervation zone at x_iz, `depth` below the grid
// (default: [0, 0.3], 0.1; a grid of 8 rows (10 mm) x 3 columns centred at x = 0.175 m has all rows
// beyond the innervation zone).
MatXd muap(double v, double depth, const Montage& m, double fs, double x0 = 0.0, double x_iz = 0.1,
           double x1 = 0.3) {
  IapParams p;
  p.velocity = v;
  MatX3 pl(3, 3);
  pl << x0, 0, -depth, x_iz, 0, -depth, x1, 0, -depth;
  const std::vector<Fibre> f = {make_fibre(pl, 1, 2.5e-4, 0)};
  return muap_templates(f, 1, m, kLead, p, fs, template_samples(f, p, 1e-6, fs))[0];
}

Montage grid(const std::string& derivation, double centre = 0.175) {
  return emg_test::montage(json::array({{{"kind", "grid"},
                                         {"rows", 8},
                                         {"columns", 3},
                                         {"spacing", 0.01},
                                         {"centre", {centre, 0.0, 0.0}},
                                         {"derivation", derivation}}}));
}

}  // namespace

TEST(EmgAnalysis, DelayOfAShiftedPulseIsTheShift) {
  std::vector<double> x(64), y(64);
  for (int j = 0; j < 64; ++j) {
    x[j] = std::exp(-0.5 * std::pow((j - 20.0) / 3.0, 2));
    y[j] = std::exp(-0.5 * std::pow((j - 20.0 - 3.37) / 3.0, 2));
  }
  EXPECT_NEAR(delay_samples(x, y, 20), 3.37, 0.01);
}

TEST(EmgAnalysis, MultichannelDelayOfShiftedPulsesIsTheShiftEitherWay) {
  for (double th : {2.3, -1.7}) {
    std::vector<std::vector<double>> x(5, std::vector<double>(64));
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 64; ++j)
        x[k][j] = (j - 30.0 - k * th) * std::exp(-0.5 * std::pow((j - 30.0 - k * th) / 3.0, 2));
    EXPECT_NEAR(ml_delay(x, 8), th, 0.01);
    EXPECT_NEAR(aligned_correlation(x[0], x[1], th), 1.0, 1e-6);
  }
}

// The cuboid's arrangement (pipelines/cuboid): the innervation zone 10 mm before the first row,
// the fibre end 63 mm after the last, 12.5 mm deep. The first double-differential pair still
// carries the generation of the two waves (a delay 15 % short in the single-differential mean the
// tool used before); it is left out, and the rest give v within 0.5 %.
TEST(EmgAnalysis, ConductionVelocityLeavesOutTheChannelsAtTheInnervationZone) {
  for (const char* d : {"monopolar", "single-differential", "double-differential"}) {
    const Montage m = grid(d, 0.245);
    for (double v : {3.0, 4.0, 5.0}) {
      const VelocityEstimate e =
          conduction_velocity(muap(v, 0.0125, m, 2048, 0.0571, 0.2, 0.3429), m, 0, 2048, 0.99);
      EXPECT_EQ(e.column, 1);
      EXPECT_LT(e.correlation.front(), 0.99) << d << " " << v;
      EXPECT_GT(e.first_row, 0) << d << " " << v;
      EXPECT_NEAR(e.velocity / v, 1.0, 0.005) << d << " " << v;
    }
  }
}

// 50 mm deep the surface sees mostly what does not travel: no pair keeps the shape, no estimate.
TEST(EmgAnalysis, NoConductionVelocityFromADeepFibre) {
  const Montage m = grid("single-differential", 0.245);
  const VelocityEstimate e =
      conduction_velocity(muap(4.0, 0.05, m, 2048, 0.0571, 0.2, 0.3429), m, 0, 2048, 0.99);
  EXPECT_EQ(e.velocity, 0.0);
  EXPECT_EQ(e.first_row, -1);
  for (double c : e.correlation) EXPECT_LT(c, 0.99);
}

TEST(EmgAnalysis, ConductionVelocityFromInterChannelDelayWithin2Percent) {
  const Montage m = grid("single-differential");
  for (double v : {3.0, 4.0, 5.0}) {
    const VelocityEstimate e = conduction_velocity(muap(v, 0.005, m, 2048), m, 0, 2048, 0.99);
    EXPECT_EQ(e.column, 1);  // the column above the fibre
    EXPECT_NEAR(e.velocity / v, 1.0, 0.02) << v;
  }
}

TEST(EmgAnalysis, AmplitudeFallsWithDepth) {
  const Montage m = grid("monopolar");
  double last = std::numeric_limits<double>::infinity();
  for (double depth : {0.003, 0.006, 0.012, 0.024}) {
    const MatXd T = muap(4.0, depth, m, 2048);
    const double p2p = (T.rowwise().maxCoeff() - T.rowwise().minCoeff()).maxCoeff();
    EXPECT_LT(p2p, last) << depth;
    last = p2p;
  }
}
