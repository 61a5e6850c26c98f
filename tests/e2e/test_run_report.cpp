// The `run` object of report.json accounts for the run's wall time phase by phase.
#include "app/commands/cli.hpp"
#include "tests/support/scratch_folder.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace blunt {
namespace {

namespace fs = std::filesystem;

TEST(RunReport, PhaseSecondsArePresentNonNegativeAndWithinTheWallTime) {
  const testing::ScratchFolder scratch("run_report");
  const fs::path dir = scratch.path / "out"; // not there yet: the run makes it
  std::ostringstream out, err;
  const int code =
      run_cli({"blunt", "run", std::string(BLUNT_SOURCE_DIR) + "/cases/examples/steel_bar.toml",
               "-o", dir.string(), "-q"},
              out, err);
  ASSERT_EQ(code, exit_code::ok) << err.str();
  std::ifstream file(dir / "report.json");
  const nlohmann::json run = nlohmann::json::parse(file)["run"];
  const nlohmann::json& phases = run["phase_seconds"];
  double sum = 0;
  for (const char* name :
       {"elements", "contact_search", "contact_forces", "gather_update", "outputs"}) {
    ASSERT_TRUE(phases.contains(name)) << name;
    EXPECT_GE(phases[name].get<double>(), 0) << name;
    sum += phases[name].get<double>();
  }
  EXPECT_EQ(phases.size(), 5u);
  EXPECT_GT(phases["elements"].get<double>(), 0);
  EXPECT_LE(sum, run["wall_seconds"].get<double>());
}

// The blunt executable waits passively at OpenMP barriers unless the user chose a policy or a
// spin count (app/commands/main.cpp): the run's report says which policy it saw.
std::string wait_policy_of_a_run(const std::vector<std::pair<const char*, const char*>>& env) {
  const testing::ScratchFolder scratch("wait_policy");
  const fs::path dir = scratch.path / "out"; // not there yet: the run makes it
  std::string command = "env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT";
  for (const auto& [name, value] : env)
    command += std::string(" ") + name + "=" + value;
  command += std::string(" ") + BLUNT_EXECUTABLE + " run " + BLUNT_SOURCE_DIR +
             "/cases/examples/steel_bar.toml -o " + dir.string() + " -q > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0) return "run failed";
  std::ifstream file(dir / "report.json");
  const std::string policy = nlohmann::json::parse(file)["run"]["wait_policy"];
  return policy;
}

TEST(RunReport, ThreadsWaitPassivelyUnlessTheUserChoseOtherwise) {
  EXPECT_EQ(wait_policy_of_a_run({}), "passive");
  EXPECT_EQ(wait_policy_of_a_run({{"OMP_WAIT_POLICY", "active"}}), "active");
  EXPECT_NE(wait_policy_of_a_run({{"GOMP_SPINCOUNT", "1000"}}), "passive");
}

} // namespace
} // namespace blunt
