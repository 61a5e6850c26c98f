// Marks over a strain map: where elements eroded (a fracture of a rib), and part names (which
// rib is which). Built from a frame by the callers (`blunt render`, the figures of a run) and
// drawn by strain_map_figure over its view.
#pragma once

#include "model/data/frame.hpp"
#include "render/camera.hpp"
#include "render/offscreen_gl.hpp"
#include "render/scene.hpp"

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace blunt {

// For each shown part with eroded elements: a ring at the centroid (in this frame) of the
// element that went first, with the part's `label` (its name when empty) and, where the frame
// carries "erosion_time", the time it went: "R6 broke at 10.6 ms", "part2 eroded". `styles` as
// in SceneRequest (hidden parts get no mark).
std::vector<SceneMarker> erosion_markers(const FrameTopology& topology, const Frame& frame,
                                         const std::vector<PartStyle>& styles,
                                         const std::vector<std::string>& labels = {});

// A part's short name for a label: `name` less the literal text before and after the one '*' of
// `pattern` ("rib_*_cortical" names "rib_R6_cortical" "R6"); the name itself when the pattern
// has no '*' or does not match.
std::string short_part_name(const std::string& name, const std::string& pattern);

// A text mark (no ring) per shown part whose name matches `pattern`, at its node farthest from
// the line of sight through the view's centre: a rib's outer end, clear of a striker in the
// middle of the view.
std::vector<SceneMarker> part_name_markers(const FrameTopology& topology, const Frame& frame,
                                           const std::vector<PartStyle>& styles,
                                           const std::string& pattern, const Camera& camera);

// Draws `markers` on `view` (the part of an image the camera's picture fills): a black ring
// with a white halo, and the text beside it on a white box. Texts that would overlap an
// earlier one are left out; marks outside the view are skipped. With `depth` (the renderer
// that drew the view), a mark under an opaque surface (farther from the eye than the surface
// at its pixel by more than its reach) is drawn as a thin grey ring with "(under the surface)"
// after its text; a hidden name is left out.
void draw_markers(cv::Mat& view, const Camera& camera, const std::vector<SceneMarker>& markers,
                  const OffscreenRenderer* depth = nullptr);

} // namespace blunt
