#include "render/montage.hpp"

#include "render/video.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace blunt {

std::pair<Vec3, double> common_bounds(const FrameTopology& topology,
                                      const std::vector<const Frame*>& frames,
                                      const std::vector<PartStyle>& styles) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Frame* f : frames) {
    const auto [c, r] = shown_bounds(topology, *f, styles);
    lo = lo.cwiseMin(c - Vec3::Constant(r));
    hi = hi.cwiseMax(c + Vec3::Constant(r));
  }
  if (!(lo.x() <= hi.x())) return {Vec3::Zero(), 1.0};
  // The box of the frames' spheres is generous by up to sqrt(3); its inscribed sphere is not.
  return {(lo + hi) / 2, (hi - lo).maxCoeff() / 2};
}

std::string time_label(double seconds) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "t = %.3g ms", seconds * 1e3);
  return buf;
}

cv::Mat montage_figure(const FrameTopology& topology, const std::vector<const Frame*>& frames,
                       const SceneRequest& request, const ColorScale& scale, int width, int height,
                       const std::string& title) {
  if (frames.empty()) throw std::invalid_argument("a montage needs at least one frame");
  const FigureLayout layout = figure_layout(width, height);
  const int n = int(frames.size());
  const int rows = (n + 4) / 5, cols = (n + rows - 1) / rows; // up to five a row, rows balanced
  const int tile_w = std::max(1, layout.view.width / cols),
            tile_h = std::max(1, layout.view.height / rows);
  SceneRequest fixed = request;
  if (!fixed.bounds) fixed.bounds = common_bounds(topology, frames, request.styles);
  OffscreenRenderer renderer(tile_w, tile_h);
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int i = 0; i < n; ++i) {
    const cv::Rect tile(layout.view.x + (i % cols) * tile_w, layout.view.y + (i / cols) * tile_h,
                        tile_w, tile_h);
    draw_scene(renderer, topology, *frames[i], fixed, scale).copyTo(image(tile));
    cv::rectangle(image, tile, cv::Scalar(200, 200, 200));
    put_text(image, time_label(frames[i]->time), {tile.x + 6, tile.y + 6 + int(tile_h * 0.06)},
             tile_h * 0.05, tile_w - 12);
  }
  draw_colorbar(image, layout, scale, field_info(request.field));
  put_text(image, title, {6, layout.title.height * 2 / 3}, layout.title.height * 0.4, width - 12);
  return image;
}

void write_animation(const std::string& path, const FrameTopology& topology, std::size_t count,
                     const std::function<Frame(std::size_t)>& frame_at, const SceneRequest& request,
                     const ColorScale& scale, int width, int height, double fps,
                     const std::function<std::string(const Frame&)>& title_of) {
  width -= width % 2;
  height -= height % 2;
  if (width < 2 || height < 2) throw std::invalid_argument("animation size too small");
  const std::filesystem::path final_path(path);
  const std::string partial =
      (final_path.parent_path() / (final_path.stem().string() + ".partial.mp4")).string();
  std::error_code ec;
  std::filesystem::remove(partial, ec);
  try {
    Mp4Writer writer(partial, width, height, fps);
    const FigureLayout layout = figure_layout(width, height);
    OffscreenRenderer renderer(layout.view.width, layout.view.height);
    const FieldInfo& field = field_info(request.field);
    for (std::size_t i = 0; i < count; ++i) {
      const Frame frame = frame_at(i);
      cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
      draw_scene(renderer, topology, frame, request, scale).copyTo(image(layout.view));
      draw_colorbar(image, layout, scale, field);
      put_text(image, title_of(frame), {6, layout.title.height * 2 / 3}, layout.title.height * 0.4,
               width - 12);
      put_text(image, time_label(frame.time),
               {layout.view.x + 12, layout.view.y + layout.view.height - 12},
               layout.view.height * 0.05, layout.view.width / 2);
      writer.write(image);
    }
    writer.close();
  } catch (...) { // no partial video left behind
    std::filesystem::remove(partial, ec);
    throw;
  }
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    std::filesystem::remove(partial, ec);
    throw std::runtime_error("cannot rename '" + partial + "' to '" + path + "'");
  }
}

} // namespace blunt
