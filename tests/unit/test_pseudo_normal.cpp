// The pseudo-normal inside test (model/contact/pseudo_normal.*) on a closed surface with concave
// edges and a concave vertex: an octahedron whose top vertex is pushed below its equator (a
// dimpled pyramid). Inside is known exactly: -1 + s <= z <= -0.5 + s / 2 with s = |x| + |y| <= 1.
// For points near the dimple (its four concave edges and its concave vertex), the test agrees
// with that everywhere, and the closest point is the surface's.
#include "model/contact/contact_surface.hpp"
#include "model/contact/kinematic_predictor.hpp"
#include "model/contact/nearest_face.hpp"
#include "model/contact/pseudo_normal.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace blunt {
namespace {

struct Dimple {
  ContactSurface surface;
  std::vector<Vec3> x;
  CandidateLists all_faces; // every face a candidate of slot 0
};

Dimple dimpled_octahedron() {
  Dimple d;
  d.x = {Vec3(1, 0, 0),  Vec3(0, 1, 0),  Vec3(-1, 0, 0),
         Vec3(0, -1, 0), Vec3(0, 0, -1), Vec3(0, 0, -0.5)};
  const index_t bottom = 4, top = 5;
  for (index_t i = 0; i < 4; ++i) {
    const index_t a = i, b = (i + 1) % 4;
    d.surface.faces.push_back({a, b, top});    // the dimple: normal up, out of the solid
    d.surface.faces.push_back({b, a, bottom}); // the pyramid below: normal down
  }
  for (index_t n = 0; n < 6; ++n)
    d.surface.nodes.push_back(n);
  index_surface_topology(d.surface); // node n is slot n
  d.all_faces.offsets = {0, static_cast<index_t>(d.surface.faces.size())};
  for (index_t f = 0; f < static_cast<index_t>(d.surface.faces.size()); ++f)
    d.all_faces.faces.push_back(f);
  return d;
}

bool inside_exactly(const Vec3& p) {
  const real s = std::abs(p.x()) + std::abs(p.y());
  return s <= 1 && p.z() >= -1 + s && p.z() <= -0.5 + 0.5 * s;
}

TEST(PseudoNormal, TellsInsideFromOutsideAtConcaveEdgesAndVertices) {
  const Dimple d = dimpled_octahedron();

  std::mt19937 rng(7);
  std::uniform_real_distribution<real> xy(-0.6, 0.6), dz(-0.08, 0.08);
  int points = 0, inside = 0;
  for (int i = 0; i < 4000; ++i) {
    // Near the dimple's surface, where its concave edges and vertex are.
    const real x = xy(rng), y = xy(rng);
    const Vec3 p(x, y, -0.5 + 0.5 * (std::abs(x) + std::abs(y)) + dz(rng));
    if (std::abs(x) + std::abs(y) > 0.9) continue;
    const NearestFace nf = nearest_face(p, -1, 0, d.all_faces, d.surface, d.x);
    ASSERT_GE(nf.face, 0);
    const SurfacePoint sp = closest_surface_point(p, nf.face, d.surface, d.x);
    EXPECT_EQ(sp.inside(p), inside_exactly(p)) << p.transpose();
    real nearest = 1e9; // over every face
    for (const auto& f : d.surface.faces)
      nearest = std::min(
          nearest, (closest_point_on_triangle(p, d.x[f[0]], d.x[f[1]], d.x[f[2]]) - p).norm());
    EXPECT_NEAR((sp.point - p).norm(), nearest, 1e-12);
    ++points;
    inside += inside_exactly(p) ? 1 : 0;
  }
  EXPECT_GT(points, 2000);
  EXPECT_GT(inside, points / 4); // both sides are sampled
  EXPECT_LT(inside, 3 * points / 4);
}

} // namespace
} // namespace blunt

namespace blunt {
namespace {

// judge_closest_point (contact/kinematic_predictor.hpp) on the dimpled octahedron with a depth
// limit of 0.2: a node far outside, judged by a face that is not its nearest (as a candidate
// list that does not reach its nearest face gives), is neither a contact nor a release unless
// the pair held it at the last step; a node just inside, by its nearest face, is a contact.
TEST(ClosestPointVerdict, AFarNodeJudgedByAFaceNotItsNearestIsNoContactAndNoRelease) {
  Dimple d = dimpled_octahedron();
  d.surface.face_depth_limit.assign(d.surface.faces.size(), 0.2);
  const Vec3 below(0, 0, -3); // 2 below the bottom vertex
  ASSERT_FALSE(inside_exactly(below));
  // Dimple face 0's closest point is the concave top vertex, whose pseudo-normal points up:
  // "inside", 2.5 deep - the premise.
  const SurfacePoint wrong = closest_surface_point(below, 0, d.surface, d.x);
  ASSERT_TRUE(wrong.inside(below));
  EXPECT_EQ(judge_closest_point(below, 0, -1, d.surface, d.x).verdict, ClosestPointVerdict::none);
  EXPECT_EQ(judge_closest_point(below, 0, 0, d.surface, d.x).verdict,
            ClosestPointVerdict::released);
  // Under the dimple, 0.03 below it: a contact at its nearest face, with the normal gap.
  const Vec3 just_inside(0.2, 0.2, -0.33);
  ASSERT_TRUE(inside_exactly(just_inside));
  const NearestFace nf = nearest_face(just_inside, -1, 0, d.all_faces, d.surface, d.x);
  const ClosestPointHit hit = judge_closest_point(just_inside, nf.face, -1, d.surface, d.x);
  EXPECT_EQ(hit.verdict, ClosestPointVerdict::contact);
  // The dimple over x, y > 0 is the plane z = -0.5 + (x + y) / 2: normal (1, 1, -2) / sqrt(6).
  EXPECT_NEAR(hit.gap, 0.03 * 2 / std::sqrt(6.0), 1e-12);
}

} // namespace
} // namespace blunt
