// ISO/TS 18571 curve ratings (calibrate/curve_rating.hpp) on closed forms: a curve against
// itself rates 1 everywhere; a delayed copy gives the phase score ((eps_P N - n) / (eps_P N)) of
// its delay and nothing else; a curve scaled by s whose warping cannot help (two levels +-A)
// gives the magnitude score 1 - |s - 1| / eps_M, the slope score 1 - |s - 1| / eps_S and the
// corridor score ((b0 - |s - 1|) / (b0 - a0))^2; a curve beyond the outer corridor scores 0 there;
// the smoothed derivative follows the standard's shrinking windows; and the resampling, mean and
// corridor helpers the validation reports use.
#include "calibrate/curve.hpp"
#include "calibrate/curve_corridor.hpp"
#include "calibrate/curve_rating.hpp"
#include "calibrate/dynamic_time_warping.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace blunt::calibrate {
namespace {

// A smooth force pulse (sin^2 from 20 to 60 ms) sampled at 10 kHz over 100 ms: 1001 samples.
std::vector<double> pulse() {
  std::vector<double> y(1001);
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double t = static_cast<double>(i) * 1e-4;
    const double s = std::sin(std::numbers::pi * (t - 0.02) / 0.04);
    y[i] = t > 0.02 && t < 0.06 ? 2000 * s * s : 0;
  }
  return y;
}

// Two levels +-A switching at irregular samples (not periodic, so that only the zero shift
// correlates fully).
std::vector<double> two_levels(double a) {
  std::vector<double> y;
  const int lengths[] = {37, 61, 23, 89, 50, 71, 29, 97, 43, 113, 31, 67};
  double level = a;
  for (const int n : lengths) {
    y.insert(y.end(), static_cast<std::size_t>(n), level);
    level = -level;
  }
  return y;
}

std::vector<double> delayed(const std::vector<double>& y, int n) { // y(t - n samples), 0 before
  std::vector<double> out(y.size(), 0.0);
  for (std::size_t i = 0; i < y.size(); ++i) {
    const long from = static_cast<long>(i) - n;
    if (from >= 0 && from < static_cast<long>(y.size())) out[i] = y[static_cast<std::size_t>(from)];
  }
  return out;
}

TEST(CurveRating, ACurveAgainstItselfRatesOneInEverySubRating) {
  const std::vector<double> t = pulse();
  const IsoRating r = iso18571_rating(t, t);
  EXPECT_EQ(r.shift, 0);
  EXPECT_DOUBLE_EQ(r.corridor, 1);
  EXPECT_DOUBLE_EQ(r.phase, 1);
  EXPECT_DOUBLE_EQ(r.magnitude, 1);
  EXPECT_DOUBLE_EQ(r.slope, 1);
  EXPECT_NEAR(r.overall, 1, 1e-15);
  EXPECT_STREQ(iso18571_grade(r.overall), "excellent");
}

TEST(CurveRating, AKnownDelayGivesThePhaseScoreOfItsShiftAndNothingElse) {
  const std::vector<double> t = pulse();
  const double allowed = 0.2 * 1001; // eps_P N samples
  for (const int delay : {50, -50, 120}) {
    const IsoRating r = iso18571_rating(t, delayed(t, delay));
    EXPECT_EQ(r.shift, delay);
    // One sample more or less would move the score by 1 / 200.2 = 0.005.
    EXPECT_NEAR(r.phase, (allowed - std::abs(delay)) / allowed, 1e-12) << delay;
    // After the shift the overlapping parts are the same samples.
    EXPECT_NEAR(r.magnitude, 1, 1e-12);
    EXPECT_NEAR(r.slope, 1, 1e-12);
    EXPECT_NEAR(r.correlation, 1, 1e-12);
  }
  // The shift is searched up to 20 % of the interval (200 samples): a delay of 250 is found at
  // the edge, where the phase scores (200.2 - 200) / 200.2.
  const IsoRating beyond = iso18571_rating(t, delayed(t, 250));
  EXPECT_EQ(beyond.shift, 200);
  EXPECT_NEAR(beyond.phase, 0.2 / allowed, 1e-12);
}

