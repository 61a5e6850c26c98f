// The calibration loop's fitting (calibrate/): the work bound of a measured impact (Sparks HL1),
// a quadratic surrogate that reproduces a quadratic, bounded minimisation with NLopt, leave-one-
// out cross-validation that recovers a known parameter, and the effect-selection tests.
#include "calibrate/bounded_minimise.hpp"
#include "calibrate/cross_validation.hpp"
#include "calibrate/effect_selection.hpp"
#include "calibrate/near_replicates.hpp"
#include "calibrate/parameter_space.hpp"
#include "calibrate/surrogate.hpp"
#include "calibrate/work_bound.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace blunt::calibrate {
namespace {

TEST(CalibrateWorkBound, SparksHL1CarriesMoreEnergyThanItsForceAndStrainCouldAbsorb) {
  // 23.4 kg at 4.3 m/s: 216.3 J; 2580 N x 39 % x 146 mm: 146.9 J.
  const WorkBoundCheck c = check_work_bound({23.4, 4.3, 2580, 0.39, 0.146});
  EXPECT_NEAR(c.energy, 0.5 * 23.4 * 4.3 * 4.3, 1e-9);
  EXPECT_NEAR(c.energy, 216.3, 0.1);
  EXPECT_NEAR(c.work_bound, 146.9, 0.1);
  EXPECT_FALSE(c.consistent);
  EXPECT_NEAR(c.energy_not_absorbed, c.energy - c.work_bound, 1e-9);
  // Either a 215 mm liver or a 3.8 kN force would have absorbed it.
  EXPECT_NEAR(c.height_needed * 2580 * 0.39, c.energy, 1e-9);
  EXPECT_NEAR(c.force_needed * 0.39 * 0.146, c.energy, 1e-9);
  EXPECT_NE(c.reason.find("216 J"), std::string::npos) << c.reason;
  // HL13 (1147 g, 5.2 m/s, 18302 N at 36.6 %) passes with a 110 mm liver: 316 J < 737 J.
  EXPECT_TRUE(check_work_bound({23.4, 5.2, 18302, 0.366, 0.110}).consistent);
}

TEST(CalibrateSurrogate, QuadraticIsReproducedAndAnInteractionCubicShowsItsHeldOutError) {
  const auto points = grid_design(2, 3);
  ASSERT_EQ(points.size(), 9u);
  std::vector<double> quadratic, cubic, interaction;
  for (const auto& u : points) {
    quadratic.push_back(1 + 2 * u[0] - u[1] + 3 * u[0] * u[1] + 0.5 * u[1] * u[1]);
    cubic.push_back(u[0] * u[0] * u[0]);
    interaction.push_back(u[0] * u[0] * u[1]);
  }
  const QuadraticSurrogate s(points, quadratic);
  const std::vector<double> probe{0.3, 0.7};
  EXPECT_NEAR(s(probe), 1 + 0.6 - 0.7 + 3 * 0.21 + 0.5 * 0.49, 1e-12);
  EXPECT_LT(*largest_error(quadratic_held_out_errors(points, quadratic)), 1e-12);
  // u0^2 u1 is outside the quadratic's span on any 8 of the 9 points: the check sees it.
  EXPECT_GT(*largest_error(quadratic_held_out_errors(points, interaction)), 0.05);
  // A limit of a 3-level grid, stated rather than hidden: a cubic in one parameter keeps its
  // three levels when any one point is left out, and three levels fix a quadratic, so the
  // check cannot see that curvature (5 levels, the default for one parameter, can).
  EXPECT_LT(*largest_error(quadratic_held_out_errors(points, cubic)), 1e-12);
  std::vector<double> cubic5;
  const auto line = grid_design(1, 5);
  for (const auto& u : line)
    cubic5.push_back(u[0] * u[0] * u[0]);
  EXPECT_GT(*largest_error(quadratic_held_out_errors(line, cubic5)), 0.01);
  EXPECT_FALSE(largest_error(quadratic_held_out_errors(grid_design(1, 3), {1, 2, 3})).has_value());
}

TEST(CalibrateParameters, LogScaleMapsTheUnitIntervalOntoDecades) {
  const Parameter g{"G", "kPa", 0.1, 100, 1, true, 0};
  EXPECT_NEAR(value_at(g, 0), 0.1, 1e-15);
  EXPECT_NEAR(value_at(g, 1.0 / 3), 1, 1e-12);
  EXPECT_NEAR(unit_coordinate(g, 10), 2.0 / 3, 1e-12);
  const Parameter h{"h", "mm", 100, 200, 150, false, 150};
  EXPECT_NEAR(unit_coordinate(h, value_at(h, 0.25)), 0.25, 1e-15);
}

TEST(CalibrateMinimise, FindsAnInteriorMinimumAndStopsAtABound) {
  const Objective bowl = [](std::span<const double> u) {
    return (u[0] - 0.3) * (u[0] - 0.3) + 2 * (u[1] - 0.8) * (u[1] - 0.8);
  };
  const Minimum m = minimise_in_unit_box(bowl, {{0.5, 0.5}});
  EXPECT_NEAR(m.u[0], 0.3, 1e-4);
  EXPECT_NEAR(m.u[1], 0.8, 1e-4);
  const Objective outside = [](std::span<const double> u) { return (u[0] - 1.7) * (u[0] - 1.7); };
  const Minimum b = minimise_in_unit_box(outside, {{0.2}});
  EXPECT_NEAR(b.u[0], 1.0, 1e-6);
}

TEST(CalibrateCrossValidation, RecoversAKnownParameterAndPredictsLeftOutCases) {
  // Case c has a response u * x_c + x_c^2 / 10; the "measurements" are made with u = 0.62.
  FitProblem p;
  p.parameters = 1;
  const std::vector<double> x{1, 2, 3, 4, 5, 6};
  for (const double xc : x)
    p.measured.push_back({0.62 * xc + xc * xc / 10});
  p.predict = [&](size_t c, size_t, std::span<const double> u) {
    return u[0] * x[c] + x[c] * x[c] / 10;
  };
  p.starts = {{0.5}};
  const CrossValidation cv = leave_one_out(p);
  EXPECT_NEAR(cv.all.u[0], 0.62, 1e-4);
  for (const auto& e : cv.held_out)
    EXPECT_NEAR(e[0], 0, 1e-4);
  EXPECT_LT(cv.jackknife_se_u[0], 1e-4);
  // The jackknife standard error of the mean of 1..5 is the standard error sqrt(var / n).
  EXPECT_NEAR(jackknife_standard_error({2.75, 2.5, 2.25, 2.0, 1.75}), std::sqrt(2.5 / 5), 1e-12);
}

// The no-model reference: measured 1, 2, 4 are predicted by the geometric mean of the other
// two, sqrt(8), sqrt(4) and sqrt(2); a target with a negative value uses the arithmetic mean.
TEST(CalibrateCrossValidation, NoModelReferencePredictsEachCaseByTheOthersMean) {
  const auto e = held_out_mean_errors({{1, -1}, {2, 1}, {4, 3}});
  ASSERT_EQ(e.size(), 3u);
  EXPECT_NEAR(e[0][0], std::sqrt(8.0) - 1, 1e-14);
  EXPECT_NEAR(e[1][0], 0, 1e-14);
  EXPECT_NEAR(e[2][0], (std::sqrt(2.0) - 4) / 4, 1e-14);
  EXPECT_NEAR(e[0][1], (2 - -1) / -1.0, 1e-14); // (1 + 3) / 2 against -1
  EXPECT_NEAR(e[1][1], (1 - 1) / 1.0, 1e-14);   // (-1 + 3) / 2 against 1
  EXPECT_NEAR(e[2][1], (0 - 3) / 3.0, 1e-14);   // (-1 + 1) / 2 against 3
}

TEST(CalibrateNearReplicates, ScatterOfAPairIsTheLeastErrorOfOnePredictionForBoth) {
  // Umale kidneys 8 and 9 (seed 000 Table 2): 62 and 65 g, both at 1.54 m/s, 1348 and 875 N.
  // Kidney 7 (82 g) is not within 5 %; kidney 6 (64 g, 1.87 m/s) is 1.5 % off in mass but
  // 17.6 % in speed.
  const std::vector<std::vector<double>> inputs = {{82, 1.54}, {62, 1.54}, {65, 1.54}, {64, 1.87}};
  const std::vector<std::vector<double>> measured = {{1402}, {1348}, {875}, {1692}};
  const ReplicateFloor r = near_replicate_floor(inputs, measured, 0.05);
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_EQ(r.pairs[0].first, 1u);
  EXPECT_EQ(r.pairs[0].second, 2u);
  EXPECT_NEAR(r.pairs[0].input_difference, 3.0 / 65, 1e-15);
  EXPECT_NEAR(r.pairs[0].floor[0], (1348.0 - 875) / 1348, 1e-15);
  EXPECT_NEAR(r.mean_absolute[0], (1348.0 - 875) / 1348 / 4, 1e-15);
  // The floor is the minimum over every single prediction F of the two relative errors.
  double least = 1e300;
  for (double F = 0; F <= 3000; F += 0.5)
    least = std::min(least, std::abs(F - 1348) / 1348 + std::abs(F - 875) / 875);
  EXPECT_NEAR(least, r.pairs[0].floor[0], 1e-12);
}

TEST(CalibrateNearReplicates, PairsAreDisjointClosestFirstAndSignsAreAllowed) {
  // A-B 1 % apart, B-C 2 %, A-C 3 %: A-B is taken and C, whose only partners are used, is left.
  const std::vector<std::vector<double>> inputs = {{100}, {101}, {103}};
  const std::vector<std::vector<double>> measured = {{-2, 10}, {1, 10}, {5, 1}};
  const ReplicateFloor r = near_replicate_floor(inputs, measured, 0.05);
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_EQ(r.pairs[0].first, 0u);
  EXPECT_EQ(r.pairs[0].second, 1u);
  EXPECT_NEAR(r.pairs[0].floor[0], 3.0 / 2, 1e-15); // F = 1: |1 - -2| / 2 + 0
  EXPECT_NEAR(r.pairs[0].floor[1], 0, 1e-15);       // equal measurements: no floor
  EXPECT_TRUE(near_replicate_floor(inputs, measured, 0.005).pairs.empty());
}

TEST(CalibrateSelection, ImprovementOnEveryCaseIsSignificantAndABiasIsFound) {
  std::vector<std::vector<double>> before, after, biased;
  for (int i = 0; i < 8; ++i) {
    before.push_back({0.3 + 0.02 * i, -0.2});
    after.push_back({0.01 * ((i % 2) ? 1 : -1), 0.02 * ((i % 3) ? 1 : -1)});
    biased.push_back({0.1 + 0.01 * i, 0.0});
  }
  const ImprovementTest t = test_improvement(before, after);
  EXPECT_TRUE(t.significant);
  EXPECT_DOUBLE_EQ(t.p_value, 1.0 / 256);
  EXPECT_FALSE(test_improvement(after, before).significant);
  EXPECT_FALSE(test_bias(after).biased);
  const BiasTest b = test_bias(biased);
  EXPECT_TRUE(b.biased);
  EXPECT_DOUBLE_EQ(b.p_value[0], 2.0 / 256);
}

} // namespace
} // namespace blunt::calibrate
