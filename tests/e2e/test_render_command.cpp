// `blunt run` writes its figures and report.html; `blunt render RESULT` draws them again from
// the saved frames, at the strain the physics predicts; bad input exits 2 and leaves no image.
#include "app/commands/cli.hpp"
#include "render/colormap.hpp"
#include "render/png_file.hpp"
#include "render/video.hpp"
#include "tests/support/rendered_run.hpp"
#include "tests/support/run_executable.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <set>
#include <sstream>

namespace blunt {
namespace {

namespace fs = std::filesystem;

std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    names.insert(fs::relative(e.path(), dir).string());
  return names;
}

int render(const std::vector<std::string>& args, std::string& log) {
  std::vector<std::string> all{"blunt", "render"};
  all.insert(all.end(), args.begin(), args.end());
  std::ostringstream out, err;
  const int code = run_cli(all, out, err);
  log = out.str() + err.str();
  return code;
}

// The map value whose colour is nearest `c` (t in [0, 1] in steps of 1/1000).
double inverse_viridis(cv::Vec3b bgr) {
  double best_t = -1, best = 1e9;
  for (int i = 0; i <= 1000; ++i) {
    const Rgb m = colormap_viridis(i / 1000.0);
    const double d = std::hypot(m.r - bgr[2], m.g - bgr[1], m.b - bgr[0]);
    if (d < best) best = d, best_t = i / 1000.0;
  }
  return best_t;
}

class RenderCommand : public ::testing::Test {
protected:
  void SetUp() override {
    unsetenv("DISPLAY");
    std::string log;
    dir_ = testing::run_rendered_bar(scratch_, log);
    ASSERT_FALSE(dir_.empty()) << log;
  }
  const testing::ScratchFolder scratch_{"render_cmd"};
  fs::path dir_;
};

TEST_F(RenderCommand, RunWritesTheDefaultFiguresAndTheReport) {
  for (const char* f :
       {"figures/organ_strain.png", "figures/organ_section.png", "figures/organ_montage.png",
        "figures/model_strain.png", "figures/energies.png", "figures/energies.svg",
        "figures/peak_strain.png", "figures/impactor_velocity.png", "report.html"})
    EXPECT_TRUE(fs::is_regular_file(dir_ / f)) << f;
  const cv::Mat map = read_png((dir_ / "figures/organ_strain.png").string());
  EXPECT_EQ(map.cols, 1200);
  EXPECT_EQ(map.rows, 800);
  for (const std::string& f : files_under(dir_))
    EXPECT_EQ(f.find(".tmp"), std::string::npos) << f;
}

TEST_F(RenderCommand, NoFiguresLeavesThemOut) {
  std::string log;
  const testing::ScratchFolder scratch("render_bare");
  const fs::path bare = testing::run_rendered_bar(scratch, log, {"--no-figures"});
  ASSERT_FALSE(bare.empty()) << log;
  EXPECT_FALSE(fs::exists(bare / "figures"));
  EXPECT_FALSE(fs::exists(bare / "report.html"));
  EXPECT_TRUE(fs::exists(bare / "report.json"));
  // ... and `blunt render --figures` draws them afterwards.
  EXPECT_EQ(render({bare.string(), "--figures"}, log), exit_code::ok) << log;
  EXPECT_TRUE(fs::is_regular_file(bare / "figures/organ_strain.png"));
  EXPECT_TRUE(fs::is_regular_file(bare / "report.html"));
}

TEST_F(RenderCommand, TheBarFacingTheEyeShowsTheStrainOfItsStretch) {
  // Anterior view of the bar at 18 ms on a 0..0.5 scale: the face towards the eye is lit
  // head-on, so the colour at the centre of the view is viridis(strain / 0.5).
  const fs::path png = dir_ / "bar.png";
  std::string log;
  ASSERT_EQ(render({dir_.string(), "--time", "18 ms", "--camera", "anterior", "--range", "0,0.5",
                    "--size", "800x600", "-o", png.string()},
                   log),
            exit_code::ok)
      << log;
  const cv::Mat image = read_png(png.string());
  ASSERT_EQ(image.cols, 800);
  // The view: below a title band of 7 % of the height, left of a colour-bar panel of 13 %.
  const int title = int(std::lround(600 * 0.07)), panel = int(std::lround(800 * 0.13));
  const cv::Vec3b centre = image.at<cv::Vec3b>(title + (600 - title) / 2, (800 - panel) / 2);
  const double expected = std::log(1 + 0.5 * (18e-3 - 1.3e-3) / 0.02);
  EXPECT_NEAR(inverse_viridis(centre) * 0.5, expected, 0.03);
}

TEST_F(RenderCommand, CamerasSectionsMontagesAndAnimationsAreWritten) {
  std::string log;
  const fs::path free_png = dir_ / "free.png";
  EXPECT_EQ(render({dir_.string(), "--camera", "free", "--azimuth", "30", "--elevation", "20",
                    "--colormap", "rainbow", "--field", "von_mises", "-o", free_png.string()},
                   log),
            exit_code::ok)
      << log;
  EXPECT_TRUE(fs::is_regular_file(free_png));
  EXPECT_EQ(render({dir_.string(), "--section", "--size", "640x480"}, log), exit_code::ok) << log;
  EXPECT_NE(log.find("_section_"), std::string::npos) << log;
  EXPECT_EQ(render({dir_.string(), "--montage", "4", "--size", "1000x500"}, log), exit_code::ok)
      << log;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "figures/max_principal_strain_anterior_montage.png"));

  const fs::path mp4 = dir_ / "bar.mp4";
  ASSERT_EQ(render({dir_.string(), "--animation", "--size", "320x240", "-o", mp4.string()}, log),
            exit_code::ok)
      << log;
  const VideoProbe video = probe_video(mp4.string());
  EXPECT_EQ(video.width, 320);
  EXPECT_EQ(video.height, 240);
  EXPECT_EQ(video.frames, 10); // t = 0, 2, ..., 18 ms
  EXPECT_FALSE(fs::exists(dir_ / "bar.partial.mp4"));
}

