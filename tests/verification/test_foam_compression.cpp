// The shipped foam example (cases/examples/foam_compression.toml) against the closed form of
// uniaxial stress in a Blatz-Ko foam: with the top face pushed down to stretch l and the sides
// free, the lateral stretch is l^(-1/4) and the axial Cauchy stress mu (1 - l^(-5/2)), so the
// platen carries F = mu (1 - l^(-5/2)) A0 l^(-1/2) (Blatz & Ko 1962; the law's header). The
// platen moves slowly (0.1 m/s against a 5.5 m/s wave speed) and the base slides freely, so the
// stress is nearly uniform; the abrupt start rings through the cube (a period of about 4 side /
// c = 15 ms), 8 % about the closed form at l = 0.9, and the ringing decays: checked from l = 0.75
// within 2.5 %, and at half the height within 0.5 %.
#include "app/case/case_file.hpp"
#include "tests/support/model_cases.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

TEST(FoamCompression, PlatenForceFollowsTheUniaxialClosedFormToHalfTheHeight) {
  const Case c =
      read_case_file(std::string(BLUNT_SOURCE_DIR) + "/cases/examples/foam_compression.toml");
  const testing::RecordingObserver run = testing::run_to_end(c);
  const std::vector<real> t = run.series("time"), fz = run.series("platen.fz");
  const std::vector<real> energy_error = run.series("energy_error");
  constexpr real mu = 2e3, side = 0.02, speed = 0.1;
  int checked = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const real l = 1 - speed * t[i] / side;
    if (l > 0.75) continue; // the start still rings
    const real closed = mu * (1 - std::pow(l, -2.5)) * side * side / std::sqrt(l);
    EXPECT_NEAR(fz[i], closed, (l > 0.55 ? 0.025 : 0.005) * std::abs(closed)) << "at l = " << l;
    ++checked;
  }
  EXPECT_GT(checked, 50);
  EXPECT_LT(std::abs(1 - speed * t.back() / side - 0.5), 1e-9); // it reached half the height
  EXPECT_LT(std::abs(energy_error.back()), 1e-3);
}

} // namespace
} // namespace blunt
