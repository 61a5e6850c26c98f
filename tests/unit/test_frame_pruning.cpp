// [run] frames = "injury" (app/output/frame_pruning.hpp): which frames the injury answer keeps,
// on a synthetic collection of frames 1 ms apart.
#include "app/output/frame_pruning.hpp"
#include "model/io/vtu_reader.hpp"
#include "model/io/vtu_writer.hpp"
#include "tests/support/scratch_folder.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <set>

namespace blunt {
namespace {

namespace fs = std::filesystem;

// frames.pvd listing frame_0000.vtu ... frame_0010.vtu at 0, 1, ..., 10 ms (placeholder files).
void write_collection(const fs::path& dir) {
  PvdWriter pvd(dir.string(), "frames");
  for (int k = 0; k <= 10; ++k) {
    const std::string name =
        "frame_" + std::string(k < 10 ? "000" : "00") + std::to_string(k) + ".vtu";
    std::ofstream(dir / name) << "placeholder";
    pvd.add(k * 1e-3, name);
  }
}

std::set<double> kept_times(const fs::path& dir) {
  std::set<double> t;
  for (const PvdEntry& e : read_pvd((dir / "frames.pvd").string()))
    t.insert(e.time);
  return t;
}

TEST(FramePruning, KeepsTheEndsTheNearestFrameOfAPeakAndBothFramesAroundACrossing) {
  const testing::ScratchFolder f("frame_pruning");
  write_collection(f.path);
  const KeptFrames kept = prune_frames(
      f.path, {{4.4e-3, false, "peak"}, {6.5e-3, true, "injured"}, {6.6e-3, false, "peak 2"}});
  EXPECT_EQ(kept.written, 11);
  // 4.4 ms: the nearest, 4 ms; 6.5 ms crossed between 6 and 7 ms; 6.6 ms nearest 7 ms.
  const std::set<double> want{0.0, 4e-3, 6e-3, 7e-3, 10e-3};
  EXPECT_EQ(kept_times(f.path), want);
  ASSERT_EQ(kept.kept.size(), want.size());
  EXPECT_EQ(kept.kept[3].why, (std::vector<std::string>{"injured", "peak 2"}));
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(f.path))
    files.insert(e.path().filename().string());
  EXPECT_EQ(files, (std::set<std::string>{"frames.pvd", "frame_0000.vtu", "frame_0004.vtu",
                                          "frame_0006.vtu", "frame_0007.vtu", "frame_0010.vtu"}));
}

TEST(FramePruning, OnlyTheBlowsContactPeakIsKeptNotEveryInnerPairs) {
  InjuryOutcome o;
  o.contacts = {{"skin_rib", 300, 2e-3, 280, 2.1e-3, 180},
                {"fist_skin", 2000, 5e-3, 1900, 5.2e-3, 180},
                {"liver_lump", 800, 8e-3, 750, 8.1e-3, 180}};
  std::vector<std::string> why;
  for (const FrameMark& m : injury_frame_marks(o))
    why.push_back(m.why);
  EXPECT_EQ(why, (std::vector<std::string>{"fist_skin peak force", "fist_skin peak force (CFC)"}));
}

} // namespace
} // namespace blunt
