// Pixel tests of the headless renderer (OSMesa, no display): colours, colour bar, silhouette
// size, translucency, erosion, the section's cut face and byte-identical PNGs.
#include "render/png_file.hpp"
#include "render/strain_map.hpp"
#include "tests/render/box_mesh.hpp"

#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using testing::add_box;
using testing::BoxScene;

constexpr double kPi = 3.14159265358979323846;

Rgb pixel(const cv::Mat& image, cv::Point2d at) {
  const cv::Vec3b p = image.at<cv::Vec3b>(int(at.y), int(at.x));
  return {p[2], p[1], p[0]};
}

void expect_near(Rgb got, Rgb want, int tolerance, const std::string& what) {
  EXPECT_NEAR(got.r, want.r, tolerance) << what;
  EXPECT_NEAR(got.g, want.g, tolerance) << what;
  EXPECT_NEAR(got.b, want.b, tolerance) << what;
}

std::size_t drawn_pixels(const cv::Mat& image) {
  std::size_t n = 0;
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c)
      if (image.at<cv::Vec3b>(r, c) != cv::Vec3b(255, 255, 255)) ++n;
  return n;
}

// A 10 cm cube centred on the origin.
BoxScene cube(double value) {
  BoxScene s;
  add_box(s, Vec3(-0.05, -0.05, -0.05), Vec3(0.05, 0.05, 0.05), 6, 0, value);
  return s;
}

class RenderWithoutDisplay : public ::testing::Test {
protected:
  void SetUp() override { unsetenv("DISPLAY"); }
};

TEST_F(RenderWithoutDisplay, AUniformFieldShowsTheColormapColourAtTheProjectedCentre) {
  const BoxScene s = cube(0.37);
  for (CameraView view : {CameraView::anterior, CameraView::right_lateral, CameraView::superior}) {
    SceneRequest request;
    request.camera.view = view;
    OffscreenRenderer renderer(320, 240);
    const ColorScale scale{0.0, 1.0, std::nullopt, ColormapKind::viridis};
    const cv::Mat image = draw_scene(renderer, s.topology, s.frame, request, scale);
    const Camera camera = scene_camera(s.topology, s.frame, request, 320, 240);
    // The face towards the eye is lit head-on: intensity 0.3 + 0.7 * 1 = 1.
    expect_near(pixel(image, project_to_pixel(camera, 320, 240, Vec3::Zero())),
                colormap_viridis(0.37), 1, camera_view_name(view));
  }
}

TEST_F(RenderWithoutDisplay, ColourBarPixelsAtFractionFAreTheColormapAtF) {
  const BoxScene s = cube(0.5);
  for (ColormapKind kind : {ColormapKind::viridis, ColormapKind::rainbow}) {
    const ColorScale scale{0.0, 2.0, std::nullopt, kind};
    const cv::Mat image =
        strain_map_figure(s.topology, s.frame, SceneRequest{}, scale, 800, 600, "t");
    const FigureLayout layout = figure_layout(800, 600);
    for (double f : {0.0, 0.1, 0.25, 0.5, 0.62, 0.9, 1.0}) {
      const int row =
          layout.bar.y + layout.bar.height - 1 - int(std::lround(f * (layout.bar.height - 1)));
      const double exact = colorbar_fraction(layout.bar, row);
      EXPECT_NEAR(exact, f, 0.5 / (layout.bar.height - 1) + 1e-12); // half a row
      const Rgb got = pixel(image, cv::Point2d(layout.bar.x + layout.bar.width / 2.0, row));
      expect_near(got, colormap(kind, f), 1, "f = " + std::to_string(f));
    }
  }
}

TEST_F(RenderWithoutDisplay, ACubeSeenFaceOnCoversItsProjectedArea) {
  const BoxScene s = cube(0.5);
  SceneRequest request;
  request.camera.distance = 0.6; // m from the centre: the front face is 0.55 m away
  const int width = 640, height = 480;
  OffscreenRenderer renderer(width, height);
  const ColorScale scale{0.0, 1.0, std::nullopt, ColormapKind::viridis};
  const cv::Mat image = draw_scene(renderer, s.topology, s.frame, request, scale);
  const double focal = (height / 2.0) / std::tan(15.0 * kPi / 180.0); // 30 deg vertical view
  const double side = focal * 0.1 / 0.55;
  EXPECT_NEAR(double(drawn_pixels(image)), side * side, 0.1 * side * side);
}

// Framing: what is shown fills the view, not its bounding sphere. A bar four times as long as
// it is thick, seen side-on in a 3:2 view, spans 90 % of the width (the sphere's disc gave 60 %),
// centred.
TEST_F(RenderWithoutDisplay, TheShownPartsFillTheViewNotTheirBoundingSphere) {
  BoxScene s;
  add_box(s, Vec3(0.1, -0.05, -0.05), Vec3(0.5, 0.05, 0.05), 4, 0, 0.5);
  const int width = 600, height = 400;
  OffscreenRenderer renderer(width, height);
  const ColorScale scale{0.0, 1.0, std::nullopt, ColormapKind::viridis};
  const cv::Mat image = draw_scene(renderer, s.topology, s.frame, SceneRequest{}, scale);
  int left = width, right = -1;
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c)
      if (image.at<cv::Vec3b>(r, c) != cv::Vec3b(255, 255, 255)) {
        left = std::min(left, c);
        right = std::max(right, c);
      }
  EXPECT_GT(right - left + 1, 0.85 * width);
  EXPECT_LT(right - left + 1, 0.95 * width);
  EXPECT_NEAR(0.5 * (left + right), 0.5 * width, 0.02 * width);
}

