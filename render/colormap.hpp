// Colour maps for strain and injury pictures: 8-bit sRGB, pure functions of their arguments.
#pragma once

namespace blunt {

struct Rgb {
  unsigned char r, g, b;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

// matplotlib's viridis (perceptually uniform, lightness rising monotonically, readable in grey
// and by colour-blind viewers). t is clamped to [0, 1]; NaN gives mid grey (128, 128, 128).
Rgb colormap_viridis(double t);

// Diverging map that makes the threshold visible: below it, blue (value <= 0) fading to white
// (just under the threshold); at or above it, red, darkening to dark red at twice the
// threshold and beyond. NaN gives mid grey. Throws std::invalid_argument unless threshold > 0.
Rgb colormap_injury(double value, double threshold);

// The rainbow LS-PrePost and ParaView users expect ("jet"-like, after LS-PrePost's default
// fringe): blue, cyan, green, yellow, red at t = 0, 1/4, 1/2, 3/4, 1, linear between. Not
// perceptually uniform (its yellow band looks like a boundary): an option, never the default.
// t is clamped to [0, 1]; NaN gives mid grey.
Rgb colormap_rainbow(double t);

enum class ColormapKind { viridis, rainbow };

// The map of that kind at t (clamped to [0, 1]; NaN: mid grey).
Rgb colormap(ColormapKind kind, double t);

} // namespace blunt
