// The piecewise-linear surrogate (calibrate/grid_interpolant.hpp) and the choice between it and
// the quadratic (calibrate/surrogate.hpp): it reproduces any multilinear function, follows a
// kink that the quadratic overshoots, and its held-out check is that of a grid twice as coarse.
#include "calibrate/grid_interpolant.hpp"
#include "calibrate/parameter_space.hpp"
#include "calibrate/surrogate.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace blunt::calibrate {
namespace {

// A stop reached below u = 0.3 and not above: the response rises, then stays flat (the shape
// of a plate's force against the compression at which it is stopped).
double kinked(double u) {
  return std::min(u, 0.3) / 0.3;
}

TEST(CalibrateGridSurrogate, ReproducesAMultilinearFunctionAndClampsOutsideTheGrid) {
  const auto points = grid_design(2, 3);
  std::vector<double> bilinear;
  for (const auto& u : points)
    bilinear.push_back(1 + 2 * u[0] - u[1] + 3 * u[0] * u[1]);
  const GridInterpolant g(points, bilinear);
  for (const std::vector<double>& probe : {std::vector<double>{0.3, 0.7}, {0.9, 0.1}, {0.5, 0.5}})
    EXPECT_NEAR(g(probe), 1 + 2 * probe[0] - probe[1] + 3 * probe[0] * probe[1], 1e-12);
  EXPECT_NEAR(g(std::vector<double>{1.5, -1}), g(std::vector<double>{1, 0}), 1e-15);
  for (const std::optional<double>& e : grid_held_out_errors(points, bilinear))
    if (e) {
      EXPECT_LT(*e, 1e-12); // linear along every axis: nothing to see
    }
  // The first coordinate varies slowest, as in grid_design: the value at (1, 0) is row 6.
  EXPECT_NEAR(g(std::vector<double>{1, 0}), bilinear[6], 1e-15);
}

TEST(CalibrateGridSurrogate, FollowsAKinkThatTheQuadraticOvershoots) {
  const auto line = grid_design(1, 5);
  std::vector<double> v;
  for (const auto& u : line)
    v.push_back(kinked(u[0])); // 0, 5/6, 1, 1, 1
  const GridInterpolant linear(line, v);
  const QuadraticSurrogate quadratic(line, v);
  double worst_linear = 0, worst_quadratic = 0, highest_quadratic = 0, previous = -1;
  for (int i = 0; i <= 200; ++i) {
    const std::vector<double> u{i / 200.0};
    const double f = linear(u);
    EXPECT_GE(f, previous - 1e-15) << "u " << u[0]; // monotone, as the response
    EXPECT_LE(f, 1 + 1e-15) << "u " << u[0];        // never above the plateau
    previous = f;
    worst_linear = std::max(worst_linear, std::abs(f - kinked(u[0])));
    worst_quadratic = std::max(worst_quadratic, std::abs(quadratic(u) - kinked(u[0])));
    highest_quadratic = std::max(highest_quadratic, quadratic(u));
  }
  // The interpolant cuts the corner inside the cell [0.25, 0.5]: at u = 0.3 it gives
  // 5/6 + (1/6)(0.05/0.25) = 0.8667 for 1.
  EXPECT_NEAR(worst_linear, 1 - (5.0 / 6 + 1.0 / 6 * 0.2), 1e-9);
  EXPECT_GT(worst_quadratic, 1.5 * worst_linear);
  EXPECT_GT(highest_quadratic, 1.1); // over 10 % above a plateau that the runs all sit on
  // The held-out check: each interior point against its neighbours' mean; the ends have one.
  const auto e = grid_held_out_errors(line, v);
  EXPECT_FALSE(e.front().has_value());
  EXPECT_FALSE(e.back().has_value());
  EXPECT_NEAR(*e[1], 1.0 / 3, 1e-12); // (0 + 1)/2 against 5/6
  EXPECT_NEAR(*e[2], 1.0 / 12, 1e-12);
  EXPECT_NEAR(*e[3], 0, 1e-12);
  // It is the error of a grid twice as coarse, so it reads worse than the interpolant's own
  // error, and worse here than the quadratic's at the same points (refitted on four): why the
  // kind is the user's choice, not made from these numbers.
  const auto q = held_out_errors(SurrogateKind::quadratic, line, v);
  EXPECT_LT(std::max({*q[1], *q[2], *q[3]}), *largest_error(e));
}

TEST(CalibrateGridSurrogate, RefusesPointsThatAreNotTheFullFactorialGrid) {
  auto points = grid_design(2, 3);
  std::swap(points[1], points[2]);
  EXPECT_THROW(GridInterpolant(points, std::vector<double>(9, 0.0)), std::invalid_argument);
  EXPECT_THROW(GridInterpolant(grid_design(2, 3), std::vector<double>(8, 0.0)),
               std::invalid_argument);
  const GridInterpolant constant({{}}, {4.5}); // no parameter: the single run's value
  EXPECT_EQ(constant(std::vector<double>{}), 4.5);
}

} // namespace
} // namespace blunt::calibrate
