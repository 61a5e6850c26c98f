// Strain maps: the outer surface of the chosen parts of a frame (render/surface.hpp) coloured
// by a field, shaded smoothly by a headlight, drawn headlessly (render/offscreen_gl.hpp), and
// the figure around it (title, colour bar: render/annotate.hpp).
//
// Shading: each corner's colour is the map's colour times 0.3 + 0.7 |n . f| (n the smooth
// vertex normal, f the viewing direction), so a surface that faces the eye shows the colour
// map's colour exactly and one seen edge-on 30 % of it. A per-element field colours each face
// by its element; a per-node field colours corners, interpolated across the face.
#pragma once

#include "model/data/frame.hpp"
#include "render/annotate.hpp"
#include "render/offscreen_gl.hpp"
#include "render/scene.hpp"

#include <opencv2/core.hpp>
#include <string>

namespace blunt {

// The shown parts' sphere (centre of the bounding box, half its diagonal) at this frame.
std::pair<Vec3, double> shown_bounds(const FrameTopology& topology, const Frame& frame,
                                     const std::vector<PartStyle>& styles);

FieldPeak field_peak(const FrameTopology& topology, const Frame& frame, const FieldInfo& field,
                     const std::vector<PartStyle>& styles);

// The camera a request gives for this frame (section views look at the cut point along its
// normal; width / height is the view's aspect).
Camera scene_camera(const FrameTopology& topology, const Frame& frame, const SceneRequest& request,
                    int width, int height);

// The 3-D view alone, at the renderer's size, on white.
cv::Mat draw_scene(OffscreenRenderer& renderer, const FrameTopology& topology, const Frame& frame,
                   const SceneRequest& request, const ColorScale& scale);

// The scale a single frame gets by default: 0 (or the field's minimum when below 0) to the peak,
// stretched to include the threshold when there is one.
ColorScale default_scale(const FrameTopology& topology, const std::vector<const Frame*>& frames,
                         const SceneRequest& request, std::optional<double> threshold,
                         ColormapKind kind);

// "case | t = 3.20 ms | peak max principal strain 0.412 in liver at (-88, -115, 1110) mm".
std::string map_title(const std::string& case_name, const FrameTopology& topology,
                      const Frame& frame, const FieldInfo& field, const FieldPeak& peak);

// A complete figure of width x height: title, view, colour bar. `title` empty: map_title().
cv::Mat strain_map_figure(const FrameTopology& topology, const Frame& frame,
                          const SceneRequest& request, const ColorScale& scale, int width,
                          int height, const std::string& title);

} // namespace blunt
