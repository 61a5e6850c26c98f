// Marks over a strain map: the ring where a part first eroded, with its time, and part names by
// what a pattern's '*' stands for, drawn where the camera puts those points.
#include "render/markers.hpp"
#include "render/offscreen_gl.hpp"
#include "render/strain_map.hpp"
#include "tests/render/box_mesh.hpp"

#include <gtest/gtest.h>

namespace blunt {
namespace {

using testing::add_box;
using testing::BoxScene;

// Two boxes side by side along x, parts "rib_R5_cortical" and "rib_R6_cortical"; in R6, element
// 7 eroded at 10.6 ms and element 3 at 12.0 ms.
BoxScene two_ribs() {
  BoxScene s;
  add_box(s, Vec3(-0.06, -0.02, -0.02), Vec3(-0.02, 0.02, 0.02), 2, 0, 0.005, "plastic_strain");
  add_box(s, Vec3(0.02, -0.02, -0.02), Vec3(0.06, 0.02, 0.02), 2, 1, 0.005, "plastic_strain");
  s.topology.part_names = {"rib_R5_cortical", "rib_R6_cortical"};
  const std::size_t first_r6 = 48; // 2 x 2 x 2 cubes of 6 tets each in R5
  auto& alive = s.frame.element_fields["alive"];
  auto& when = s.frame.element_fields["erosion_time"];
  when.assign(alive.size(), -1);
  alive[first_r6 + 3] = 0, when[first_r6 + 3] = 12.0e-3;
  alive[first_r6 + 7] = 0, when[first_r6 + 7] = 10.6e-3;
  return s;
}

Vec3 centroid(const BoxScene& s, std::size_t tet) {
  Vec3 c = Vec3::Zero();
  for (const index_t n : s.topology.tets[tet])
    c += 0.25 * s.frame.positions[static_cast<std::size_t>(n)];
  return c;
}

TEST(Markers, ShortNamesAreWhatThePatternsStarStandsFor) {
  EXPECT_EQ(short_part_name("rib_R6_cortical", "rib_*_cortical"), "R6");
  EXPECT_EQ(short_part_name("rib_R6_trabecular", "rib_*_cortical"), "rib_R6_trabecular");
  EXPECT_EQ(short_part_name("liver", "liver"), "liver");
  EXPECT_EQ(short_part_name("rib_L12_cortical", "rib_*"), "L12_cortical");
}

TEST(Markers, APartThatErodedIsMarkedWhereItsFirstElementWentWithTheTime) {
  const BoxScene s = two_ribs();
  const std::vector<SceneMarker> marks = erosion_markers(s.topology, s.frame, {}, {"R5", "R6"});
  ASSERT_EQ(marks.size(), 1u); // R5 lost nothing
  EXPECT_EQ(marks[0].text, "R6 broke at 10.6 ms");
  EXPECT_TRUE(marks[0].ring);
  EXPECT_LT((marks[0].where - centroid(s, 48 + 7)).norm(), 1e-12);
  // Hidden, it is not marked; without erosion times, it is marked as eroded.
  EXPECT_TRUE(erosion_markers(s.topology, s.frame, {PartStyle::opaque, PartStyle::hidden}).empty());
  BoxScene untimed = two_ribs();
  untimed.frame.element_fields.erase("erosion_time");
  EXPECT_EQ(erosion_markers(untimed.topology, untimed.frame, {}).at(0).text,
            "rib_R6_cortical eroded");
}

TEST(Markers, ARingAndANameAreDrawnWhereTheCameraPutsTheirPoints) {
  const BoxScene s = two_ribs();
  SceneRequest request;
  request.field = "plastic_strain";
  const ColorScale scale{0.0, 0.02, std::nullopt, ColormapKind::viridis};
  const int width = 900, height = 600;
  const FigureLayout layout = figure_layout(width, height);
  const Camera camera =
      scene_camera(s.topology, s.frame, request, layout.view.width, layout.view.height);
  const cv::Mat plain = strain_map_figure(s.topology, s.frame, request, scale, width, height, "t");
  request.markers = erosion_markers(s.topology, s.frame, {}, {"R5", "R6"});
  const std::vector<SceneMarker> names =
      part_name_markers(s.topology, s.frame, {}, "rib_*_cortical", camera);
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names[0].text, "R5");
  EXPECT_FALSE(names[0].ring);
  request.markers.insert(request.markers.end(), names.begin(), names.end());
  const cv::Mat marked = strain_map_figure(s.topology, s.frame, request, scale, width, height, "t");