struct BadRender {
  std::vector<std::string> args; // after the result folder
  std::string message;           // part of the error
};

TEST_F(RenderCommand, BadInputExitsTwoNamingTheProblemAndLeavesNoImage) {
  const std::set<std::string> before = files_under(dir_);
  for (const BadRender& bad :
       std::vector<BadRender>{{{"--field", "strian"}, "unknown field 'strian'"},
                              {{"--parts", "liver"}, "--parts 'liver' names no part"},
                              {{"--translucent", "rib*"}, "--translucent 'rib*' names no part"},
                              {{"--camera", "sideways"}, "unknown camera 'sideways'"},
                              {{"--camera", "along_punch"}, "no [punch]"},
                              {{"--time", "40 ms"}, "outside the run"},
                              {{"--time", "-3 ms"}, "outside the run"},
                              {{"--time", "soon"}, "expected a time"},
                              {{"--size", "0x100"}, "1 to 16384"},
                              {{"--size", "16385x100"}, "1 to 16384"},
                              {{"--size", "big"}, "WIDTHxHEIGHT"},
                              {{"--colormap", "jet"}, "viridis or rainbow"},
                              {{"--range", "1,0"}, "LOW < HIGH"},
                              {{"--montage", "3", "--times", "2 ms"}, "not both"},
                              {{"--label", "rib_*"}, "--label rib_*: no shown part matches"}}) {
    std::string log;
    std::vector<std::string> args{dir_.string()};
    args.insert(args.end(), bad.args.begin(), bad.args.end());
    args.insert(args.end(), {"-o", (dir_ / "bad.png").string()});
    EXPECT_EQ(render(args, log), exit_code::input) << bad.args[0] << ": " << log;
    EXPECT_NE(log.find(bad.message), std::string::npos) << log;
  }
  EXPECT_EQ(files_under(dir_), before);
}

// A deleted or truncated frame used to render without a word; now the frame is named.
TEST_F(RenderCommand, AMissingOrTruncatedFrameIsNamed) {
  const fs::path frame = dir_ / "frames" / "frame_0001.vtu";
  ASSERT_TRUE(fs::exists(frame));
  const fs::path kept = scratch_.path / "frame_0001.vtu";
  fs::copy_file(frame, kept);
  fs::remove(frame);
  std::string log;
  EXPECT_EQ(render({dir_.string(), "-o", (dir_ / "a.png").string()}, log), exit_code::input);
  EXPECT_NE(log.find("frame 1 (t = "), std::string::npos) << log;
  EXPECT_NE(log.find("frame_0001.vtu), listed in frames.pvd, is missing"), std::string::npos)
      << log;
  // Cut to half its length, as a full disk or a kill leaves it.
  fs::copy_file(kept, frame);
  fs::resize_file(frame, fs::file_size(kept) / 2);
  EXPECT_EQ(render({dir_.string(), "-o", (dir_ / "a.png").string()}, log), exit_code::input);
  EXPECT_NE(log.find("frame_0001.vtu) is truncated"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir_ / "a.png"));
  // Rendering a file instead of the folder says so.
  EXPECT_EQ(render({(dir_ / "report.json").string()}, log), exit_code::input);
  EXPECT_NE(log.find("is a file, not a result folder"), std::string::npos) << log;
}

TEST(RenderCommandInput, AFolderWithoutFramesExitsTwo) {
  const testing::ScratchFolder scratch("render_empty");
  const fs::path& empty = scratch.path;
  // Through the executable, as a user runs it, with no display.
  const auto r = testing::run_executable(
      {"/usr/bin/env", "-u", "DISPLAY", BLUNT_EXECUTABLE, "render", empty.string()},
      std::chrono::seconds(60));
  EXPECT_EQ(r.exit_code, exit_code::input) << r.output;
  EXPECT_NE(r.output.find("has no frames"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(empty));
  const auto missing = testing::run_executable(
      {BLUNT_EXECUTABLE, "render", (empty / "nowhere").string()}, std::chrono::seconds(60));
  EXPECT_EQ(missing.exit_code, exit_code::input) << missing.output;
  EXPECT_NE(missing.output.find("does not exist"), std::string::npos) << missing.output;
}

} // namespace
} // namespace blunt
