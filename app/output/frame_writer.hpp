// Frames for ParaView: <dir>/frame_0000.vtu, frame_0001.vtu, ... and <dir>/frames.pvd listing
// them with their times. The .pvd is rewritten after every frame, so a run that stops early
// (unstable, killed) still leaves a collection ParaView can open.
#pragma once

#include "model/data/observer.hpp"
#include "model/io/vtu_writer.hpp"

#include <optional>
#include <string>

namespace blunt {

class FrameWriter : public Observer {
public:
  explicit FrameWriter(std::string dir, VtuOptions options = {});

  void on_start(const FrameTopology& topology, const std::vector<std::string>&) override;
  void on_frame(const Frame& frame) override;

  int frames() const { return count_; }
  std::string pvd_path() const { return pvd_.path(); }

private:
  std::string dir_;
  VtuOptions options_;
  FrameTopology topology_;
  PvdWriter pvd_;
  int count_ = 0;
  std::optional<real> last_time_;
};

} // namespace blunt