TEST_F(RenderWithoutDisplay, ATranslucentPartOverAnOpaqueOneBlendsByItsOpacity) {
  BoxScene s;
  add_box(s, Vec3(-0.03, -0.08, -0.03), Vec3(0.03, -0.06, 0.03), 4, 0, 0.0); // in front
  add_box(s, Vec3(-0.05, -0.05, -0.05), Vec3(0.05, 0.05, 0.05), 4, 1, 1.0);  // behind
  SceneRequest request;
  request.styles = {PartStyle::translucent, PartStyle::opaque};
  request.alpha = 0.3;
  OffscreenRenderer renderer(320, 240);
  const ColorScale scale{0.0, 1.0, std::nullopt, ColormapKind::viridis};
  const cv::Mat image = draw_scene(renderer, s.topology, s.frame, request, scale);
  const Camera camera = scene_camera(s.topology, s.frame, request, 320, 240);
  const Rgb front = colormap_viridis(0.0), back = colormap_viridis(1.0);
  const double a = 77.0 / 255.0; // 0.3 as the 8-bit alpha the renderer sends
  auto mix = [a](unsigned char f, unsigned char b) {
    return static_cast<unsigned char>(std::lround(a * f + (1 - a) * b));
  };
  // One layer only: the translucent box's back faces are culled.
  expect_near(pixel(image, project_to_pixel(camera, 320, 240, Vec3(0, -0.08, 0))),
              {mix(front.r, back.r), mix(front.g, back.g), mix(front.b, back.b)}, 2, "blend");
  // Hidden, it leaves the opaque colour; opaque, its own.
  request.styles = {PartStyle::hidden, PartStyle::opaque};
  const cv::Mat hidden = draw_scene(renderer, s.topology, s.frame, request, scale);
  expect_near(pixel(hidden, project_to_pixel(camera, 320, 240, Vec3(0, -0.08, 0))), back, 1,
              "hidden");
}

TEST_F(RenderWithoutDisplay, ErodedElementsAreNotDrawn) {
  BoxScene s = cube(0.5);
  SceneRequest request;
  request.camera.distance = 0.6;
  request.bounds = std::pair<Vec3, double>(Vec3::Zero(), 0.0866);
  OffscreenRenderer renderer(320, 240);
  const ColorScale scale{0.0, 1.0, std::nullopt, ColormapKind::viridis};
  const double whole =
      double(drawn_pixels(draw_scene(renderer, s.topology, s.frame, request, scale)));
  // Erode the elements of the subject's right half (x < 0): the silhouette halves.
  auto& alive = s.frame.element_fields["alive"];
  for (std::size_t e = 0; e < s.topology.tets.size(); ++e) {
    double x = 0;
    for (index_t n : s.topology.tets[e])
      x += s.frame.positions[n].x() / 4;
    if (x < 0) alive[e] = 0;
  }
  const double half =
      double(drawn_pixels(draw_scene(renderer, s.topology, s.frame, request, scale)));
  EXPECT_NEAR(half / whole, 0.5, 0.05);
  std::fill(alive.begin(), alive.end(), 0.0);
  EXPECT_EQ(drawn_pixels(draw_scene(renderer, s.topology, s.frame, request, scale)), 0u);
}

TEST_F(RenderWithoutDisplay, ASectionShowsTheCutFaceAndNotWhatLiesBeforeIt) {
  // Value 0 in the front half (y < 0), 1 behind it; a cut at y = 3 mm, viewed along +y.
  BoxScene s = cube(0.0);
  auto& v = s.frame.element_fields["max_principal_strain"];
  for (std::size_t e = 0; e < s.topology.tets.size(); ++e) {
    double y = 0;
    for (index_t n : s.topology.tets[e])
      y += s.frame.positions[n].y() / 4;
    v[e] = y > 0 ? 1.0 : 0.0;
  }
  SceneRequest request;
  request.section = SectionPlane{Vec3(0, 0.003, 0), Vec3::UnitY()};
  OffscreenRenderer renderer(320, 240);
  const ColorScale scale{0.0, 1.0, std::nullopt, ColormapKind::viridis};
  const cv::Mat image = draw_scene(renderer, s.topology, s.frame, request, scale);
  const Camera camera = scene_camera(s.topology, s.frame, request, 320, 240);
  EXPECT_NEAR(camera.forward().dot(Vec3::UnitY()), 1.0, 1e-12);
  expect_near(pixel(image, project_to_pixel(camera, 320, 240, Vec3(0.01, 0.003, 0.01))),
              colormap_viridis(1.0), 1, "cut face");
  // Without the cut, the front face (value 0) is what the eye sees.
  request.section.reset();
  request.camera.view = CameraView::anterior;
  const cv::Mat whole = draw_scene(renderer, s.topology, s.frame, request, scale);
  const Camera front = scene_camera(s.topology, s.frame, request, 320, 240);
  expect_near(pixel(whole, project_to_pixel(front, 320, 240, Vec3::Zero())), colormap_viridis(0.0),
              1, "front face");
}

TEST_F(RenderWithoutDisplay, TheSameInputGivesTheSamePngBytes) {
  const BoxScene s = cube(0.42);
  SceneRequest request;
  request.camera.view = CameraView::free;
  request.camera.azimuth = 0.6;
  request.camera.elevation = 0.3;
  const ColorScale scale{0.0, 1.0, 0.3, ColormapKind::viridis};
  const auto first =
      encode_png(strain_map_figure(s.topology, s.frame, request, scale, 480, 360, ""));
  const auto second =
      encode_png(strain_map_figure(s.topology, s.frame, request, scale, 480, 360, ""));
  ASSERT_GT(first.size(), 1000u);
  EXPECT_EQ(first, second);
}

} // namespace
} // namespace blunt
