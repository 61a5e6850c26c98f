// [injury] through `blunt run`: a rubber bar pulled at its end at a known speed reaches the
// strain threshold at a known time, and the outcome lands in report.json, injury.csv and the
// summary line. Bad [injury] input is refused with exit 2 before anything is written.
#include "../support/pulled_bar_case.hpp"
#include "../support/scratch_folder.hpp"
#include "app/commands/cli.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

namespace blunt {
namespace {

namespace fs = std::filesystem;

// The pulled bar of tests/support/pulled_bar_case.hpp with a free tab part beside it.
std::string pulled_bar(const std::string& injury) {
  return testing::pulled_rubber_bar(R"([run]
end_time = "18 ms"
frame_interval = "0.1 ms"
history_interval = "0.1 ms"
)",
                                    "[8, 4, 4]", R"(
[[part]]
name = "tab"
material = "rubber"
block = { origin = ["30 mm", 0, 0], size = ["5 mm", "5 mm", "5 mm"], divisions = [1, 1, 1] }
)" + injury);
}

struct BarRun {
  int code;
  std::string out, err;
  fs::path dir;
};

// Runs the case text in `folder` (the caller's, removed when the test is done) into folder/out.
BarRun run_text(const std::string& text, const testing::ScratchFolder& folder) {
  const fs::path& base = folder.path;
  std::ofstream(base / "case.toml") << text;
  std::ostringstream out, err;
  const int code = run_cli(
      {"blunt", "run", (base / "case.toml").string(), "-o", (base / "out").string()}, out, err);
  return {code, out.str(), err.str(), base};
}

TEST(InjuryRun, PulledBarReachesTheThresholdWhenItsStretchSaysSo) {
  const testing::ScratchFolder folder("injury_pulled");
  const BarRun r =
      run_text(pulled_bar("[injury]\norgan = \"bar\"\nfracture_parts = [\"tab\"]\n"), folder);
  ASSERT_EQ(r.code, exit_code::ok) << r.err;
  std::ifstream file(r.dir / "out" / "report.json");
  const nlohmann::json injury = nlohmann::json::parse(file)["injury"];
  // End displacement v (t - rise/2): ln(1 + u / L) = 0.3 at t = L (e^0.3 - 1) / v + rise / 2.
  const double expected = 0.020 * (std::exp(0.3) - 1) / 0.5 + 1.3e-3;
  ASSERT_TRUE(injury["organ"]["injured"].get<bool>());
  EXPECT_NEAR(injury["organ"]["injury_time_s"].get<double>(), expected, 0.05 * expected);
  EXPECT_EQ(injury["organ"]["strain_measure"], "log");
  EXPECT_GE(injury["organ"]["strain_at_injury"].get<double>(), 0.3);
  // Nearly all of the uniformly stretched bar is over the threshold by the end.
  EXPECT_GT(injury["organ"]["peak_injured_fraction"].get<double>(), 0.9);
  EXPECT_TRUE(injury["fractures"].empty());
  EXPECT_NE(r.out.find("injury: bar injured at"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("; no fracture"), std::string::npos) << r.out;
  // injury.csv: a header and one row per frame (0 .. 18 ms every 0.1 ms).
  std::ifstream csv(r.dir / "out" / "injury.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);)
    ++lines;
  EXPECT_EQ(lines, 1 + 181);
}

TEST(InjuryRun, AnUnknownOrganOrAPatternMatchingNothingIsRefusedBeforeAnythingIsWritten) {
  for (const auto& [injury, message] : std::vector<std::pair<std::string, std::string>>{
           {"[injury]\norgan = \"baar\"\n", "did you mean 'bar'"},
           {"[injury]\norgan = \"bar\"\nfracture_parts = [\"rib_*\"]\n", "matches 'rib_*'"},
           {"[injury]\norgan = \"bar\"\nstrain_threshold = 1.5\n", "strain_threshold"},
           {"[injury]\norgan = \"bar\"\nstrain_measure = \"almansi\"\n", "strain_measure"},
           {"[injury]\norgan = \"bar\"\nthreshold = 0.3\n", "threshold"}}) {
    const testing::ScratchFolder folder("injury_bad");
    const BarRun r = run_text(pulled_bar(injury), folder);
    EXPECT_EQ(r.code, exit_code::input) << injury;
    EXPECT_NE(r.err.find(message), std::string::npos) << injury << " gave: " << r.err;
    EXPECT_NE(r.err.find("case.toml"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(r.dir / "out")) << injury;
  }
}

} // namespace
} // namespace blunt
