// An input error names a huge pasted value by its start, end and length instead of echoing it
// whole; ordinary messages, paths and keys pass unchanged.
#include "model/core/error.hpp"

#include <gtest/gtest.h>
#include <string>

namespace blunt {
namespace {

TEST(InputErrorMessage, AHugeValueIsNamedNotEchoed) {
  const std::string huge = "a" + std::string(200000, 'x') + "z";
  const InputError e({"case.toml", 7, "material[1].law"}, "unknown material law '" + huge + "'",
                     "known laws: elastic");
  const std::string what = e.what();
  EXPECT_LT(what.size(), 400u) << what.size();
  EXPECT_NE(what.find("'axxxxx"), std::string::npos) << what;
  EXPECT_NE(what.find("(200004 characters)"), std::string::npos) << what; // with the quotes
  EXPECT_NE(what.find("xxz'"), std::string::npos) << what;
  EXPECT_NE(what.find("case.toml:7: key 'material[1].law'"), std::string::npos) << what;
  EXPECT_NE(what.find("\n  fix: known laws: elastic"), std::string::npos) << what;
  EXPECT_EQ(e.problem(), "unknown material law '" + huge + "'"); // the parts stay whole
}

TEST(InputErrorMessage, OrdinaryMessagesAreUnchanged) {
  const std::string path = "/root/.cache/blunt/torso-" + std::string(64, 'f') + "/torso.msh";
  const InputError e({path, 0, "torso"}, "the organ's mesh is missing", "run again");
  EXPECT_EQ(std::string(e.what()),
            path + ": key 'torso': the organ's mesh is missing\n  fix: run again");
}

} // namespace
} // namespace blunt
