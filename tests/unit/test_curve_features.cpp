// The scalar features a curve gives a calibration (calibrate/curve_features.hpp), on closed
// forms: a parabola's vertex comes back exactly between grid samples; a half-sine pulse
// A sin(pi t / T) gives the peak A at T/2 and the impulse 2 A T / pi (to the trapezoid's
// O(step^2)); the interval is clipped to the curve, and an overlap under a step gives nothing.
#include "calibrate/curve_features.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace blunt::calibrate {
namespace {

Curve sampled(double (*f)(double), double start, double end, double step) {
  Curve c;
  c.x = uniform_grid(start, end, step);
  for (const double x : c.x)
    c.y.push_back(f(x));
  return c;
}

double parabola(double x) {
  return 10 - 4 * (x - 0.537) * (x - 0.537);
}

double half_sine(double t) { // A = 2 kN, T = 8 ms
  return t >= 0 && t <= 8e-3 ? 2000 * std::sin(std::numbers::pi * t / 8e-3) : 0;
}

TEST(CurveFeatures, TheParabolaThroughTheLargestSamplesFindsAVertexBetweenThem) {
  const Curve c = sampled(parabola, 0, 1, 0.01);
  // Rated on a coarser grid than the curve's, the vertex (0.537, 10) falls between samples.
  const std::optional<CurveFeatures> f = curve_features(c, 0, 1, 0.1);
  ASSERT_TRUE(f);
  // The resampled curve is the piecewise-linear one, so the vertex is exact to its error (the
  // parabola's curvature times 0.01^2 / 8 at most).
  EXPECT_NEAR(f->peak, 10, 1e-3);
  EXPECT_NEAR(f->x_of_peak, 0.537, 2e-3);
  // Without the refinement the grid would give 0.5 (9.994) or 0.6 (9.984).
  EXPECT_GT(std::abs(f->x_of_peak - 0.5), 0.03);
}

TEST(CurveFeatures, AHalfSinePulseGivesItsPeakTimeOfPeakAndImpulse) {
  const Curve c = sampled(half_sine, 0, 20e-3, 0.05e-3);
  const std::optional<CurveFeatures> f = curve_features(c, 0, 20e-3, 0.1e-3);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->peak, 2000, 0.1);
  EXPECT_NEAR(f->x_of_peak, 4e-3, 1e-6);
  // The trapezoid's error on a half sine of n = 80 steps is (pi / n)^2 / 12 = 1.3e-4 of it.
  const double impulse = 2 * 2000 * 8e-3 / std::numbers::pi; // 10.19 N s
  EXPECT_NEAR(f->area, impulse, 2e-4 * impulse);
}

TEST(CurveFeatures, TheIntervalIsClippedToTheCurveAndItsEndNeedNotFallOnTheGrid) {
  const Curve c = sampled(half_sine, 0, 8e-3, 0.05e-3);
  // Up to 2.03 ms (not on the 0.1 ms grid): A T / pi (1 - cos(pi t / T)), the partial last
  // segment included.
  const double t = 2.03e-3, expected = 2000 * 8e-3 / std::numbers::pi *
                                       (1 - std::cos(std::numbers::pi * t / 8e-3));
  const std::optional<CurveFeatures> part = curve_features(c, -5e-3, t, 0.1e-3);
  ASSERT_TRUE(part);
  EXPECT_NEAR(part->area, expected, 1e-3 * expected);
  // The peak of a rising part is at its end.
  EXPECT_NEAR(part->x_of_peak, t, 1e-9);
  // Beyond the curve: the interval ends where the curve does.
  const std::optional<CurveFeatures> all = curve_features(c, 0, 1, 0.1e-3);
  ASSERT_TRUE(all);
  EXPECT_NEAR(all->area, 2 * 2000 * 8e-3 / std::numbers::pi, 2e-3);
  // An overlap of less than a step gives nothing.
  EXPECT_FALSE(curve_features(c, 7.95e-3, 1, 0.1e-3));
  EXPECT_FALSE(curve_features(c, 1, 2, 0.1e-3));
}

} // namespace
} // namespace blunt::calibrate
