// What a run keeps of its frames: the compressed frames by default, without the stress tensor
// unless [run] frame_stress asks for it; none with [run] frames = "none", said in report.json
// and on stdout, and the figures (drawn from frames) left out with a warning.
#include "app/commands/cli.hpp"
#include "model/io/vtu_reader.hpp"
#include "tests/support/scratch_folder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace blunt {
namespace {

namespace fs = std::filesystem;

const std::string steel_bar = std::string(BLUNT_SOURCE_DIR) + "/cases/examples/steel_bar.toml";

int run_bar(const fs::path& dir, const std::vector<std::string>& sets, std::string& out_text,
            std::string& err_text) {
  std::vector<std::string> args{"blunt", "run", steel_bar, "-o", dir.string()};
  for (const std::string& s : sets)
    args.insert(args.end(), {"--set", s});
  std::ostringstream out, err;
  const int code = run_cli(args, out, err);
  out_text = out.str();
  err_text = err.str();
  return code;
}

TEST(RunFrames, TheStressTensorIsWrittenOnlyWhenAsked) {
  const testing::ScratchFolder scratch("run_frames_stress");
  std::string out, err;
  ASSERT_EQ(run_bar(scratch.path / "plain", {"run.frame_stress=false"}, out, err), exit_code::ok)
      << err;
  ASSERT_EQ(run_bar(scratch.path / "stress", {"run.frame_stress=true"}, out, err), exit_code::ok)
      << err;
  const VtuFrame plain = read_vtu((scratch.path / "plain/frames/frame_0001.vtu").string());
  const VtuFrame stress = read_vtu((scratch.path / "stress/frames/frame_0001.vtu").string());
  EXPECT_FALSE(plain.frame.element_tensors.count("cauchy_stress"));
  ASSERT_TRUE(stress.frame.element_tensors.count("cauchy_stress"));
  EXPECT_TRUE(plain.frame.element_fields.count("von_mises"));
  EXPECT_TRUE(plain.frame.element_fields.count("pressure"));
  EXPECT_EQ(plain.frame.positions, stress.frame.positions); // the same run, the same bits
  // The tensor's six values per element are most of a frame.
  EXPECT_LT(fs::file_size(scratch.path / "plain/frames/frame_0001.vtu"),
            fs::file_size(scratch.path / "stress/frames/frame_0001.vtu"));
}

TEST(RunFrames, NoneWritesNoFramesAndSaysSo) {
  const testing::ScratchFolder scratch("run_frames_none");
  const fs::path dir = scratch.path / "out";
  std::string out, err;
  ASSERT_EQ(run_bar(dir, {"run.frames=\"none\""}, out, err), exit_code::ok) << err;
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_FALSE(fs::exists(dir / "figures"));
  EXPECT_TRUE(fs::exists(dir / "histories.csv"));
  EXPECT_NE(out.find("no frames: [run] frames = \"none\""), std::string::npos) << out;
  std::ifstream file(dir / "report.json");
  const nlohmann::json report = nlohmann::json::parse(file);
  EXPECT_EQ(report["outputs"]["frame_count"], 0);
  EXPECT_EQ(report["input"]["run"]["frames"]["value"], "none");
  bool warned = false;
  for (const auto& w : report["run"]["warnings"])
    warned = warned || w.get<std::string>().find("no figures") != std::string::npos;
  EXPECT_TRUE(warned) << report["run"]["warnings"];
}

} // namespace
} // namespace blunt
