// The calibration loop's statistics (calibrate/): exact permutation p-values of known cases
// (a perfectly monotone relation of n = 9 has p = 1/9! one-sided), uniform p-values under a
// null relation, R^2 of a hand-computed line, and the ranking of covariates by what they explain.
#include "calibrate/covariate_ranking.hpp"
#include "calibrate/permutation_test.hpp"
#include "calibrate/power_law.hpp"
#include "calibrate/statistics.hpp"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>

namespace blunt::calibrate {
namespace {

// A fixed linear congruential sequence in [0, 1) for test data (Knuth's MMIX constants).
class TestSequence {
public:
  double next() {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state_ >> 11) * 0x1.0p-53;
  }

private:
  std::uint64_t state_ = 12345;
};

TEST(CalibrateStatistics, LineFitMatchesTheHandComputedExample) {
  // x = 1..4, y = 2, 4, 5, 4: Sxy = 3.5, Sxx = 5, Syy = 4.75, so slope 0.7, intercept 2,
  // R^2 = Sxy^2 / (Sxx Syy) = 12.25 / 23.75.
  const std::vector<double> x{1, 2, 3, 4}, y{2, 4, 5, 4};
  const LineFit f = fit_line(x, y);
  EXPECT_NEAR(f.slope, 0.7, 1e-14);
  EXPECT_NEAR(f.intercept, 2.0, 1e-14);
  EXPECT_NEAR(f.r2, 12.25 / 23.75, 1e-14);
  EXPECT_NEAR(pearson(x, y) * pearson(x, y), f.r2, 1e-14);
}

TEST(CalibrateStatistics, TiesShareTheirAverageRank) {
  const std::vector<double> r = ranks(std::vector<double>{30, 10, 20, 20});
  EXPECT_EQ(r, (std::vector<double>{4, 1, 2.5, 2.5}));
  // A monotone but non-linear relation has Spearman's rho 1 and Pearson's r below 1.
  const std::vector<double> x{1, 2, 3, 4, 5}, y{1, 8, 27, 64, 125};
  EXPECT_DOUBLE_EQ(spearman(x, y), 1.0);
  EXPECT_LT(pearson(x, y), 0.99);
}

TEST(CalibrateStatistics, ErrorSummaryOfSignedErrors) {
  const ErrorSummary s = summarize_errors(std::vector<double>{0.1, -0.3, 0.2});
  EXPECT_EQ(s.count, 3);
  EXPECT_NEAR(s.mean_signed, 0.0, 1e-15);
  EXPECT_NEAR(s.mean_absolute, 0.2, 1e-15);
  EXPECT_NEAR(s.rms, std::sqrt(0.14 / 3), 1e-15);
}

TEST(CalibratePermutation, MonotoneRelationOfNineCasesHasExactPOfOneOverNineFactorial) {
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9}, y{2, 3, 5, 7, 11, 13, 17, 19, 23};
  const double nine_factorial = 362880;
  EXPECT_DOUBLE_EQ(correlation_p_value(x, y, Correlation::spearman, Alternative::greater),
                   1 / nine_factorial);
  // Two-sided: the reversed order is as extreme.
  EXPECT_DOUBLE_EQ(correlation_p_value(x, y, Correlation::spearman, Alternative::two_sided),
                   2 / nine_factorial);
}

TEST(CalibratePermutation, MonteCarloPValueOfAMonotoneRelationIsItsFloor) {
  // n = 12 is beyond the exact limit: N = 20000 random permutations, none as extreme, so
  // p = 1 / (N + 1); a fixed seed gives the same p on every run.
  std::vector<double> x, y;
  for (int i = 0; i < 12; ++i) {
    x.push_back(i);
    y.push_back(std::exp(0.3 * i));
  }
  const double p = correlation_p_value(x, y, Correlation::spearman, Alternative::greater);
  EXPECT_DOUBLE_EQ(p, 1.0 / 20001);
  EXPECT_DOUBLE_EQ(p, correlation_p_value(x, y, Correlation::spearman, Alternative::greater));
}

TEST(CalibratePermutation, NullRelationGivesUniformPValues) {
  // 400 samples of n = 7 independent x and y: under H0 P(p <= a) = a (up to the discreteness
  // of 5040 permutations); binomial standard error at a = 0.05 is 0.011, at 0.5 it is 0.025.
  TestSequence s;
  int below_005 = 0, below_05 = 0;
  const int samples = 400;
  for (int k = 0; k < samples; ++k) {
    std::vector<double> x(7), y(7);
    for (int i = 0; i < 7; ++i) {
      x[i] = s.next();
      y[i] = s.next();
    }
    const double p = correlation_p_value(x, y, Correlation::pearson, Alternative::two_sided);
    below_005 += p <= 0.05;
    below_05 += p <= 0.5;
  }
  EXPECT_NEAR(below_005 / double(samples), 0.05, 0.035);
  EXPECT_NEAR(below_05 / double(samples), 0.5, 0.08);
}

