// `blunt verify`: prints every verification case against its closed form and exits 0 when all
// agree; an unknown case name is an input error (exit 2) that lists the cases.
#include "app/commands/cli.hpp"
#include "app/studies/verification_cases.hpp"

#include <gtest/gtest.h>
#include <sstream>

namespace blunt {
namespace {

TEST(VerifyCommand, PrintsEveryCaseAgainstItsClosedFormAndExitsZero) {
  std::ostringstream out, err;
  ASSERT_EQ(run_cli({"blunt", "verify"}, out, err), exit_code::ok) << err.str() << out.str();
  for (const VerificationCase& c : verification_cases())
    EXPECT_NE(out.str().find("ok   " + std::string(c.name)), std::string::npos) << c.name;
  EXPECT_NE(out.str().find("closed form"), std::string::npos);
  const std::string last = std::to_string(verification_cases().size()) + " of " +
                           std::to_string(verification_cases().size()) + " verification cases";
  EXPECT_NE(out.str().find(last), std::string::npos) << out.str();
}

TEST(VerifyCommand, RunsTheNamedCasesOnlyAndRefusesAnUnknownName) {
  std::ostringstream out, err;
  ASSERT_EQ(run_cli({"blunt", "verify", "bar_wave_speed"}, out, err), exit_code::ok);
  EXPECT_NE(out.str().find("bar_wave_speed"), std::string::npos);
  EXPECT_EQ(out.str().find("patch_static"), std::string::npos);
  EXPECT_NE(out.str().find("1 of 1 verification cases"), std::string::npos);

  std::ostringstream out2, err2;
  EXPECT_EQ(run_cli({"blunt", "verify", "no_such_case"}, out2, err2), exit_code::input);
  EXPECT_NE(err2.str().find("no verification case 'no_such_case'"), std::string::npos);
  EXPECT_NE(err2.str().find("bar_wave_speed"), std::string::npos) << "the fix lists the cases";
}

} // namespace
} // namespace blunt
