#include "app/output/frame_writer.hpp"

#include <cstdio>
#include <filesystem>

namespace blunt {

FrameWriter::FrameWriter(std::string dir, VtuOptions options)
    : dir_(std::move(dir)), options_(options), pvd_(dir_, "frames") {}

void FrameWriter::on_start(const FrameTopology& topology, const std::vector<std::string>&) {
  std::filesystem::create_directories(dir_);
  topology_ = topology; // a copy: frames must not depend on the solver's lifetime
}

void FrameWriter::on_frame(const Frame& frame) {
  // The .pvd needs strictly increasing times; a second frame at the same time (a stop right at
  // an output time) adds nothing new.
  if (last_time_ && !(frame.time > *last_time_)) return;
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.vtu", count_);
  write_vtu((std::filesystem::path(dir_) / name).string(), topology_, frame, options_);
  pvd_.add(frame.time, name);
  last_time_ = frame.time;
  ++count_;
}

} // namespace blunt
