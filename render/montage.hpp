// Time courses on one colour scale, like seed 001 Fig. 3: a montage of several frames tiled in
// one image, and an MP4 animation (OpenCV VideoWriter, fourcc mp4v) with the time in the
// corner. Both fix the framing (SceneRequest::bounds) over all frames so the view holds still.
#pragma once

#include "render/strain_map.hpp"

#include <functional>
#include <string>

namespace blunt {

// The framing sphere that holds the shown parts in every one of `frames`.
std::pair<Vec3, double> common_bounds(const FrameTopology& topology,
                                      const std::vector<const Frame*>& frames,
                                      const std::vector<PartStyle>& styles);

// Tiles in balanced rows of up to five (6 frames: 3 + 3), each labelled with its time, one colour
// bar, the title on top.
cv::Mat montage_figure(const FrameTopology& topology, const std::vector<const Frame*>& frames,
                       const SceneRequest& request, const ColorScale& scale, int width, int height,
                       const std::string& title);

// "t = 3.2 ms".
std::string time_label(double seconds);

// Writes `count` frames (frame_at(i) gives the i-th) to an MP4 at `fps`, each a full figure
// (title from `title_of`, colour bar) with the time in large type in the lower left corner.
// Width and height are rounded down to even numbers (the codec needs them). Written to
// "<path>.partial.mp4" and renamed; throws std::runtime_error when OpenCV cannot open a writer.
void write_animation(const std::string& path, const FrameTopology& topology, std::size_t count,
                     const std::function<Frame(std::size_t)>& frame_at, const SceneRequest& request,
                     const ColorScale& scale, int width, int height, double fps,
                     const std::function<std::string(const Frame&)>& title_of);

} // namespace blunt
