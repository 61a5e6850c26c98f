// A field value's place on the colour map: linear from min (t = 0) to max (t = 1), clamped.
#pragma once

#include "render/colormap.hpp"

#include <optional>

namespace blunt {

struct ColorScale {
  double min = 0, max = 1;         // SI values at the ends of the bar
  std::optional<double> threshold; // SI, marked on the bar (the injury threshold)
  ColormapKind kind = ColormapKind::viridis;

  double fraction(double value) const { return max > min ? (value - min) / (max - min) : 0.5; }
  Rgb colour(double value) const { return colormap(kind, fraction(value)); }
};

} // namespace blunt
