#include "render/strain_map.hpp"

#include "render/markers.hpp"
#include "render/section.hpp"
#include "render/surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace blunt {
namespace {

constexpr Rgb kWhite{255, 255, 255};

bool shown(const std::vector<PartStyle>& styles, int part) {
  return styles.empty() ||
         (part >= 0 && part < int(styles.size()) && styles[part] != PartStyle::hidden);
}

std::vector<bool> shown_mask(const FrameTopology& t, const std::vector<PartStyle>& styles) {
  std::vector<bool> mask(t.part_names.size() > 0 ? t.part_names.size() : 0);
  int parts = 0;
  for (int p : t.tet_part)
    parts = std::max(parts, p + 1);
  mask.assign(std::max<std::size_t>(mask.size(), parts), false);
  for (std::size_t p = 0; p < mask.size(); ++p)
    mask[p] = shown(styles, int(p));
  return mask;
}

std::span<const real> alive_of(const Frame& frame) {
  const auto it = frame.element_fields.find("alive");
  return it == frame.element_fields.end() ? std::span<const real>() : std::span(it->second);
}

std::array<unsigned char, 4> shade(Rgb c, double intensity, unsigned char alpha) {
  auto ch = [intensity](unsigned char v) {
    return static_cast<unsigned char>(std::lround(std::clamp(v * intensity, 0.0, 255.0)));
  };
  return {ch(c.r), ch(c.g), ch(c.b), alpha};
}

} // namespace

std::pair<Vec3, double> shown_bounds(const FrameTopology& topology, const Frame& frame,
                                     const std::vector<PartStyle>& styles) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t e = 0; e < topology.tets.size(); ++e) {
    if (!shown(styles, topology.tet_part[e])) continue;
    for (index_t n : topology.tets[e]) {
      lo = lo.cwiseMin(frame.positions[n]);
      hi = hi.cwiseMax(frame.positions[n]);
    }
  }
  if (!(lo.x() <= hi.x())) return {Vec3::Zero(), 1.0};
  return {(lo + hi) / 2, std::max((hi - lo).norm() / 2, 1e-6)};
}

FieldPeak field_peak(const FrameTopology& topology, const Frame& frame, const FieldInfo& field,
                     const std::vector<PartStyle>& styles) {
  const std::vector<real> values = field_values(topology, frame, field);
  const std::span<const real> alive = alive_of(frame);
  FieldPeak peak;
  if (field.per_node) {
    std::vector<int> node_part(frame.positions.size(), -1);
    for (std::size_t e = 0; e < topology.tets.size(); ++e)
      if (shown(styles, topology.tet_part[e]) && (alive.empty() || alive[e] >= 0.5))
        for (index_t n : topology.tets[e])
          if (node_part[n] < 0) node_part[n] = topology.tet_part[e];
    for (std::size_t n = 0; n < values.size(); ++n)
      if (node_part[n] >= 0 && std::isfinite(values[n]) && (!peak.found || values[n] > peak.value))
        peak = {true, values[n], index_t(n), node_part[n], frame.positions[n]};
    return peak;
  }
  for (std::size_t e = 0; e < topology.tets.size(); ++e) {
    if (!shown(styles, topology.tet_part[e]) || !(alive.empty() || alive[e] >= 0.5)) continue;
    if (!std::isfinite(values[e]) || (peak.found && values[e] <= peak.value)) continue;
    Vec3 c = Vec3::Zero();
    for (index_t n : topology.tets[e])
      c += frame.positions[n] / 4;
    peak = {true, values[e], index_t(e), topology.tet_part[e], c};
  }
  return peak;
}