TEST(CalibratePermutation, SignFlipOfAllPositiveDifferencesIsOneOverTwoToTheN) {
  const std::vector<double> d{0.1, 0.3, 0.2, 0.5, 0.05, 0.2, 0.4, 0.1, 0.3, 0.2};
  EXPECT_DOUBLE_EQ(sign_flip_p_value(d, Alternative::greater), 1.0 / 1024);
  EXPECT_DOUBLE_EQ(sign_flip_p_value(d, Alternative::two_sided), 2.0 / 1024);
  // Differences symmetric about zero: half of the sign vectors give a mean >= 0.
  const std::vector<double> symmetric{0.1, -0.1, 0.2, -0.2};
  EXPECT_GE(sign_flip_p_value(symmetric, Alternative::greater), 0.5);
}

TEST(CalibrateCovariates, TheCovariateTheResidualFollowsRanksFirstAndIsSignificant) {
  TestSequence s;
  Covariate speed{"speed", "m/s", {}}, mass{"mass", "kg", {}};
  std::vector<double> residual;
  for (int i = 0; i < 10; ++i) {
    speed.values.push_back(1 + 0.5 * i);
    mass.values.push_back(s.next());
    residual.push_back(0.2 * speed.values.back() - 0.5 + 0.01 * (s.next() - 0.5));
  }
  const std::vector<CovariateEffect> ranked = rank_covariates(residual, {mass, speed});
  ASSERT_EQ(ranked.size(), 2u);
  EXPECT_EQ(ranked[0].name, "speed");
  EXPECT_GT(ranked[0].r2, 0.99);
  EXPECT_NEAR(ranked[0].slope, 0.2, 0.01);
  EXPECT_LT(ranked[0].p_value, 1e-3);
  EXPECT_EQ(ranked[1].name, "mass");
  EXPECT_GT(ranked[1].p_value, 0.05);
}

} // namespace
TEST(CalibratePowerLaw, AnExactLawIsRecoveredWithNoError) {
  std::vector<double> y;
  std::vector<std::vector<double>> x;
  for (int i = 0; i < 6; ++i) {
    const double e = 1.5 + i, m = 40.0 + 7 * ((i * 5) % 6); // not proportional to e
    x.push_back({e, m});
    y.push_back(3 * std::sqrt(e) / m);
  }
  const PowerLaw law = fit_power_law(y, x);
  ASSERT_TRUE(law.valid);
  EXPECT_NEAR(law.exponents[0], 0.5, 1e-12);
  EXPECT_NEAR(law.exponents[1], -1, 1e-12);
  EXPECT_NEAR(law.log_prefactor, std::log(3.0), 1e-11);
  EXPECT_LT(law.standard_errors[0], 1e-10);
  EXPECT_NEAR(law.r2, 1, 1e-12);
}

// One covariate, log x = 0..3 and log y = 0, 1, 1, 3, by hand: slope 4.5 / 5 = 0.9, residuals
// 0.1, 0.2, -0.7, 0.4 (SS 0.70 on 2 degrees of freedom), standard error sqrt(0.35 / 5), R^2 =
// 1 - 0.70 / 4.75.
TEST(CalibratePowerLaw, StandardErrorAndR2OfAHandComputedLine) {
  std::vector<double> y, lx = {0, 1, 2, 3}, ly = {0, 1, 1, 3};
  std::vector<std::vector<double>> x;
  for (size_t i = 0; i < 4; ++i) {
    x.push_back({std::exp(lx[i])});
    y.push_back(std::exp(ly[i]));
  }
  const PowerLaw law = fit_power_law(y, x);
  ASSERT_TRUE(law.valid);
  EXPECT_NEAR(law.exponents[0], 0.9, 1e-12);
  EXPECT_NEAR(law.log_prefactor, -0.1, 1e-12);
  EXPECT_NEAR(law.standard_errors[0], std::sqrt(0.07), 1e-12);
  EXPECT_NEAR(law.r2, 1 - 0.70 / 4.75, 1e-12);
}

TEST(CalibratePowerLaw, ANonPositiveValueOrACovariateWithoutSpreadIsNoFit) {
  EXPECT_FALSE(fit_power_law({1, 2, 0, 4}, {{1}, {2}, {3}, {4}}).valid);
  EXPECT_FALSE(fit_power_law({1, 2, 3, 4}, {{2}, {2}, {2}, {2}}).valid);
  EXPECT_FALSE(fit_power_law({1, 2}, {{1}, {2}}).valid); // no degree of freedom left
}

} // namespace blunt::calibrate