TEST(CurveRating, AKnownScaleGivesTheMagnitudeSlopeAndCorridorScoresOfTheDefinitions) {
  const double a = 1500, s = 1.2;
  const std::vector<double> t = two_levels(a), c = two_levels(s * a);
  const IsoRating r = iso18571_rating(t, c);
  EXPECT_EQ(r.shift, 0);
  EXPECT_DOUBLE_EQ(r.phase, 1);
  // Every point is |s - 1| A = 0.2 A off: between the corridors at 0.05 A and 0.5 A.
  EXPECT_NEAR(r.corridor, std::pow((0.5 - 0.2) / (0.5 - 0.05), 2), 1e-12); // 4/9
  // Warping cannot help (each sample's best match is its own time), so E = |s - 1| = 0.2.
  EXPECT_NEAR(r.magnitude_error, 0.2, 1e-12);
  EXPECT_NEAR(r.magnitude, 1 - 0.2 / 0.5, 1e-12);
  // The derivative scales with the curve: E_S = 0.2, score 1 - 0.2 / 2.
  EXPECT_NEAR(r.slope_error, 0.2, 1e-12);
  EXPECT_NEAR(r.slope, 0.9, 1e-12);
  EXPECT_NEAR(r.overall, 0.4 * 4.0 / 9 + 0.2 * 1 + 0.2 * 0.6 + 0.2 * 0.9, 1e-12);
  EXPECT_STREQ(iso18571_grade(r.overall), "fair");
  // 3 % off is inside the inner corridor (5 %): the corridor scores 1.
  EXPECT_DOUBLE_EQ(corridor_score(t, two_levels(1.03 * a)), 1);
}

TEST(CurveRating, ACurveFarOutsideTheOuterCorridorScoresZeroThere) {
  const std::vector<double> t = pulse();
  std::vector<double> c = t;
  for (double& v : c)
    v += 0.6 * 2000; // 60 % of max|T|, beyond b0 = 50 %
  EXPECT_EQ(corridor_score(t, c), 0);
  EXPECT_EQ(iso18571_rating(t, c).corridor, 0);
}

TEST(CurveRating, AKnownSlopeErrorGivesTheSlopeScorePredicted) {
  // Ramps k i and (k + c) i: the derivatives are k and k + c exactly (central differences of a
  // line, and the moving average keeps a constant), so E_S = c / k.
  std::vector<double> t(500), c(500);
  for (std::size_t i = 0; i < t.size(); ++i)
    t[i] = 4.0 * static_cast<double>(i), c[i] = 5.0 * static_cast<double>(i);
  EXPECT_NEAR(slope_error(t, c), 0.25, 1e-12);
  // The slope score of that error: 1 - 0.25 / eps_S.
  const IsoRating r = iso18571_rating(t, c);
  EXPECT_NEAR(r.slope_error, 0.25, 1e-12);
  EXPECT_NEAR(r.slope, 1 - 0.25 / 2, 1e-12);
}

TEST(CurveRating, TheDerivativeIsSmoothedOverNineSamplesWithShorterWindowsAtTheEnds) {
  // y = i^2: central differences 2 i inside, y1 - y0 = 1 at the start. Averages over 1, 3, 5, 7
  // samples at indices 0..3, then 9: index 1 sees (1 + 2 + 4) / 3, index 5 and on exactly 2 i.
  std::vector<double> y(40);
  for (std::size_t i = 0; i < y.size(); ++i)
    y[i] = static_cast<double>(i * i);
  const std::vector<double> d = smoothed_derivative(y);
  EXPECT_DOUBLE_EQ(d[0], 1);
  EXPECT_DOUBLE_EQ(d[1], 7.0 / 3);
  EXPECT_DOUBLE_EQ(d[2], 21.0 / 5);
  EXPECT_DOUBLE_EQ(d[3], 43.0 / 7);
  EXPECT_DOUBLE_EQ(d[4], 73.0 / 9);
  for (std::size_t i = 5; i + 5 < y.size(); ++i)
    EXPECT_DOUBLE_EQ(d[i], 2.0 * static_cast<double>(i)) << i;
}

TEST(CurveRating, WarpingRemovesALocalDelayFromTheMagnitudeError) {
  // A delay of 3 samples, inside the 10 % band: the warped signals match exactly, although the
  // unwarped ones differ by several per cent.
  const std::vector<double> t = pulse(), c = delayed(t, 3);
  double unwarped = 0, size = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    unwarped += std::abs(c[i] - t[i]), size += std::abs(t[i]);
  EXPECT_GT(unwarped / size, 0.02);
  EXPECT_LT(magnitude_error(t, c), 1e-12);
  const auto path = warping_path(t, c);
  EXPECT_EQ(path.front(), (std::pair<std::size_t, std::size_t>{0, 0}));
  EXPECT_EQ(path.back(), (std::pair<std::size_t, std::size_t>{1000, 1000}));
}