// Frames what is shown rather than its bounding sphere, whose disc leaves two thirds of the
// view empty for a torso: the same direction and up, the target moved to the middle of the
// shown nodes' projected extent, and the eye as close as lets that extent fill 90 % of the
// view's width or height (every node projected through the perspective, not a sphere).
static Camera fit_to_shown(Camera c, const FrameTopology& topology, const Frame& frame,
                           const std::vector<PartStyle>& styles, double aspect) {
  const Vec3 f = c.forward();
  const Vec3 s = f.cross(c.up).normalized();
  const Vec3 u = s.cross(f);
  std::vector<char> seen(frame.positions.size(), 0);
  std::vector<Vec3> points;
  for (std::size_t e = 0; e < topology.tets.size(); ++e) {
    if (!shown(styles, topology.tet_part[e])) continue;
    for (const index_t n : topology.tets[e])
      if (!seen[static_cast<std::size_t>(n)]) {
        seen[static_cast<std::size_t>(n)] = 1;
        points.push_back(frame.positions[static_cast<std::size_t>(n)]);
      }
  }
  if (points.empty()) return c;
  double lo_s = std::numeric_limits<double>::infinity(), hi_s = -lo_s, lo_u = lo_s, hi_u = -lo_s;
  for (const Vec3& p : points) {
    const Vec3 d = p - c.target;
    lo_s = std::min(lo_s, d.dot(s)), hi_s = std::max(hi_s, d.dot(s));
    lo_u = std::min(lo_u, d.dot(u)), hi_u = std::max(hi_u, d.dot(u));
  }
  c.target += 0.5 * (lo_s + hi_s) * s + 0.5 * (lo_u + hi_u) * u;
  const double t = std::tan(c.fovy / 2), fill = 0.9;
  double distance = 0, nearest = -std::numeric_limits<double>::infinity();
  for (const Vec3& p : points) {
    const Vec3 d = p - c.target;
    const double along = d.dot(f); // depth beyond the target
    distance = std::max(distance, std::abs(d.dot(s)) / (fill * t * aspect) - along);
    distance = std::max(distance, std::abs(d.dot(u)) / (fill * t) - along);
    nearest = std::max(nearest, -along);
  }
  const double extent = std::max(hi_s - lo_s, hi_u - lo_u);
  distance = std::max(distance, nearest + 0.05 * extent); // the eye stays outside what it sees
  c.eye = c.target - distance * f;
  return c;
}

Camera scene_camera(const FrameTopology& topology, const Frame& frame, const SceneRequest& request,
                    int width, int height) {
  const auto [centre, radius] =
      request.bounds ? *request.bounds : shown_bounds(topology, frame, request.styles);
  const double aspect = double(width) / height;
  if (request.section) {
    CameraRequest along = request.camera;
    along.view = CameraView::along_punch;
    along.punch_direction = request.section->normal;
    // The cut point is the target; the distance fits the whole sphere seen from there.
    const double reach = radius + (request.section->point - centre).norm();
    return place_camera(along, request.section->point, reach, aspect);
  }
  const Camera sphere_fit = place_camera(request.camera, centre, radius, aspect);
  // A distance asked for, or one framing for many frames (a montage, an animation), stays.
  if (request.camera.distance > 0 || request.bounds) return sphere_fit;
  return fit_to_shown(sphere_fit, topology, frame, request.styles, aspect);
}

cv::Mat draw_scene(OffscreenRenderer& renderer, const FrameTopology& topology, const Frame& frame,
                   const SceneRequest& request, const ColorScale& scale) {
  const FieldInfo& field = field_info(request.field);
  const std::vector<real> values = field_values(topology, frame, field);
  const std::span<const real> alive = alive_of(frame);
  const std::vector<bool> mask = shown_mask(topology, request.styles);
  const std::vector<SurfaceFace> faces = outer_surface(topology, alive, mask);
  const std::vector<Vec3> normals = smooth_corner_normals(faces, frame.positions);
  const Camera camera = scene_camera(topology, frame, request, renderer.width(), renderer.height());
  const Vec3 forward = camera.forward();
  const auto alpha =
      static_cast<unsigned char>(std::lround(std::clamp(request.alpha, 0.0, 1.0) * 255));

  TriangleBatch opaque, translucent;
  translucent.translucent = true;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const SurfaceFace& face = faces[f];
    const bool clear = face.part < int(request.styles.size()) &&
                       request.styles[face.part] == PartStyle::translucent;
    TriangleBatch& batch = clear ? translucent : opaque;
    for (int k = 0; k < 3; ++k) {
      const index_t node = face.nodes[k];
      const Rgb c = scale.colour(field.per_node ? values[node] : values[face.tet]);
      const double intensity = 0.3 + 0.7 * std::abs(normals[3 * f + k].dot(forward));
      batch.corners.push_back(frame.positions[node]);
      batch.colours.push_back(shade(c, intensity, clear ? alpha : 255));
    }
  }
  std::vector<TriangleBatch> batches;
  std::optional<ClipPlane> clip;
  const auto [centre, radius] =
      request.bounds ? *request.bounds : shown_bounds(topology, frame, request.styles);
  if (request.section) {
    TriangleBatch cut = section_triangles(topology, frame, values, field.per_node, alive, mask,
                                          *request.section, scale);
    batches.push_back(std::move(cut));
    // A hair on the eye's side of the plane, so that the cut face itself is not clipped.
    clip = ClipPlane{request.section->point - 1e-4 * radius * request.section->normal,
                     request.section->normal};
  }
  batches.push_back(std::move(opaque));
  batches.push_back(std::move(translucent));
  const double scene_radius = radius + (camera.target - centre).norm();
  return renderer.draw(camera, scene_radius, batches, kWhite, clip);
}

