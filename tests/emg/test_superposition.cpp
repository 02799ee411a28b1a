// SPDX-License-Identifier: GPL-3.0-or-later
// Linearity of the EMG: a unit's template is the sum of its fibres' templates (N copies of a
// fibre give N times one), differential channels are differences of monopolar ones, a unit that
// never discharges adds nothing, and each discharge adds its template at its sample.
#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "mumodel/emg/simulate.hpp"

using namespace mumodel;
using namespace mumodel::emg;

namespace {

json grid_electrodes(const std::string& derivation) {
  return json::array({{{"kind", "grid"},
                       {"name", "G"},
                       {"rows", 5},
                       {"columns", 3},
                       {"spacing", 5e-3},
                       {"centre", {0.02, 0.005, 0.01}},
                       {"derivation", derivation}}});
}

std::vector<Fibre> fibres_of(const std::vector<std::pair<double, double>>& yz, const std::vector<int>& unit) {
  const Scaffolds sc = emg_test::straight(yz, 0.0, 0.04, 0.018);
  std::vector<std::int32_t> u(unit.begin(), unit.end());
  return make_fibres(sc, u, 2.5e-4);
}

const IapParams kIap;
using emg_test::kLead;

}  // namespace

TEST(EmgSuperposition, UnitTemplateIsTheSumOfItsFibres) {
  const Montage m = emg_test::montage(grid_electrodes("monopolar"));
  const std::vector<std::pair<double, double>> yz = {{0.003, 0.006}, {0.005, 0.004}, {0.007, 0.008}};
  const auto all = fibres_of(yz, {0, 0, 0});
  const int n_tau = template_samples(all, kIap, 1e-6, 2048);
  const auto T = muap_templates(all, 1, m, kLead, kIap, 2048, n_tau);
  MatXd sum = MatXd::Zero(T[0].rows(), n_tau);
  for (const auto& p : yz) sum += muap_templates(fibres_of({p}, {0}), 1, m, kLead, kIap, 2048, n_tau)[0];
  EXPECT_GT(T[0].cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT((T[0] - sum).cwiseAbs().maxCoeff(), 1e-12 * T[0].cwiseAbs().maxCoeff());
}

TEST(EmgSuperposition, LinearInFibreCount) {
  const Montage m = emg_test::montage(grid_electrodes("monopolar"));
  const auto one = fibres_of({{0.004, 0.005}}, {0});
  const int n_tau = template_samples(one, kIap, 1e-6, 2048);
  const MatXd T1 = muap_templates(one, 1, m, kLead, kIap, 2048, n_tau)[0];
  for (int n : {2, 5}) {
    const auto many =
        fibres_of(std::vector<std::pair<double, double>>(n, {0.004, 0.005}), std::vector<int>(n, 0));
    const MatXd Tn = muap_templates(many, 1, m, kLead, kIap, 2048, n_tau)[0];
    EXPECT_LT((Tn - n * T1).cwiseAbs().maxCoeff(), 1e-12 * n * T1.cwiseAbs().maxCoeff()) << n;
  }
}

TEST(EmgSuperposition, DifferentialChannelsAreDifferencesOfMonopolarOnes) {
  const auto f = fibres_of({{0.004, 0.005}, {0.006, 0.007}}, {0, 0});
  const int n_tau = template_samples(f, kIap, 1e-6, 2048);
  const MatXd mono =
      muap_templates(f, 1, emg_test::montage(grid_electrodes("monopolar")), kLead, kIap, 2048, n_tau)[0];
  const MatXd sd = muap_templates(f, 1, emg_test::montage(grid_electrodes("single-differential")), kLead,
                                  kIap, 2048, n_tau)[0];
  const MatXd dd = muap_templates(f, 1, emg_test::montage(grid_electrodes("double-differential")), kLead,
                                  kIap, 2048, n_tau)[0];
  ASSERT_EQ(sd.rows(), 4 * 3);
  ASSERT_EQ(dd.rows(), 3 * 3);
  const double scale = mono.cwiseAbs().maxCoeff();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_LT((sd.row(r * 3 + c) - (mono.row((r + 1) * 3 + c) - mono.row(r * 3 + c))).cwiseAbs().maxCoeff(),
                1e-12 * scale);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_LT((dd.row(r * 3 + c) -
                 (mono.row((r + 2) * 3 + c) - 2 * mono.row((r + 1) * 3 + c) + mono.row(r * 3 + c)))
                    .cwiseAbs()
                    .maxCoeff(),
                1e-12 * scale);
}

TEST(EmgSuperposition, SilentUnitGivesZeroAndDischargesAddTemplates) {
  const Montage m = emg_test::montage(grid_electrodes("monopolar"));
  const auto f = fibres_of({{0.004, 0.005}, {0.006, 0.007}}, {0, 1});
  const double fs = 2048;
  const int n_tau = template_samples(f, kIap, 1e-6, fs);
  const auto T = muap_templates(f, 2, m, kLead, kIap, fs, n_tau);
  ASSERT_GT(T[1].cwiseAbs().maxCoeff(), 0.0);  // unit 2 has a MUAP, it just never fires
  const Activity silent = emg_test::activity_of({{0.01, 0.05}, {}}, 0.1);
  const Emg e = synthesise(T, silent, fs, 0.0, 1);
  const Activity alone = emg_test::activity_of({{0.01, 0.05}, {}}, 0.1);
  std::vector<MatXd> only_first = {T[0], MatXd::Zero(T[1].rows(), T[1].cols())};
  const Emg e1 = synthesise(only_first, alone, fs, 0.0, 1);
  EXPECT_EQ((e.signals - e1.signals).cwiseAbs().maxCoeff(), 0.0);
  // By hand: the two discharges start at samples round(0.01 fs) = 20 and round(0.05 fs) = 102.
  ASSERT_EQ(e.spike_samples, (std::vector<std::int64_t>{20, 102}));
  MatXd expect = MatXd::Zero(e.signals.rows(), e.signals.cols());
  for (Eigen::Index j0 : {20, 102})
    for (int j = 0; j < n_tau && j0 + j < expect.cols(); ++j) expect.col(j0 + j) += T[0].col(j);
  EXPECT_LT((e.signals - expect).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(e.signals.leftCols(20).cwiseAbs().maxCoeff(), 0.0);  // baseline zero before the first discharge
  // Nobody fires: the signals are exactly zero.
  const Emg none = synthesise(T, emg_test::activity_of({{}, {}}, 0.1), fs, 0.0, 1);
  EXPECT_EQ(none.signals.cwiseAbs().maxCoeff(), 0.0);
}

TEST(EmgSuperposition, NoiseIsSeededAndHasItsStandardDeviation) {
  const Montage m = emg_test::montage(grid_electrodes("monopolar"));
  const auto f = fibres_of({{0.004, 0.005}}, {0});
  const auto T = muap_templates(f, 1, m, kLead, kIap, 2048, template_samples(f, kIap, 1e-6, 2048));
  const Activity a = emg_test::activity_of({{}}, 1.0);
  const Emg e1 = synthesise(T, a, 2048, 1e-5, 7), e2 = synthesise(T, a, 2048, 1e-5, 7),
            e3 = synthesise(T, a, 2048, 1e-5, 8);
  EXPECT_EQ((e1.signals - e2.signals).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT((e1.signals - e3.signals).cwiseAbs().maxCoeff(), 0.0);
  const double n = static_cast<double>(e1.signals.size());
  const double mean = e1.signals.sum() / n;
  const double sd = std::sqrt((e1.signals.array() - mean).square().sum() / (n - 1));
  EXPECT_NEAR(sd, 1e-5, 4 * 1e-5 / std::sqrt(2 * n));
  EXPECT_NEAR(mean, 0.0, 4 * 1e-5 / std::sqrt(n));
}