TEST(CurveRating, TheOverallRatingWeighsTheScoresAsTheStandardSays) {
  EXPECT_DOUBLE_EQ(overall_rating(1, 0, 0, 0), 0.4);
  EXPECT_DOUBLE_EQ(overall_rating(0, 1, 0, 0), 0.2);
  EXPECT_DOUBLE_EQ(overall_rating(0, 0, 1, 0), 0.2);
  EXPECT_DOUBLE_EQ(overall_rating(0, 0, 0, 1), 0.2);
  EXPECT_NEAR(overall_rating(1, 1, 1, 1), 1, 1e-15);
  EXPECT_NEAR(overall_rating(0.5, 0.25, 0.75, 1), 0.2 + 0.05 + 0.15 + 0.2, 1e-15);
  EXPECT_STREQ(iso18571_grade(0.95), "excellent");
  EXPECT_STREQ(iso18571_grade(0.94), "good");
  EXPECT_STREQ(iso18571_grade(0.81), "good");
  EXPECT_STREQ(iso18571_grade(0.80), "fair");
  EXPECT_STREQ(iso18571_grade(0.59), "fair");
  EXPECT_STREQ(iso18571_grade(0.58), "poor");
}

TEST(CurveRating, CurvesAreResampledOntoTheUniformGridBeforeTheyAreRated) {
  // The same polyline given with its corners only and with many points rates 1.
  const Curve coarse{{0, 0.01, 0.03, 0.05}, {0, 1000, 400, 0}};
  Curve fine;
  for (int i = 0; i <= 137; ++i) {
    const double x = 0.05 * i / 137.0;
    for (const double corner : {0.01, 0.03}) // keep the corners, so that it is the same polyline
      if (corner < x && (fine.x.empty() || corner > fine.x.back())) fine.x.push_back(corner);
    fine.x.push_back(x);
  }
  for (const double x : fine.x)
    fine.y.push_back(interpolate(coarse, x));
  const IsoRating r = rate_curves(coarse, fine);
  EXPECT_EQ(r.samples, 501); // 0 to 50 ms at 0.1 ms
  EXPECT_NEAR(r.overall, 1, 1e-9);
  EXPECT_NEAR(interpolate(coarse, 0.005), 500, 1e-9);
  EXPECT_TRUE(std::isnan(interpolate(coarse, 0.06)));
  RatingGrid g;
  g.start = 0.01;
  g.end = 0.02;
  g.step = 1e-3;
  EXPECT_EQ(rating_grid(coarse, fine, g).size(), 11u);
}

TEST(CurveRating, TheMeanOfRunsIsTakenOverTheRangeTheyShare) {
  const std::vector<Curve> runs{{{0, 2}, {0, 2}}, {{1, 3}, {3, 9}}}; // y = x, y = 3 x
  const Curve m = mean_curve(runs, 0.25);
  ASSERT_EQ(m.x.size(), 5u); // 1 to 2
  for (std::size_t i = 0; i < m.x.size(); ++i)
    EXPECT_NEAR(m.y[i], 2 * m.x[i], 1e-12);
  const Curve back = loading_branch({{0, 1, 2, 1.5, 0.5}, {0, 5, 7, 3, 0}});
  EXPECT_EQ(back.x, (std::vector<double>{0, 1, 2}));
}

TEST(CurveCorridor, AClosedOutlineSplitsIntoItsBoundsAndTheShareInsideFollows) {
  // Viano 1989's low-speed thorax force-time corridor (ms, kN), as the catalogue draws it.
  const Curve outline{{0, 10, 30, 60, 60, 35, 20, 0}, {0, 3.2, 3.2, 1, 0, 1.5, 1.5, 0}};
  const Corridor c = corridor_from_outline(outline);
  EXPECT_NEAR(interpolate(c.upper, 20), 3.2, 1e-12);
  EXPECT_NEAR(interpolate(c.lower, 20), 1.5, 1e-12);
  EXPECT_NEAR(interpolate(c.lower, 47.5), 0.75, 1e-12);
  // A flat 2 kN lies inside from 6.25 ms (upper rising) to 30 + 30 * 1.2 / 2.2 ms (upper falling).
  const Curve flat{{0, 60}, {2, 2}};
  const std::vector<double> grid = uniform_grid(0, 60, 0.01);
  EXPECT_NEAR(share_inside(c, flat, grid), (30 + 36 / 2.2 - 6.25) / 60, 1e-3);
  // Two bounds in either order give the same corridor.
  const Corridor b = corridor_from_bounds({{0, 7, 8}, {0, 1.5, 1.5}}, {{0, 5, 10}, {0, 3.2, 3.2}});
  EXPECT_NEAR(interpolate(b.upper, 5), 3.2, 1e-12);
  EXPECT_EQ(corridor_range(b).end, 8);
}

} // namespace
} // namespace blunt::calibrate
