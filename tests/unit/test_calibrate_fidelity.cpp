// The correction from the designed runs' resolution to the set's (calibrate/
// fidelity_correction.hpp): exact where the coarse model errs by one factor everywhere, a shift
// where a ratio means nothing, the identity when it is switched off; and what it changes in a
// fit: the parameter that matches a measurement on the corrected coarse surrogate is the fine
// model's, where the uncorrected one is not.
#include "calibrate/fidelity_correction.hpp"
#include "calibrate/parameter_space.hpp"
#include "calibrate/surrogate.hpp"

#include <gtest/gtest.h>

namespace blunt::calibrate {
namespace {

// A fine model's response over a parameter in unit coordinates, and a coarse one that is 25 %
// stiffer everywhere (a coarse tetrahedral mesh locks by about one factor).
double fine(double u) {
  return 100 * (1 + 2 * u + u * u);
}
double coarse(double u) {
  return 1.25 * fine(u);
}

// The u in [0, 1] where the surrogate meets `target` (bisection; the response rises).
double matching(const Surrogate& s, double target) {
  double lo = 0, hi = 1;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (s(std::vector<double>{mid}) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(CalibrateFidelity, ARatioAtTheBaselineMakesAUniformlyStifferCoarseModelExact) {
  const double baseline = 0.1; // the start value, where both resolutions are run
  const FidelityCorrection c =
      fidelity_correction(CorrectionKind::ratio, fine(baseline), coarse(baseline));
  EXPECT_NEAR(c.scale, 0.8, 1e-14);
  EXPECT_EQ(c.shift, 0);
  const auto points = grid_design(1, 5);
  std::vector<double> corrected, raw;
  for (const auto& u : points) {
    corrected.push_back(c(coarse(u[0])));
    raw.push_back(coarse(u[0]));
    EXPECT_NEAR(corrected.back(), fine(u[0]), 1e-10 * fine(u[0]));
  }
  // A measurement made by the fine model at u = 0.6 is matched at 0.6 by the corrected coarse
  // surrogate, and far from it by the uncorrected one.
  const double measured = fine(0.6);
  EXPECT_NEAR(matching(Surrogate(SurrogateKind::quadratic, points, corrected), measured), 0.6,
              1e-9);
  EXPECT_LT(matching(Surrogate(SurrogateKind::quadratic, points, raw), measured), 0.45);
}

TEST(CalibrateFidelity, AShiftWhereARatioMeansNothingAndTheIdentityWhenSwitchedOff) {
  const FidelityCorrection across = fidelity_correction(CorrectionKind::ratio, 2.0, -1.0);
  EXPECT_EQ(across.scale, 1);
  EXPECT_EQ(across.shift, 3.0);
  EXPECT_EQ(across(-1.0), 2.0);
  const FidelityCorrection from_zero = fidelity_correction(CorrectionKind::ratio, 0.5, 0.0);
  EXPECT_EQ(from_zero(0.0), 0.5);
  EXPECT_EQ(from_zero(1.0), 1.5);
  const FidelityCorrection negative = fidelity_correction(CorrectionKind::ratio, -3.0, -2.0);
  EXPECT_EQ(negative.scale, 1.5);
  EXPECT_EQ(negative(-4.0), -6.0);
  const FidelityCorrection off = fidelity_correction(CorrectionKind::none, 2.0, 1.0);
  EXPECT_EQ(off(7.0), 7.0);
  EXPECT_EQ(correction_name(CorrectionKind::ratio), "ratio");
  EXPECT_EQ(correction_name(CorrectionKind::none), "none");
}

} // namespace
} // namespace blunt::calibrate
