#include "render/markers.hpp"

#include "render/annotate.hpp"
#include "render/offscreen_gl.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace blunt {

namespace {

bool shown(const std::vector<PartStyle>& styles, int part) {
  return part >= int(styles.size()) || styles[static_cast<std::size_t>(part)] != PartStyle::hidden;
}

bool matches(const std::string& name, const std::string& pattern) {
  const std::size_t star = pattern.find('*');
  if (star == std::string::npos) return name == pattern;
  const std::string before = pattern.substr(0, star), after = pattern.substr(star + 1);
  return name.size() >= before.size() + after.size() && name.starts_with(before) &&
         name.ends_with(after);
}

constexpr int hidden_grey = 110;

} // namespace

std::vector<SceneMarker> erosion_markers(const FrameTopology& topology, const Frame& frame,
                                         const std::vector<PartStyle>& styles,
                                         const std::vector<std::string>& labels) {
  const auto alive = frame.element_fields.find("alive");
  if (alive == frame.element_fields.end()) return {};
  const auto times = frame.element_fields.find("erosion_time");
  const bool timed = times != frame.element_fields.end();
  const std::size_t parts = topology.part_names.size();
  std::vector<index_t> first(parts, -1);
  std::vector<real> first_time(parts, std::numeric_limits<real>::infinity());
  for (std::size_t t = 0; t < topology.tets.size(); ++t) {
    if (alive->second[t] != 0) continue;
    const int part = topology.tet_part[t];
    if (!shown(styles, part)) continue;
    const real when = timed ? times->second[t] : 0;
    const auto p = static_cast<std::size_t>(part);
    if (first[p] < 0 || when < first_time[p]) {
      first[p] = static_cast<index_t>(t);
      first_time[p] = when;
    }
  }
  std::vector<SceneMarker> out;
  for (std::size_t p = 0; p < parts; ++p) {
    if (first[p] < 0) continue;
    const auto& nodes = topology.tets[static_cast<std::size_t>(first[p])];
    Vec3 centroid = Vec3::Zero();
    for (const index_t n : nodes)
      centroid += 0.25 * frame.positions[static_cast<std::size_t>(n)];
    double reach = 0;
    for (const index_t n : nodes)
      reach = std::max(reach, (frame.positions[static_cast<std::size_t>(n)] - centroid).norm());
    const std::string name =
        p < labels.size() && !labels[p].empty() ? labels[p] : topology.part_names[p];
    std::string text = name + " eroded";
    if (timed && first_time[p] >= 0) {
      char when[48];
      std::snprintf(when, sizeof when, " at %.1f ms", first_time[p] * 1e3);
      text = name + " broke" + when;
    }
    out.push_back({centroid, text, true, reach});
  }
  return out;
}

std::string short_part_name(const std::string& name, const std::string& pattern) {
  const std::size_t star = pattern.find('*');
  if (star == std::string::npos || !matches(name, pattern)) return name;
  const std::size_t before = star, after = pattern.size() - star - 1;
  return name.substr(before, name.size() - before - after);
}

std::vector<SceneMarker> part_name_markers(const FrameTopology& topology, const Frame& frame,
                                           const std::vector<PartStyle>& styles,
                                           const std::string& pattern, const Camera& camera) {
  const std::size_t parts = topology.part_names.size();
  std::vector<index_t> nearest(parts, -1);
  std::vector<double> distance(parts, -1);
  const Vec3 axis = camera.forward();
  for (std::size_t t = 0; t < topology.tets.size(); ++t) {
    const int part = topology.tet_part[t];
    const auto p = static_cast<std::size_t>(part);
    if (!shown(styles, part) || !matches(topology.part_names[p], pattern)) continue;
    for (const index_t n : topology.tets[t]) {
      const Vec3 from_target = frame.positions[static_cast<std::size_t>(n)] - camera.target;
      const double d = (from_target - from_target.dot(axis) * axis).norm(); // off the axis
      if (d > distance[p]) distance[p] = d, nearest[p] = n;
    }
  }
  // Reach: the longest edge at the node, so that the part's own faces about it do not hide it.
  std::vector<double> reach(parts, 0);
  for (std::size_t t = 0; t < topology.tets.size(); ++t) {
    const auto p = static_cast<std::size_t>(topology.tet_part[t]);
    const auto& nodes = topology.tets[t];
    if (nearest[p] < 0 || std::find(nodes.begin(), nodes.end(), nearest[p]) == nodes.end())
      continue;
    const Vec3& at = frame.positions[static_cast<std::size_t>(nearest[p])];
    for (const index_t n : nodes)
      reach[p] = std::max(reach[p], (frame.positions[static_cast<std::size_t>(n)] - at).norm());
  }
  std::vector<SceneMarker> out;
  for (std::size_t p = 0; p < parts; ++p)
    if (nearest[p] >= 0)
      out.push_back({frame.positions[static_cast<std::size_t>(nearest[p])],
                     short_part_name(topology.part_names[p], pattern), false, reach[p]});
  return out;
}

namespace {

bool marker_hidden(const SceneMarker& m, const Camera& camera, const OffscreenRenderer* depth,
                   const cv::Point& pixel) {
  if (!depth) return false;
  const std::optional<double> surface = depth->surface_depth(pixel.x, pixel.y);
  const double tolerance = 1e-3; // m: depth-buffer and faceting slack
  return surface && *surface < (m.where - camera.eye).dot(camera.forward()) - m.reach - tolerance;
}

} // namespace

void draw_markers(cv::Mat& view, const Camera& camera, const std::vector<SceneMarker>& markers,
                  const OffscreenRenderer* depth) {
  const double text_height = std::max(8.0, view.rows * 0.022);
  const int radius = std::max(4, int(view.rows * 0.018));
  std::vector<cv::Rect> taken;
  for (const SceneMarker& m : markers) {
    const cv::Point2d at = project_to_pixel(camera, view.cols, view.rows, m.where);
    if (!(at.x >= 0 && at.y >= 0 && at.x < view.cols && at.y < view.rows)) continue;
    const cv::Point centre(int(at.x), int(at.y));
    const bool hidden = marker_hidden(m, camera, depth, centre);
    if (hidden && !m.ring) continue; // a name floating over whatever covers its part misleads
    if (m.ring && !hidden) {
      cv::circle(view, centre, radius + 2, cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
      cv::circle(view, centre, radius, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
    } else if (m.ring) { // thin and grey: where it lies, under what is drawn over it
      cv::circle(view, centre, radius, cv::Scalar(hidden_grey, hidden_grey, hidden_grey), 1,
                 cv::LINE_AA);
    }
    if (m.text.empty()) continue;
    const std::string text = hidden ? m.text + " (under the surface)" : m.text;
    int baseline = 0;
    const cv::Size size = text_size(text, text_height, &baseline);
    const int dx = m.ring ? radius + 4 : -size.width / 2;
    cv::Rect box(centre.x + dx - 2, centre.y - size.height / 2 - 2, size.width + 4,
                 size.height + baseline + 4);
    box &= cv::Rect(0, 0, view.cols, view.rows);
    const bool overlaps = std::any_of(taken.begin(), taken.end(),
                                      [&](const cv::Rect& r) { return (r & box).area() > 0; });
    if (overlaps || box.area() == 0) continue;
    taken.push_back(box);
    cv::rectangle(view, box, cv::Scalar(255, 255, 255), cv::FILLED);
    put_text(view, text, {box.x + 2, box.y + 2 + size.height}, text_height);
  }
}

} // namespace blunt
