// The `run` object of report.json accounts for the run's wall time phase by phase.
#include "app/cli.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

TEST(RunReport, PhaseSecondsArePresentNonNegativeAndWithinTheWallTime) {
  const fs::path dir =
      fs::temp_directory_path() / ("blunt_run_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::ostringstream out, err;
  const int code =
      run_cli({"blunt", "run", std::string(BLUNT_SOURCE_DIR) + "/cases/examples/steel_bar.toml",
               "-o", dir.string(), "-q"},
              out, err);
  ASSERT_EQ(code, exit_code::ok) << err.str();
  std::ifstream file(dir / "report.json");
  const nlohmann::json run = nlohmann::json::parse(file)["run"];
  fs::remove_all(dir);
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

} // namespace
} // namespace blunt
