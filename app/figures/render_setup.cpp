#include "app/figures/render_setup.hpp"

#include "model/core/units.hpp"
#include "render/markers.hpp"
#include "render/montage.hpp"
#include "render/strain_map.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <tuple>

namespace blunt {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

bool glob_match(const std::string& pattern, const std::string& name) {
  // Iterative '*' matching (no other metacharacters).
  std::size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && pattern[p] == name[n]) {
      ++p, ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = n;
    } else if (star != std::string::npos) {
      p = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*')
    ++p;
  return p == pattern.size();
}

std::optional<double> plain_number(const std::string& text) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

double parse_length(const std::string& text) {
  if (auto v = plain_number(text)) return *v;
  std::string error;
  const auto q = parse_quantity(text, error);
  if (!q || q->dimension != dim::length)
    throw RenderInputError("--distance '" + text + "': expected a length (\"0.8 m\" or 0.8)");
  return q->value;
}

std::string known_list(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < 40; ++i)
    s += (i ? ", " : "") + names[i];
  if (names.size() > 40) s += ", ... (" + std::to_string(names.size()) + " parts)";
  return s;
}

std::size_t peak_frame(const ResultDir& result, const RenderSetup& s) {
  // The run's own injury record names the organ's peak-strain time; otherwise read every frame.
  const auto& j = result.report;
  const bool organ_shown = !result.organ.empty() && [&] {
    for (std::size_t p = 0; p < result.part_names.size(); ++p)
      if (result.part_names[p] == result.organ)
        return s.request.styles.empty() || s.request.styles[p] != PartStyle::hidden;
    return false;
  }();
  if (s.request.field == "max_principal_strain" && organ_shown && j.contains("injury") &&
      j["injury"]["organ"].contains("peak_strain_time_s") &&
      j["injury"]["organ"]["peak_strain_time_s"].is_number())
    return result.frame_at(j["injury"]["organ"]["peak_strain_time_s"].get<double>());
  const FieldInfo& field = field_info(s.request.field);
  std::size_t best = 0;
  double best_value = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < result.frames.size(); ++i) {
    const VtuFrame f = result.read_frame(i);
    const FieldPeak p = field_peak(f.topology, f.frame, field, s.request.styles);
    if (p.found && p.value > best_value) best_value = p.value, best = i;
  }
  return best;
}

} // namespace

std::pair<int, int> parse_image_size(const std::string& text) {
  const std::size_t x = text.find('x');
  const auto w = x == std::string::npos ? std::nullopt : plain_number(text.substr(0, x));
  const auto h = x == std::string::npos ? std::nullopt : plain_number(text.substr(x + 1));
  if (!w || !h || *w != std::floor(*w) || *h != std::floor(*h))
    throw RenderInputError("--size '" + text +
                           "': expected WIDTHxHEIGHT in pixels, e.g. 1920x1080");
  if (*w < 1 || *h < 1 || *w > 16384 || *h > 16384)
    throw RenderInputError("--size '" + text + "': each side must be 1 to 16384 pixels");
  if (*w < 64 || *h < 64)
    throw RenderInputError("--size '" + text + "': too small for a figure; use at least 64x64");
  return {int(*w), int(*h)};
}

double parse_seconds(const std::string& text, const std::string& option) {
  if (auto v = plain_number(text)) return *v;
  std::string error;
  const auto q = parse_quantity(text, error);
  if (!q || q->dimension != dim::time)
    throw RenderInputError(option + " '" + text + "': expected a time (\"4 ms\" or 0.004 s)");
  return q->value;
}

std::vector<PartStyle> part_styles(const std::vector<std::string>& names,
                                   const std::vector<std::string>& opaque,
                                   const std::vector<std::string>& translucent) {
  if (opaque.empty() && translucent.empty()) return {};
  std::vector<PartStyle> styles(names.size(), PartStyle::hidden);
  auto apply = [&](const std::vector<std::string>& patterns, PartStyle style,
                   const std::string& option) {
    for (const std::string& pattern : patterns) {
      bool any = false;
      for (std::size_t p = 0; p < names.size(); ++p)
        if (glob_match(pattern, names[p])) styles[p] = style, any = true;
      if (!any)
        throw RenderInputError(option + " '" + pattern +
                               "' names no part of this run (parts: " + known_list(names) + ")");
    }
  };
  apply(opaque, PartStyle::opaque, "--parts");
  apply(translucent, PartStyle::translucent, "--translucent");
  return styles;
}

