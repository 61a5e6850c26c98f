// The verification cases of `blunt verify` (app/studies/verification_cases.hpp), asserted: every
// compared quantity within its tolerance of the closed form. The dynamic patch test is among
// them: a distorted patch driven along a linear velocity field for 2000 steps must keep its
// interior on the field and its deformation uniform.
#include "app/studies/verification_cases.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

class VerificationCaseTest : public ::testing::TestWithParam<const VerificationCase*> {};

TEST_P(VerificationCaseTest, AgreesWithItsClosedForm) {
  const VerificationCase& c = *GetParam();
  const std::vector<VerificationCheck> checks = c.run();
  ASSERT_FALSE(checks.empty());
  for (const VerificationCheck& k : checks) {
    EXPECT_TRUE(k.passed()) << k.quantity << ": " << k.computed << " " << k.unit
                            << " against the closed form " << k.closed_form << " (error "
                            << k.error() << ", tolerance " << k.tolerance << ")";
    EXPECT_GT(k.scale, 0) << k.quantity;
  }
}

std::vector<const VerificationCase*> all_cases() {
  std::vector<const VerificationCase*> v;
  for (const VerificationCase& c : verification_cases())
    v.push_back(&c);
  return v;
}

INSTANTIATE_TEST_SUITE_P(Cases, VerificationCaseTest, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<const VerificationCase*>& info) {
                           return std::string(info.param->name);
                         });

// The checks themselves must be able to fail: a quantity off its closed form by more than the
// tolerance, or not finite, does not pass.
TEST(VerificationCheck, FailsOffItsClosedFormAndOnNaN) {
  const VerificationCheck near{"x", "m", 1.0 + 1e-10, 1.0, 1.0, 1e-9};
  const VerificationCheck off{"x", "m", 1.0 + 1e-8, 1.0, 1.0, 1e-9};
  const VerificationCheck nan{"x", "m", std::nan(""), 1.0, 1.0, 1e-9};
  EXPECT_TRUE(near.passed());
  EXPECT_FALSE(off.passed());
  EXPECT_FALSE(nan.passed());
}

} // namespace
} // namespace blunt
