// The objective rating of ISO/TS 18571:2014 ("Road vehicles - Objective rating metric for
// non-ambiguous signals"): how well a simulated signal C follows a reference T (the test mean),
// as R = 0.4 Z + 0.2 E_P + 0.2 E_M + 0.2 E_S (clause 6.1), each score in [0, 1]:
// - corridor Z (clause 6.2): inner and outer corridors of half-widths a0 and b0 times max|T|
//   around T; a point scores 1 inside the inner, 0 outside the outer and
//   ((b0 max|T| - |C - T|) / ((b0 - a0) max|T|))^kz between; Z is the mean over the points;
// - phase E_P (clause 6.3): the shift n of C against T (in samples) that maximises the Pearson
//   correlation of their overlapping parts, searched up to eps_P N (N the number of samples);
//   E_P = ((eps_P N - |n|) / (eps_P N))^kP, 0 beyond; of equally good shifts the smallest;
// - magnitude E_M (clause 6.3, EEARTH): the shifted signals warped onto each other
//   (dynamic_time_warping.hpp), E = sum|C_w - T_w| / sum|T_w|, E_M = ((eps_M - E) / eps_M)^kM;
// - slope E_S (clause 6.3, EEARTH): the derivatives of the shifted signals (central differences,
//   one-sided at the ends) smoothed by a centred moving average over 9 samples (fewer at the
//   ends: 1, 3, 5, 7), E = sum|C' - T'| / sum|T'|, E_S = ((eps_S - E) / eps_S)^kS.
// The grade (the standard's sliding scale): excellent R > 0.94, good > 0.80, fair > 0.58, poor.
//
// The standard itself is not free; the definitions here were checked against its published
// descriptions and two public implementations read for the purpose (OpenVT/TU Graz ISO18571 in
// Python, MIT, which reproduces the 42 Annex ratings; yeonsoo-p/ISO18571, a clean-room C++
// port validated against the same Annex), never copied.
#pragma once

#include "calibrate/curve.hpp"

#include <optional>
#include <span>
#include <string>

namespace blunt::calibrate {

struct IsoParameters {
  double a0 = 0.05, b0 = 0.5, kz = 2;            // corridor (clause 6.2)
  double max_shift = 0.2, kp = 1;                // phase: eps_P, the share of the interval
  double eps_m = 0.5, km = 1, dtw_window = 0.1;  // magnitude
  double eps_s = 2, ks = 1;                      // slope
  double wz = 0.4, wp = 0.2, wm = 0.2, ws = 0.2; // weights of R (clause 6.1)
};

struct IsoRating {
  double corridor = 0, phase = 0, magnitude = 0, slope = 0, overall = 0;
  int shift = 0;          // samples; > 0: the simulated signal lags the reference
  double correlation = 0; // Pearson's r at that shift
  double magnitude_error = 0, slope_error = 0; // E before the scores
  int samples = 0;                             // N
};

// The ISO rating of `comparison` against `reference`, both sampled on one uniform grid (same
// length, at least 2 samples; std::invalid_argument otherwise).
IsoRating iso18571_rating(std::span<const double> reference, std::span<const double> comparison,
                          const IsoParameters& p = {});

// The four scores on their own (for tests and for the report's explanations).
double corridor_score(std::span<const double> reference, std::span<const double> comparison,
                      const IsoParameters& p = {});
struct PhaseShift {
  int shift = 0;
  double correlation = 0;
};
PhaseShift phase_shift(std::span<const double> reference, std::span<const double> comparison,
                       const IsoParameters& p = {});
double magnitude_error(std::span<const double> reference, std::span<const double> comparison,
                       double dtw_window = 0.1);
// The standard's smoothed derivative (per sample: the grid step cancels in the error ratio).
std::vector<double> smoothed_derivative(std::span<const double> y);
double slope_error(std::span<const double> reference, std::span<const double> comparison);

// R from the four scores with the weights of `p`.
double overall_rating(double corridor, double phase, double magnitude, double slope,
                      const IsoParameters& p = {});

const char* iso18571_grade(double overall);

// Where and how finely two curves are compared: the evaluation interval [start, end] and the
// grid step. The standard samples both signals at 10 kHz (0.1 ms, clause 5) over an interval the
// user chooses; the default interval is where both curves are defined.
struct RatingGrid {
  std::optional<double> start, end;
  double step = 1e-4;
};

// Both curves resampled onto the grid (linear interpolation) and rated; the grid must lie where
// both are defined (std::invalid_argument otherwise).
IsoRating rate_curves(const Curve& reference, const Curve& comparison, const RatingGrid& grid = {},
                      const IsoParameters& p = {});

// The grid rate_curves() uses.
std::vector<double> rating_grid(const Curve& reference, const Curve& comparison,
                                const RatingGrid& grid);

} // namespace blunt::calibrate