  // The ring: black pixels at its radius around the projected centroid, none at its centre
  // that the plain figure lacks.
  const cv::Point2d at =
      project_to_pixel(camera, layout.view.width, layout.view.height, request.markers[0].where);
  const cv::Point centre(layout.view.x + int(at.x), layout.view.y + int(at.y));
  const int radius = std::max(4, int(layout.view.height * 0.018));
  int dark_on_ring = 0;
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * 3.14159265358979 * k / 16;
    const cv::Vec3b p = marked.at<cv::Vec3b>(centre.y + int(std::lround(radius * std::sin(a))),
                                             centre.x + int(std::lround(radius * std::cos(a))));
    dark_on_ring += p[0] < 80 && p[1] < 80 && p[2] < 80;
  }
  EXPECT_GE(dark_on_ring, 12);
  EXPECT_EQ(marked.at<cv::Vec3b>(centre), plain.at<cv::Vec3b>(centre));
  // The name of R5: dark text on a white box around its anchor, which the plain figure lacks.
  const cv::Point2d r5 =
      project_to_pixel(camera, layout.view.width, layout.view.height, names[0].where);
  const cv::Rect around(layout.view.x + int(r5.x) - 30, layout.view.y + int(r5.y) - 15, 60, 30);
  int changed_dark = 0;
  for (int r = around.y; r < around.y + around.height; ++r)
    for (int c = around.x; c < around.x + around.width; ++c) {
      const cv::Vec3b p = marked.at<cv::Vec3b>(r, c);
      changed_dark += p != plain.at<cv::Vec3b>(r, c) && p[0] < 100 && p[1] < 100 && p[2] < 100;
    }
  EXPECT_GT(changed_dark, 20);
}

// Looking down -z at the two ribs with an opaque plate over R6 only (a layer of skin): R6's ring
// is drawn thin and grey, with no black pixel on it, and R5's stays black; its name, under the
// plate, is left out. Without the plate, R6's ring is black as R5's.
TEST(Markers, AMarkUnderAnOpaqueSurfaceIsDrawnAsHidden) {
  BoxScene s = two_ribs();
  add_box(s, Vec3(0.015, -0.025, 0.03), Vec3(0.065, 0.025, 0.035), 1, 2, 0.0, "plastic_strain");
  s.topology.part_names.push_back("skin");
  s.frame.element_fields["erosion_time"].resize(s.topology.tets.size(), -1);
  SceneRequest request;
  request.field = "plastic_strain";
  request.camera.view = CameraView::along_punch;
  request.camera.punch_direction = Vec3(0, 0, -1);
  const ColorScale scale{0.0, 0.02, std::nullopt, ColormapKind::viridis};
  const int width = 900, height = 600;
  const FigureLayout layout = figure_layout(width, height);
  const Camera camera =
      scene_camera(s.topology, s.frame, request, layout.view.width, layout.view.height);
  std::vector<SceneMarker> marks = erosion_markers(s.topology, s.frame, {}, {"R5", "R6"});
  // R5 has no eroded element: give it one, so that both ribs have a ring.
  ASSERT_EQ(marks.size(), 1u);
  SceneMarker r5 = marks[0];
  r5.where.x() -= 0.08;
  r5.text = "R5 broke";
  marks.push_back(r5);
  const std::vector<SceneMarker> names =
      part_name_markers(s.topology, s.frame, {}, "rib_*_cortical", camera);
  ASSERT_EQ(names.size(), 2u);
  request.markers = marks;
  request.markers.push_back(names[1]); // R6's name, under the plate
  SceneRequest bare = request;
  bare.markers.clear();
  const cv::Mat plain = strain_map_figure(s.topology, s.frame, bare, scale, width, height, "t");
  const cv::Mat marked = strain_map_figure(s.topology, s.frame, request, scale, width, height, "t");

  const int radius = std::max(4, int(layout.view.height * 0.018));
  auto ring = [&](const Vec3& where, int& black, int& grey) {
    const cv::Point2d at = project_to_pixel(camera, layout.view.width, layout.view.height, where);
    const cv::Point centre(layout.view.x + int(at.x), layout.view.y + int(at.y));
    black = grey = 0;
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * 3.14159265358979 * k / 16;
      const cv::Vec3b p = marked.at<cv::Vec3b>(centre.y + int(std::lround(radius * std::sin(a))),
                                               centre.x + int(std::lround(radius * std::cos(a))));
      black += p[0] < 60 && p[1] < 60 && p[2] < 60;
      grey += std::abs(p[0] - p[2]) < 30 && p[0] > 70 && p[0] < 200;
    }
  };
  int black = 0, grey = 0;
  ring(marks[0].where, black, grey); // R6, under the plate
  EXPECT_EQ(black, 0);
  EXPECT_GE(grey, 8);
  ring(marks[1].where, black, grey); // R5, in the open
  EXPECT_GE(black, 12);
  // R6's name under the plate: nothing drawn about its anchor.
  const cv::Point2d name =
      project_to_pixel(camera, layout.view.width, layout.view.height, names[1].where);
  const cv::Rect around(layout.view.x + int(name.x) - 10, layout.view.y + int(name.y) - 6, 20, 12);
  int changed = 0;
  for (int r = around.y; r < around.y + around.height; ++r)
    for (int c = around.x; c < around.x + around.width; ++c)
      changed += marked.at<cv::Vec3b>(r, c) != plain.at<cv::Vec3b>(r, c);
  EXPECT_EQ(changed, 0);
}

} // namespace
} // namespace blunt
