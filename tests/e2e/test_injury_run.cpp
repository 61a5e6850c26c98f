// [injury] through `blunt run`: a rubber bar pulled at its end at a known speed reaches the
// strain threshold at a known time, and the outcome lands in report.json, injury.csv and the
// summary line. Bad [injury] input is refused with exit 2 before anything is written.
#include "../support/pulled_bar_case.hpp"
#include "../support/scratch_folder.hpp"
#include "app/commands/cli.hpp"
#include "model/io/vtu_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <set>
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

// [run] frames = "injury": the run writes all 181 frames, then keeps the first, the last and the
// two the injury criterion interpolated between; the injury answer is the one of the run that
// keeps them all, every kept frame is on disk and no other, and report.json says what was kept.
TEST(InjuryRun, InjuryFramesKeepTheFramesTheAnswerRestsOn) {
  const testing::ScratchFolder all_folder("injury_frames_all"), kept_folder("injury_frames_kept");
  const std::string injury = "[injury]\norgan = \"bar\"\n";
  std::string kept_case = pulled_bar(injury);
  kept_case.replace(kept_case.find("[run]\n"), 6, "[run]\nframes = \"injury\"\n");
  const BarRun all = run_text(pulled_bar(injury), all_folder);
  const BarRun kept = run_text(kept_case, kept_folder);
  ASSERT_EQ(all.code, exit_code::ok) << all.err;
  ASSERT_EQ(kept.code, exit_code::ok) << kept.err;
  auto report = [](const BarRun& r) {
    std::ifstream f(r.dir / "out" / "report.json");
    return nlohmann::json::parse(f);
  };
  const nlohmann::json a = report(all), k = report(kept);
  EXPECT_EQ(a["injury"], k["injury"]); // the criteria saw every frame either way
  const double injury_time = k["injury"]["organ"]["injury_time_s"].get<double>();
  ASSERT_GT(injury_time, 0);

  const std::vector<PvdEntry> every = read_pvd((all.dir / "out/frames/frames.pvd").string());
  const std::vector<PvdEntry> left = read_pvd((kept.dir / "out/frames/frames.pvd").string());
  ASSERT_EQ(every.size(), 181u);
  // The frames just before and at or after the injury time.
  size_t after = 0;
  while (after < every.size() && every[after].time < injury_time)
    ++after;
  ASSERT_TRUE(after > 0 && after < every.size());
  // Kept: those four, and the frames of the peaks (strain, element strain, pressure) where
  // they lie elsewhere, each with its reason.
  const std::set<double> must{every.front().time, every[after - 1].time, every[after].time,
                              every.back().time};
  std::set<double> times;
  for (const PvdEntry& e : left)
    times.insert(e.time);
  for (const double t : must)
    EXPECT_TRUE(times.count(t)) << t;
  EXPECT_LE(left.size(), must.size() + 3);
  for (const auto& f : k["outputs"]["frames_kept"]["frames"])
    if (!must.count(f["time_s"].get<double>())) {
      EXPECT_NE(f["why"][0].get<std::string>().find("peak"), std::string::npos) << f;
    }
  // On disk: the kept frames and the collection, nothing else.
  std::set<std::string> files;
  for (const auto& f : fs::directory_iterator(kept.dir / "out/frames"))
    files.insert(f.path().filename().string());
  std::set<std::string> listed{"frames.pvd"};
  for (const PvdEntry& e : left)
    listed.insert(e.file);
  EXPECT_EQ(files, listed);
  EXPECT_EQ(k["outputs"]["frame_count"], left.size());
  EXPECT_EQ(k["outputs"]["frames_kept"]["written"], 181);
  ASSERT_EQ(k["outputs"]["frames_kept"]["frames"].size(), left.size());
  bool injury_named = false;
  for (const auto& f : k["outputs"]["frames_kept"]["frames"])
    for (const auto& why : f["why"])
      injury_named |= why == "bar injured";
  EXPECT_TRUE(injury_named);
  EXPECT_EQ(k["input"]["run"]["frames"]["value"], "injury");
  EXPECT_NE(
      kept.out.find(std::to_string(left.size()) + " frames in frames/frames.pvd (kept of 181"),
      std::string::npos)
      << kept.out;
}

} // namespace
} // namespace blunt
