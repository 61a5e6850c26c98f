// The geometric rules of the penalty contact's detection (model/contact/closest_point.hpp,
// release_count.hpp, contact_surface.cpp): a node is behind a face only over it, never beside it;
// a node beside the face that held it is not released however far behind its plane; and a
// sliver's face accepts the depth its neighbours' size allows, not its own flatness.
#include "model/contact/contact_surface.hpp"
#include "model/contact/release_count.hpp"

#include <gtest/gtest.h>

namespace blunt {
namespace {

const Vec3 a(0, 0, 0), b(0.01, 0, 0), c(0, 0.01, 0); // a 10 mm face, normal +z

TEST(ContactGeometry, ANodeIsOverAFaceOnlyWhereItsFootPointIsOnIt) {
  EXPECT_TRUE(over_face(project_onto_triangle(Vec3(0.002, 0.002, -0.001), a, b, c)));
  // Just past an edge (a tenth of the face at most): a node sunk in at a concave edge.
  EXPECT_TRUE(over_face(project_onto_triangle(Vec3(-0.0005, 0.003, -0.001), a, b, c)));
  // Beside the face, 3 mm behind its plane but 20 mm from it: no penetration.
  const TriangleProjection beside = project_onto_triangle(Vec3(0.025, 0.015, -0.003), a, b, c);
  EXPECT_LT(beside.signed_distance, 0);
  EXPECT_FALSE(over_face(beside));
  // A degenerate face is over nothing.
  EXPECT_FALSE(over_face(project_onto_triangle(Vec3(0, 0, -1e-3), a, b, 2 * b)));
}

ContactSurface one_face_surface(real depth_limit) {
  ContactSurface s;
  s.faces = {{0, 1, 2}};
  s.face_depth_limit = {depth_limit};
  return s;
}

TEST(ContactGeometry, ANodeBesideTheFaceThatHeldItIsNotReleased) {
  const ContactSurface s = one_face_surface(0.002);
  const std::vector<Vec3> x{a, b, c};
  // Held by face 0 last step, now nearest to no face: behind the plane by 3 mm (over the
  // limit) but beside the face, so it has not gone through it.
  EXPECT_FALSE(is_released(0, Vec3(0.025, 0.015, -0.003), -1, 0, s, x));
  // Over the face and 3 mm behind it: through.
  EXPECT_TRUE(is_released(0, Vec3(0.002, 0.002, -0.003), -1, 0, s, x));
  EXPECT_FALSE(is_released(0, Vec3(0.002, 0.002, -0.001), -1, 0, s, x));
}

// One tet: a 10 mm base face and an apex 0.3 mm above its middle (a flat cap, altitude/edge
// 0.03). Its smallest altitude, 0.3 mm, would let a node 0.15 mm deep through; the limit is a
// quarter of the longest edge (14.1 mm) instead.
TEST(ContactGeometry, ASliversFacesAcceptAQuarterOfTheirLongestEdge) {
  ContactSurface s;
  s.tets = {{0, 1, 2, 3}};
  const std::vector<Vec3> x{a, c, b, Vec3(0.0033, 0.0033, 0.0003)};
  extract_boundary(s, {});
  compute_penalty_data(s, x, {});
  ASSERT_EQ(s.faces.size(), 4u);
  for (size_t f = 0; f < s.faces.size(); ++f) {
    EXPECT_GE(s.face_depth_limit[f], 0.25 * s.face_size[f] * (1 - 1e-12));
    EXPECT_GT(s.face_depth_limit[f], 0.5 * 0.0003 * 2);
  }
  // A well-shaped tet keeps half its smallest altitude: the regular tet of edge 10 mm,
  // altitude 8.165 mm.
  ContactSurface r;
  r.tets = {{0, 1, 2, 3}};
  const real e = 0.01;
  const std::vector<Vec3> xr{Vec3(0, 0, 0), Vec3(e, 0, 0), Vec3(e / 2, e * std::sqrt(3.0) / 2, 0),
                             Vec3(e / 2, e * std::sqrt(3.0) / 6, e * std::sqrt(2.0 / 3.0))};
  extract_boundary(r, {});
  compute_penalty_data(r, xr, {});
  for (const real limit : r.face_depth_limit)
    EXPECT_NEAR(limit, 0.5 * e * std::sqrt(2.0 / 3.0), 1e-12);
}

} // namespace
} // namespace blunt
