// `blunt sweep` and `--set`: a sweep over two keys of a small case runs every combination,
// records a deliberately broken one as failed while the others finish, tabulates the injury
// outcomes, and resumes without rerunning finished cases. Overrides change exactly the key named.
#include "../support/pulled_bar_case.hpp"
#include "../support/scratch_folder.hpp"
#include "app/case/case_file.hpp"
#include "app/commands/cli.hpp"
#include "model/core/error.hpp"
#include "tests/support/lock_file.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

// The pulled bar (tests/support/pulled_bar_case.hpp), coarser, with the bar as the organ.
const std::string bar_case = testing::pulled_rubber_bar(R"([run]
end_time = "17 ms"
frame_interval = "0.5 ms"
history_interval = "0.5 ms"
)",
                                                        "[4, 2, 2]", R"(
[injury]
organ = "bar"
)");

int sweep(const testing::ScratchFolder& f, const std::string& file, std::string* out_text = nullptr,
          std::string* err_text = nullptr) {
  std::ostringstream out, err;
  // --blunt: the cases must run in the blunt executable, never in this test binary (which would
  // run the whole suite again in every case).
  const int code = run_cli({"blunt", "sweep", (f.path / file).string(), "-o",
                            (f.path / "out").string(), "-j", "2", "--blunt", BLUNT_EXECUTABLE},
                           out, err);
  if (out_text) *out_text = out.str();
  if (err_text) *err_text = err.str();
  return code;
}

// Two end times x two pull velocities; pushing at 1000 m/s crushes the bar (an unstable stop).
const std::string two_axes = R"(title = "bar sweep"
case = "bar.toml"
[[axis]]
key = "run.end_time"
values = ["8 ms", "17 ms"]
[[axis]]
key = "prescribed_velocity[pulled].velocity"
values = [["0.5 m/s", 0, 0], ["-1000 m/s", 0, 0]]
)";

TEST(Sweep, RunsEveryCombinationRecordsTheBrokenOnesAndResumes) {
  const testing::ScratchFolder f("sweep_grid");
  f.write("bar.toml", bar_case);
  f.write("sweep.toml", two_axes);
  std::string out, err;
  EXPECT_EQ(sweep(f, "sweep.toml", &out, &err), exit_code::unstable) << out << err;

  std::ifstream json_file(f.path / "out" / "sweep.json");
  const nlohmann::json s = nlohmann::json::parse(json_file);
  ASSERT_EQ(s["cases"].size(), 4u);
  // Last axis fastest: (8 ms, pull), (8 ms, push), (17 ms, pull), (17 ms, push).
  EXPECT_EQ(s["cases"][0]["status"], "done");
  EXPECT_TRUE(s["cases"][1]["status"].get<std::string>().starts_with("stopped")) << s.dump(1);
  EXPECT_EQ(s["cases"][2]["status"], "done");
  EXPECT_TRUE(s["cases"][3]["status"].get<std::string>().starts_with("stopped"));
  // The pulled bar is not yet injured at 8 ms, and is by 17 ms (at about 15.3 ms).
  EXPECT_NE(s["cases"][0]["injury_summary"].get<std::string>().find("not injured"),
            std::string::npos);
  EXPECT_NE(s["cases"][2]["injury_summary"].get<std::string>().find("bar injured at 15."),
            std::string::npos)
      << s["cases"][2]["injury_summary"];
  std::ifstream md(f.path / "out" / "sweep.md");
  std::stringstream table;
  table << md.rdbuf();
  EXPECT_NE(table.str().find("| 17 ms | [ '0.5 m/s', 0, 0 ] | - | 15."), std::string::npos)
      << table.str();
  EXPECT_TRUE(fs::exists(f.path / "out" / "sweep.csv"));

  // Resume: nothing finished runs again (the stopped cases stopped for good: they are finished).
  const auto stamp = fs::last_write_time(f.path / "out" / "cases" /
                                         s["cases"][2]["id"].get<std::string>() / "report.json");
  EXPECT_EQ(sweep(f, "sweep.toml", &out), exit_code::unstable);
  EXPECT_NE(out.find("4 finished before, 0 to run"), std::string::npos) << out;
  EXPECT_EQ(fs::last_write_time(f.path / "out" / "cases" / s["cases"][2]["id"].get<std::string>() /
                                "report.json"),
            stamp);

  // A finished case whose histories.csv was cut short since (a full disk, a hand edit) fails its
  // checksum in report.json and runs again; the others stay finished.
  const fs::path damaged =
      f.path / "out" / "cases" / s["cases"][0]["id"].get<std::string>() / "histories.csv";
  fs::resize_file(damaged, fs::file_size(damaged) / 2);
  EXPECT_EQ(sweep(f, "sweep.toml", &out, &err), exit_code::unstable);
  EXPECT_NE(out.find("3 finished before, 1 to run"), std::string::npos) << out;
  EXPECT_NE(err.find("histories.csv does not match its checksum in report.json"), std::string::npos)
      << err;
}

