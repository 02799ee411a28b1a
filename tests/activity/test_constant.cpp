// SPDX-License-Identifier: GPL-3.0-or-later
// The status-quo spatially constant activity (Sect. 2.3.3): volume shares from kappa weigh every
// evaluation point by its micro-point count; alpha_const is the share-weighted sum; the tetanic
// activity follows the drive, 1 at its peak.
#include <gtest/gtest.h>

#include "mumodel/activity/constant.hpp"
#include "mumodel/errors.hpp"

using namespace mumodel::activity;

TEST(ActivityConstant, KappaSharesWeighPointsByVotes) {
  mumodel::Kappa k;
  k.n_units = 3;
  k.points = mumodel::MatX3::Zero(3, 3);
  // Point 0: 10 votes, all unit 1; point 1: 30 votes, half unit 2, half unit 3; point 2: empty.
  k.offsets = {0, 1, 3, 3};
  k.unit = {0, 1, 2};
  k.fraction = {1.0, 0.5, 0.5};
  k.count = {10, 30, 0};
  const auto w = kappa_volume_shares(k);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_DOUBLE_EQ(w[0], 10.0);
  EXPECT_DOUBLE_EQ(w[1], 15.0);
  EXPECT_DOUBLE_EQ(w[2], 15.0);

  mumodel::Activity a;
  a.time = {0.0, 0.1};
  a.alpha = mumodel::MatXd(2, 3);
  a.alpha << 0.0, 0.0, 0.0, 1.0, 0.5, 0.2;
  const auto c = constant_activity(a, w, "kappa");
  EXPECT_EQ(c.kind, "constant");
  EXPECT_DOUBLE_EQ(c.alpha(0, 0), 0.0);
  EXPECT_NEAR(c.alpha(1, 0), 0.25 * 1.0 + 0.375 * 0.5 + 0.375 * 0.2, 1e-15);
  EXPECT_NEAR(c.unit_weights[0] + c.unit_weights[1] + c.unit_weights[2], 1.0, 1e-15);
  EXPECT_THROW(constant_activity(a, {1.0, 2.0}, "kappa"), mumodel::InputError);
  EXPECT_THROW(constant_activity(a, {0.0, 0.0, 0.0}, "kappa"), mumodel::InputError);
}

TEST(ActivityConstant, TetanicFollowsTheDriveAndIsOneAtItsPeak) {
  mumodel::Activity a;
  a.time = {0.0, 0.05, 0.1, 0.2, 0.3, 0.35};
  a.alpha = mumodel::MatXd::Zero(6, 2);  // the units' own activity does not matter
  // Ramp to 0.4 over 0.1 s, hold to 0.25 s, ramp down to 0 at 0.35 s (hand-computed values below).
  a.drive_time = {0.0, 0.1, 0.25, 0.35};
  a.drive_value = {0.0, 0.4, 0.4, 0.0};
  const auto c = tetanic_activity(a, "activity.h5");
  EXPECT_EQ(c.kind, "constant");
  ASSERT_EQ(c.alpha.rows(), 6);
  ASSERT_EQ(c.alpha.cols(), 1);
  const double want[] = {0.0, 0.5, 1.0, 1.0, 0.5, 0.0};
  for (int t = 0; t < 6; ++t) EXPECT_NEAR(c.alpha(t, 0), want[t], 1e-14) << "t = " << a.time[t];

  mumodel::Activity flat = a;
  flat.drive_value = {0.0, 0.0, 0.0, 0.0};
  EXPECT_THROW(tetanic_activity(flat, "activity.h5"), mumodel::InputError);
  mumodel::Activity none = a;
  none.drive_time.clear();
  none.drive_value.clear();
  EXPECT_THROW(tetanic_activity(none, "activity.h5"), mumodel::InputError);
}
