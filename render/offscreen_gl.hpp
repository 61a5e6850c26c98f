// Headless OpenGL through OSMesa (Mesa's llvmpipe on the CPU: no display, no GPU). Draws
// triangle soups with per-corner colours, opaque ones with the depth test, then translucent
// ones back to front without writing depth (each blended once over what lies behind:
// out = alpha * colour + (1 - alpha) * behind), with their back faces culled so that a closed
// translucent part shows one layer. No lighting in GL: callers shade the colours themselves.
#pragma once

#include "render/camera.hpp"
#include "render/colormap.hpp"

#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace blunt {

struct TriangleBatch {
  std::vector<Vec3> corners; // 3 per triangle, counter-clockwise seen from outside
  std::vector<std::array<unsigned char, 4>> colours; // RGBA per corner
  bool translucent = false; // blend with alpha, cull back faces, no depth writes
};

// Keeps what lies on the side of the plane its normal points to: (x - point) . normal >= 0.
struct ClipPlane {
  Vec3 point, normal;
};

class OffscreenRenderer {
public:
  // Throws std::runtime_error when OSMesa cannot make a context of that size.
  OffscreenRenderer(int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // The image (8-bit BGR, OpenCV's order, top row first) of `batches` seen by `camera`. The
  // near and far planes enclose the sphere of `scene_radius` about camera.target.
  cv::Mat draw(const Camera& camera, double scene_radius, const std::vector<TriangleBatch>& batches,
               Rgb background, const std::optional<ClipPlane>& clip = std::nullopt);

  int width() const { return width_; }
  int height() const { return height_; }

  // Distance along the view axis from the eye of the last draw to the nearest opaque surface at
  // pixel (col, row from the top); none where no opaque triangle was drawn there (translucent
  // ones write no depth, so what they cover counts as seen) or before any draw.
  std::optional<double> surface_depth(int col, int row) const;

private:
  struct Context;
  int width_, height_;
  std::vector<unsigned char> buffer_; // RGBA, bottom row first (OpenGL's origin)
  std::vector<float> depth_;          // window depth 0..1 of the last draw, bottom row first
  double near_ = 0, far_ = 0;         // of the last draw's projection, m
  std::unique_ptr<Context> context_;
};

// Pixel position (column, row from the top) of world point x in a width x height image drawn by
// `camera`: what the renderer does, for tests and for placing labels.
cv::Point2d project_to_pixel(const Camera& camera, int width, int height, const Vec3& x);

} // namespace blunt
