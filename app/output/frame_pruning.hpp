// [run] frames = "injury": a run writes every frame (the injury criteria and the figures use
// them all), then keeps only the frames its injury answer rests on, so that a sweep or a
// calibration of hundreds of runs keeps a few frames a case instead of a hundred. Kept: the
// first and the last frame; the frames of the organ's peak strain (averaged and by element) and
// peak pressure; the two frames around each injury time (the frames the criterion interpolated
// between) and around each fracture's erosion time; the frames of the peak force (raw and
// filtered) of the contact pair that carries the most (the blow's). report.json's
// outputs.frames_kept lists each kept frame and why.
#pragma once

#include "injury/injury_outcome.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace blunt {

// A moment the answer rests on: the frame nearest `time` is kept, and with `around` the last
// frame before it and the first at or after it (a crossing between frames).
struct FrameMark {
  double time = 0; // s
  bool around = false;
  std::string why; // "liver peak strain", "rib_R6_cortical broke"
};

std::vector<FrameMark> injury_frame_marks(const InjuryOutcome& outcome);

struct KeptFrame {
  double time = 0;
  std::string file;
  std::vector<std::string> why;
};

struct KeptFrames {
  int written = 0; // frames the run wrote
  std::vector<KeptFrame> kept;
  nlohmann::ordered_json json() const; // report.json outputs.frames_kept
};

// Removes from `frames_dir` (frames.pvd and its .vtu files) every frame no mark keeps, and
// rewrites frames.pvd with the rest, in time order. The first and last frames are always kept.
// Throws std::runtime_error when the collection cannot be read or rewritten.
KeptFrames prune_frames(const std::filesystem::path& frames_dir,
                        const std::vector<FrameMark>& marks);

} // namespace blunt