TEST(Sweep, EachCaseRunsWithItsOwnValue) {
  const testing::ScratchFolder f("sweep_speed");
  f.write("bar.toml", bar_case);
  f.write("sweep.toml", R"(case = "bar.toml"
[[axis]]
key = "prescribed_velocity[pulled].velocity"
values = [["0.2 m/s", 0, 0], ["0.5 m/s", 0, 0], ["0.8 m/s", 0, 0]]
)");
  std::string out;
  ASSERT_EQ(sweep(f, "sweep.toml", &out), exit_code::ok) << out;
  std::ifstream json_file(f.path / "out" / "sweep.json");
  const nlohmann::json s = nlohmann::json::parse(json_file);
  // 0.2 m/s reaches ln(stretch) 0.3 only after 36 ms: not injured in 17 ms; 0.5 and 0.8 are.
  EXPECT_NE(s["cases"][0]["injury_summary"].get<std::string>().find("not injured"),
            std::string::npos);
  EXPECT_NE(s["cases"][1]["injury_summary"].get<std::string>().find("injured at"),
            std::string::npos);
}

TEST(Sweep, AnAxisNamingNoCaseParameterIsRefusedBeforeAnythingIsWritten) {
  const testing::ScratchFolder f("sweep_bad");
  f.write("bar.toml", bar_case);
  for (const auto& [axis, message] : std::vector<std::pair<std::string, std::string>>{
           {"key = \"run.end_tme\"\nvalues = [\"1 ms\"]", "names no case parameter"},
           {"key = \"material[rubber].Ee\"\nvalues = [1]", "names no case parameter"},
           {"key = \"run.end_time\"\nvalues = [\"-1 ms\"]", "end_time"},
           {"key = \"run.end_time\"\nvalues = []", "no values"},
           {"key = \"run.end_time\"\nvalues = [\"1 ms\", \"2 ms\", \"1 ms\"]", "given twice"}}) {
    f.write("sweep.toml", "case = \"bar.toml\"\n[[axis]]\n" + axis + "\n");
    std::string out, err;
    EXPECT_EQ(sweep(f, "sweep.toml", &out, &err), exit_code::input) << axis;
    EXPECT_NE(err.find(message), std::string::npos) << axis << " gave " << err;
    EXPECT_NE(err.find("sweep.toml"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(f.path / "out")) << axis;
  }
}

// A second sweep into a folder that a live sweep holds is refused before it runs a case (the two
// would run the same cases into the same case folders); a stale lock is taken over.
TEST(Sweep, ASecondSweepIntoAFolderInUseIsRefused) {
  const testing::ScratchFolder f("sweep_locked");
  f.write("bar.toml", bar_case);
  f.write("sweep.toml", R"(case = "bar.toml"
[[axis]]
key = "prescribed_velocity[pulled].velocity"
values = [["0.5 m/s", 0, 0]]
)");
  const fs::path lock = f.path / "out.lock";
  testing::write_lock_file(lock, ::getpid()); // alive: this test
  std::string out, err;
  EXPECT_EQ(sweep(f, "sweep.toml", &out, &err), exit_code::input) << out << err;
  EXPECT_NE(err.find("another blunt run (process " + std::to_string(::getpid()) + ")"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(f.path / "out"));
  testing::write_lock_file(lock, 0); // no owner: stale
  EXPECT_EQ(sweep(f, "sweep.toml", &out, &err), exit_code::ok) << out << err;
  EXPECT_FALSE(fs::exists(lock));
}

TEST(CaseOverride, ChangesExactlyTheNamedKeyOfTheNamedEntry) {
  const Case plain = parse_case_text(bar_case, "bar.toml");
  const Case set = parse_case_text(bar_case, "bar.toml",
                                   {{"material[rubber].E", "\"2 MPa\""},
                                    {"run.end_time", "3 ms"}, // bare text is a string
                                    {"prescribed_velocity[1].rise_time", "\"1 ms\""}});
  EXPECT_DOUBLE_EQ(set.run.end_time, 3e-3);
  EXPECT_DOUBLE_EQ(set.materials[0].params.at("E"), 2e6);
  EXPECT_DOUBLE_EQ(set.prescribed_velocities[0].rise_time, 1e-3);
  EXPECT_DOUBLE_EQ(plain.materials[0].params.at("E"), 1e6);
  EXPECT_NE(set.text, plain.text); // the case hash sees the overrides
  EXPECT_EQ(set.overrides.size(), 3u);
  EXPECT_THROW(parse_case_text(bar_case, "bar.toml", {{"material[steel].E", "1"}}), InputError);
  EXPECT_THROW(parse_case_text(bar_case, "bar.toml", {{"title.x", "1"}}), InputError);
}

// Each case keeps of its frames what its [run] frames asks, and the sweep's table says so.
TEST(Sweep, TheTableSaysWhatEachCaseKeptOfItsFrames) {
  const testing::ScratchFolder f("sweep_frames");
  f.write("bar.toml", bar_case);
  f.write("sweep.toml", R"(title = "bar frames"
case = "bar.toml"
[[axis]]
key = "run.frames"
values = ["all", "injury", "none"]
)");
  std::string out, err;
  ASSERT_EQ(sweep(f, "sweep.toml", &out, &err), exit_code::ok) << out << err;
  std::ifstream md(f.path / "out" / "sweep.md");
  std::stringstream table;
  table << md.rdbuf();
  // 17 ms at 0.5 ms: 35 frames; "injury" keeps the first, the last and those of its answer.
  EXPECT_NE(table.str().find("| all 35 |"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find(" of 35 |"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("| none |"), std::string::npos) << table.str();
}

} // namespace
} // namespace blunt
