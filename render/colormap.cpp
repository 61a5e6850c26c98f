// Anchors: every 16th entry, plus 248 and the last, of matplotlib's 256-entry _viridis_data
// table (mpl-colormaps by Nathaniel J. Smith, Stefan van der Walt and Eric Firing, CC0); entry
// i sits at t = i / 255. Linear interpolation between them stays within about two 8-bit steps
// of the full table (checked by hand where the channels bend most: red near entry 150, blue
// near its minimum at entry 243, which is why 248 is an anchor).
#include "render/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace blunt {
namespace {

struct Anchor {
  int index; // position in the 256-entry table
  double r, g, b;
};

constexpr std::array<Anchor, 18> kViridis = {{
    {0, 0.267004, 0.004874, 0.329415},
    {16, 0.282327, 0.094955, 0.417331},
    {32, 0.278826, 0.175490, 0.483397},
    {48, 0.258965, 0.251537, 0.524736},
    {64, 0.229739, 0.322361, 0.545706},
    {80, 0.199430, 0.387607, 0.554642},
    {96, 0.172719, 0.448791, 0.557885},
    {112, 0.149039, 0.508051, 0.557250},
    {128, 0.127568, 0.566949, 0.550556},
    {144, 0.120638, 0.625828, 0.533488},
    {160, 0.157851, 0.683765, 0.501686},
    {176, 0.246070, 0.738910, 0.452024},
    {192, 0.369214, 0.788888, 0.382914},
    {208, 0.515992, 0.831158, 0.294279},
    {224, 0.678489, 0.863742, 0.189503},
    {240, 0.845561, 0.887322, 0.099702},
    {248, 0.926106, 0.897330, 0.104071},
    {255, 0.993248, 0.906157, 0.143936},
}};

constexpr Rgb kNanGrey{128, 128, 128};

unsigned char to_byte(double unit) {
  return static_cast<unsigned char>(std::lround(std::clamp(unit, 0.0, 1.0) * 255.0));
}

Rgb lerp(Rgb a, Rgb b, double s) {
  auto mix = [s](unsigned char x, unsigned char y) {
    return static_cast<unsigned char>(std::lround(x + s * (y - x)));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

} // namespace

Rgb colormap_viridis(double t) {
  if (std::isnan(t)) return kNanGrey;
  const double x = std::clamp(t, 0.0, 1.0) * 255.0;
  std::size_t hi = 1;
  while (hi + 1 < kViridis.size() && kViridis[hi].index < x)
    ++hi;
  const Anchor& a = kViridis[hi - 1];
  const Anchor& b = kViridis[hi];
  const double s = std::clamp((x - a.index) / (b.index - a.index), 0.0, 1.0);
  return {to_byte(a.r + s * (b.r - a.r)), to_byte(a.g + s * (b.g - a.g)),
          to_byte(a.b + s * (b.b - a.b))};
}

Rgb colormap_injury(double value, double threshold) {
  if (!(std::isfinite(threshold) && threshold > 0))
    throw std::invalid_argument("colormap_injury: threshold must be a positive number");
  if (std::isnan(value)) return kNanGrey;
  constexpr Rgb kBlue{33, 102, 172}, kWhite{247, 247, 247}, kRed{215, 25, 28}, kDarkRed{103, 0, 13};
  if (value < threshold) return lerp(kBlue, kWhite, std::clamp(value / threshold, 0.0, 1.0));
  return lerp(kRed, kDarkRed, std::clamp(value / threshold - 1.0, 0.0, 1.0));
}

Rgb colormap_rainbow(double t) {
  if (std::isnan(t)) return kNanGrey;
  constexpr std::array<Rgb, 5> kStops = {
      {{0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}}};
  const double x = std::clamp(t, 0.0, 1.0) * 4.0;
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(x), 3);
  return lerp(kStops[i], kStops[i + 1], x - static_cast<double>(i));
}

Rgb colormap(ColormapKind kind, double t) {
  return kind == ColormapKind::rainbow ? colormap_rainbow(t) : colormap_viridis(t);
}

} // namespace blunt
