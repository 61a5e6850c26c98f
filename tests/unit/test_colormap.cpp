// Colour maps: viridis endpoints and lightness, clamping, and the injury map's threshold split.
#include "render/colormap.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>

namespace blunt {
namespace {

// Relative luminance of an 8-bit sRGB colour (IEC 61966-2-1 decoding, Rec. 709 weights).
double luminance(Rgb c) {
  auto linear = [](unsigned char v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
}

TEST(Colormap, ViridisEndpointsAreTheTableEndpoints) {
  // matplotlib's first and last entries, (0.267004, 0.004874, 0.329415) and
  // (0.993248, 0.906157, 0.143936), i.e. #440154 and #fde725.
  EXPECT_EQ(colormap_viridis(0.0), (Rgb{68, 1, 84}));
  EXPECT_EQ(colormap_viridis(1.0), (Rgb{253, 231, 37}));
  // Entry 128 is an anchor: (0.127568, 0.566949, 0.550556).
  EXPECT_EQ(colormap_viridis(128.0 / 255.0), (Rgb{33, 145, 140}));
}

TEST(Colormap, ViridisLuminanceRisesMonotonically) {
  // Steps of 1/128: eight per anchor interval, yet coarse enough that the rise (about 0.007
  // per step) dwarfs 8-bit rounding noise. At finer steps a falling channel (red, in the first
  // half) that rounds down one code value can lower the luminance by up to 4e-4.
  double previous = luminance(colormap_viridis(0.0));
  for (int i = 1; i <= 128; ++i) {
    const double now = luminance(colormap_viridis(i / 128.0));
    EXPECT_GT(now, previous) << "t = " << i / 128.0;
    previous = now;
  }
  EXPECT_GT(luminance(colormap_viridis(1.0)), 10 * luminance(colormap_viridis(0.0)));
}

TEST(Colormap, ViridisClampsAndMarksNaN) {
  EXPECT_EQ(colormap_viridis(-3.0), colormap_viridis(0.0));
  EXPECT_EQ(colormap_viridis(7.0), colormap_viridis(1.0));
  EXPECT_EQ(colormap_viridis(std::numeric_limits<double>::infinity()), colormap_viridis(1.0));
  EXPECT_EQ(colormap_viridis(std::nan("")), (Rgb{128, 128, 128}));
}

TEST(Colormap, InjuryMapSplitsAtThreshold) {
  const double threshold = 0.3;
  for (int i = 0; i < 300; ++i) { // below: blue to white, never red-dominant
    const Rgb c = colormap_injury(i * 0.001, threshold);
    EXPECT_LE(c.r, c.b) << "value " << i * 0.001;
  }
  const Rgb just_below = colormap_injury(threshold * (1 - 1e-9), threshold);
  EXPECT_GE(just_below.r, 240); // near white
  EXPECT_GE(just_below.g, 240);
  for (int i = 0; i <= 600; ++i) { // at and above: red
    const Rgb c = colormap_injury(threshold + i * 0.001, threshold);
    EXPECT_GT(c.r, 2 * c.g) << "value " << threshold + i * 0.001;
    EXPECT_GT(c.r, 2 * c.b) << "value " << threshold + i * 0.001;
  }
  EXPECT_EQ(colormap_injury(0.0, threshold), colormap_injury(-1.0, threshold)); // clamped
  EXPECT_GT(colormap_injury(0.0, threshold).b, 150);
  EXPECT_EQ(colormap_injury(2 * threshold, threshold), colormap_injury(50.0, threshold));
  EXPECT_GT(colormap_injury(threshold, threshold).r, colormap_injury(50.0, threshold).r);
}

TEST(Colormap, InjuryMapNeedsPositiveThreshold) {
  EXPECT_THROW(colormap_injury(0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(colormap_injury(0.1, -1.0), std::invalid_argument);
  EXPECT_THROW(colormap_injury(0.1, std::nan("")), std::invalid_argument);
  EXPECT_EQ(colormap_injury(std::nan(""), 0.3), (Rgb{128, 128, 128}));
}

} // namespace
} // namespace blunt
