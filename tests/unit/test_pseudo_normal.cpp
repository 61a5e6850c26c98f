// The pseudo-normal inside test (model/contact/pseudo_normal.*) on a closed surface with concave
// edges and a concave vertex: an octahedron whose top vertex is pushed below its equator (a
// dimpled pyramid). Inside is known exactly: -1 + s <= z <= -0.5 + s / 2 with s = |x| + |y| <= 1.
// For points near the dimple (its four concave edges and its concave vertex), the test agrees
// with that everywhere, and the closest point is the surface's.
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
  d.surface.face_slots = d.surface.faces; // node n is slot n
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
  const SurfaceFans fans = surface_fans(d.surface);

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
    const SurfacePoint sp = closest_surface_point(p, nf.face, d.surface, fans, d.x);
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