namespace {

// The image and the look: size, field, camera and transparency (options only, no frame read).
void set_view(const ResultDir& result, const RenderOptions& o, RenderSetup& s) {
  std::tie(s.width, s.height) = parse_image_size(o.size);
  try {
    field_info(o.field);
    s.request.camera.view = camera_view_from_name(o.camera);
  } catch (const std::invalid_argument& e) {
    throw RenderInputError(std::string(e.what()) + ": choose one with --field / --camera");
  }
  s.request.field = o.field;
  if (!(o.alpha >= 0 && o.alpha <= 1)) throw RenderInputError("--alpha must lie between 0 and 1");
  if (!(o.fps > 0 && o.fps <= 240)) throw RenderInputError("--fps must lie in (0, 240]");
  s.request.alpha = o.alpha;
  s.request.camera.azimuth = o.azimuth_deg * kDegree;
  s.request.camera.elevation = o.elevation_deg * kDegree;
  if (!o.distance.empty()) {
    s.request.camera.distance = parse_length(o.distance);
    if (!(s.request.camera.distance > 0)) throw RenderInputError("--distance must be positive");
  }
  const bool needs_punch = s.request.camera.view == CameraView::along_punch;
  if (needs_punch && !result.punch_direction)
    throw RenderInputError("--camera along_punch: this run has no [punch] (no direction in "
                           "report.json); choose another camera");
  if (result.punch_direction) s.request.camera.punch_direction = *result.punch_direction;
}

// The parts shown, and that the run wrote the field, from its first frame.
void set_parts(const VtuFrame& first, const RenderOptions& o, RenderSetup& s) {
  s.request.styles = part_styles(first.topology.part_names, o.parts, o.translucent);
  try {
    field_values(first.topology, first.frame, field_info(o.field));
  } catch (const std::invalid_argument& e) {
    throw RenderInputError(std::string(e.what()) + ": the run did not write it");
  }
}

struct ScaleOptions {
  std::optional<double> threshold; // marked on the colour bar
  std::optional<std::pair<double, double>> range;
  ColormapKind kind = ColormapKind::viridis;
};

ScaleOptions scale_options(const ResultDir& result, const RenderOptions& o) {
  ScaleOptions so;
  if (!o.threshold.empty()) {
    so.threshold = plain_number(o.threshold);
    if (!so.threshold)
      throw RenderInputError("--threshold '" + o.threshold + "': expected a number");
  } else if (o.field == "max_principal_strain") {
    so.threshold = result.element_strain_threshold; // the maps show element strain
  }
  if (!o.range.empty()) {
    const std::size_t comma = o.range.find(',');
    const auto lo =
        comma == std::string::npos ? std::nullopt : plain_number(o.range.substr(0, comma));
    const auto hi =
        comma == std::string::npos ? std::nullopt : plain_number(o.range.substr(comma + 1));
    if (!lo || !hi || !(*hi > *lo))
      throw RenderInputError("--range '" + o.range + "': expected LOW,HIGH with LOW < HIGH (SI)");
    so.range = std::pair(*lo, *hi);
  }
  so.kind =
      o.colormap == "rainbow" ? ColormapKind::rainbow
      : o.colormap == "viridis"
          ? ColormapKind::viridis
          : throw RenderInputError("--colormap '" + o.colormap + "': choose viridis or rainbow");
  return so;
}

// Which frames are drawn: the montage's and the single image's (the peak of the field unless
// a time is asked), then read, with the first frame already read.
void choose_frames(const ResultDir& result, const RenderOptions& o, VtuFrame first,
                   RenderSetup& s) {
  if (!o.times.empty() && o.montage > 0)
    throw RenderInputError("give --montage N or --times, not both");
  if (o.animation && (!o.times.empty() || o.montage > 0 || o.section))
    throw RenderInputError(
        "--animation draws every frame: leave out --montage, --times, --section");
  const std::size_t n = result.frames.size();
  if (!o.times.empty()) {
    for (const std::string& t : o.times)
      s.montage_frames.push_back(result.frame_at(parse_seconds(t, "--times")));
  } else if (o.montage > 0) {
    const std::size_t count = std::min<std::size_t>(std::size_t(o.montage), n);
    for (std::size_t k = 0; k < count; ++k)
      s.montage_frames.push_back(count == 1 ? n - 1 : k * (n - 1) / (count - 1));
  }
  s.main_frame = !o.time.empty()             ? result.frame_at(parse_seconds(o.time, "--time"))
                 : !s.montage_frames.empty() ? s.montage_frames.back()
                 : o.animation               ? n - 1
                                             : peak_frame(result, s);
  s.frames.emplace(0, std::move(first));
  for (std::size_t i : s.montage_frames)
    if (!s.frames.count(i)) s.frames.emplace(i, result.read_frame(i));
  if (!s.frames.count(s.main_frame))
    s.frames.emplace(s.main_frame, result.read_frame(s.main_frame));
}

// --section: the plane through the field's peak, across the punch (or the view).
void place_section(const ResultDir& result, const RenderOptions& o, RenderSetup& s) {
  if (!o.section) return;
  const VtuFrame& main = s.frames.at(s.main_frame);
  const FieldPeak peak =
      field_peak(main.topology, main.frame, field_info(o.field), s.request.styles);
  if (!peak.found) throw RenderInputError("--section: no living element of the shown parts");
  const Camera c = scene_camera(main.topology, main.frame, s.request, s.width, s.height);
  const Vec3 normal = result.punch_direction ? *result.punch_direction : c.forward();
  s.request.section = SectionPlane{peak.where, normal};
}

// The colour scale (and, for a montage or an animation, one framing) over the frames drawn.
void set_scale(const ResultDir& result, const RenderOptions& o, const ScaleOptions& so,
               RenderSetup& s) {
  const VtuFrame& main = s.frames.at(s.main_frame);
  std::vector<const Frame*> scale_frames;
  std::vector<Frame> all; // the animation's scale spans every frame
  if (o.animation) {
    for (std::size_t i = 0; i < result.frames.size(); ++i)
      all.push_back(result.read_frame(i).frame);
    for (const Frame& f : all)
      scale_frames.push_back(&f);
  } else if (s.montage_frames.size() > 1) {
    for (std::size_t i : s.montage_frames)
      scale_frames.push_back(&s.frames.at(i).frame);
  } else {
    scale_frames.push_back(&main.frame);
  }
  if (o.animation || s.montage_frames.size() > 1) {
    std::vector<PartStyle> styles = s.request.styles;
    s.request.bounds = common_bounds(main.topology, scale_frames, styles);
  }
  s.scale = default_scale(main.topology, scale_frames, s.request, so.threshold, so.kind);
  if (so.range) s.scale.min = so.range->first, s.scale.max = so.range->second;
}

// Rings where the shown parts first eroded and the labels asked for, on a single image.
void place_markers(const RenderOptions& o, RenderSetup& s) {
  if (s.montage_frames.size() > 1 || o.animation) return;
  const VtuFrame& main = s.frames.at(s.main_frame);
  const std::vector<std::string>& names = main.topology.part_names;
  std::vector<std::string> short_names(names.size());
  for (std::size_t p = 0; p < names.size(); ++p)
    for (const std::string& pattern : o.labels)
      if (short_names[p].empty() && short_part_name(names[p], pattern) != names[p])
        short_names[p] = short_part_name(names[p], pattern);
  if (o.marks)
    s.request.markers = erosion_markers(main.topology, main.frame, s.request.styles, short_names);
  const Camera camera = scene_camera(main.topology, main.frame, s.request, s.width, s.height);
  for (const std::string& pattern : o.labels) {
    const std::vector<SceneMarker> named =
        part_name_markers(main.topology, main.frame, s.request.styles, pattern, camera);
    if (named.empty()) throw RenderInputError("--label " + pattern + ": no shown part matches");
    s.request.markers.insert(s.request.markers.end(), named.begin(), named.end());
  }
}

} // namespace

// Every option is checked, in this order, before anything is drawn.
RenderSetup prepare_render(const ResultDir& result, const RenderOptions& o) {
  RenderSetup s;
  set_view(result, o, s);
  VtuFrame first = result.read_frame(0);
  set_parts(first, o, s);
  const ScaleOptions so = scale_options(result, o);
  choose_frames(result, o, std::move(first), s);
  place_section(result, o, s);
  set_scale(result, o, so, s);
  place_markers(o, s);
  return s;
}

} // namespace blunt