ColorScale default_scale(const FrameTopology& topology, const std::vector<const Frame*>& frames,
                         const SceneRequest& request, std::optional<double> threshold,
                         ColormapKind kind) {
  const FieldInfo& field = field_info(request.field);
  ColorScale s;
  s.kind = kind;
  s.threshold = threshold;
  double lo = 0, hi = 0;
  bool any = false;
  for (const Frame* f : frames) {
    const std::vector<real> v = field_values(topology, *f, field);
    const FieldPeak peak = field_peak(topology, *f, field, request.styles);
    if (!peak.found) continue;
    hi = any ? std::max(hi, peak.value) : peak.value;
    any = true;
    for (real x : v)
      if (std::isfinite(x)) lo = std::min(lo, x);
  }
  // Round-off below zero (a log strain of -1e-13 in an unloaded part) does not move the scale.
  if (lo < 0 && lo > -1e-6 * std::abs(hi)) lo = 0;
  if (field.name == "alive") lo = 0, hi = 1;
  if (threshold) hi = std::max(hi, *threshold * 1.25);
  if (!(hi > lo)) hi = lo + 1;
  s.min = lo;
  s.max = hi;
  return s;
}

std::string map_title(const std::string& case_name, const FrameTopology& topology,
                      const Frame& frame, const FieldInfo& field, const FieldPeak& peak) {
  char time[64];
  std::snprintf(time, sizeof time, "t = %.3g ms", frame.time * 1e3);
  std::string t = (case_name.empty() ? "" : case_name + " | ") + time;
  if (peak.found) {
    const std::string part = peak.part >= 0 && peak.part < int(topology.part_names.size())
                                 ? topology.part_names[peak.part]
                                 : "part " + std::to_string(peak.part);
    char where[96];
    std::snprintf(where, sizeof where, " at (%.0f, %.0f, %.0f) mm", peak.where.x() * 1e3,
                  peak.where.y() * 1e3, peak.where.z() * 1e3);
    t += " | peak " + field.label + " " + format_value(peak.value, field, true) + " in " + part +
         (field.per_node ? " node " : " element ") + std::to_string(peak.index) + where;
  }
  return t;
}

cv::Mat strain_map_figure(const FrameTopology& topology, const Frame& frame,
                          const SceneRequest& request, const ColorScale& scale, int width,
                          int height, const std::string& title) {
  const FigureLayout layout = figure_layout(width, height);
  OffscreenRenderer renderer(layout.view.width, layout.view.height);
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  draw_scene(renderer, topology, frame, request, scale).copyTo(image(layout.view));
  if (!request.markers.empty()) {
    cv::Mat view = image(layout.view);
    draw_markers(view,
                 scene_camera(topology, frame, request, layout.view.width, layout.view.height),
                 request.markers, &renderer);
  }
  const FieldInfo& field = field_info(request.field);
  draw_colorbar(image, layout, scale, field);
  const std::string text = title.empty()
                               ? map_title("", topology, frame, field,
                                           field_peak(topology, frame, field, request.styles))
                               : title;
  put_text(image, text, {6, layout.title.height * 2 / 3}, layout.title.height * 0.4, width - 12);
  return image;
}

} // namespace blunt
