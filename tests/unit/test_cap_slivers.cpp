// remove_cap_slivers (model/mesh/cap_slivers.hpp): a flat tetrahedron capping a fold of the
// boundary goes, a well-shaped cap and the tets of a structured block stay, and the mesh is
// never emptied.
#include "model/mesh/cap_slivers.hpp"

#include <gtest/gtest.h>

namespace blunt {
namespace {

real volume(const TetMesh& m) {
  real v = 0;
  for (const auto& t : m.tets) {
    const Vec3& a = m.nodes[t[0]];
    v += std::abs((m.nodes[t[1]] - a).cross(m.nodes[t[2]] - a).dot(m.nodes[t[3]] - a)) / 6;
  }
  return v;
}

// Two tets under the surface p0 p1 p2 + p1 p3 p2, a valley along p1-p2 when p3 is raised by h,
// and the cap (p0, p1, p2, p3) filling the valley: its inner faces are the two surface
// triangles, its two other faces are on the boundary. Its altitude over longest edge is about
// h / 2.
TetMesh capped_valley(real h) {
  TetMesh m;
  m.nodes = {Vec3(0.5, 0.5, -1), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, h)};
  m.tets = {{0, 1, 2, 3}, {0, 2, 4, 3}, {1, 2, 3, 4}};
  return m;
}

TEST(CapSliversTest, AFlatCapOverAFoldIsRemovedAndTheVolumeLosesOnlyIt) {
  TetMesh m = capped_valley(0.02);
  const real before = volume(m);
  EXPECT_EQ(remove_cap_slivers(m), 1);
  ASSERT_EQ(m.tets.size(), 2u);
  EXPECT_EQ(m.nodes.size(), 5u); // p3 is still a corner of the body
  // The cap's volume: base triangle p0 p1 p2 (area 1/2) times its height h over 3.
  EXPECT_NEAR(before - volume(m), 0.5 * 0.02 / 3, 1e-12);
}

TEST(CapSliversTest, AWellShapedCapIsKept) {
  TetMesh m = capped_valley(0.6);
  EXPECT_EQ(remove_cap_slivers(m), 0);
  EXPECT_EQ(m.tets.size(), 3u);
}

TEST(CapSliversTest, AStructuredBlockLosesNothing) {
  TetMesh m = generate_block(Vec3::Zero(), Vec3(0.03, 0.02, 0.01), {3, 2, 1});
  const size_t tets = m.tets.size();
  EXPECT_EQ(remove_cap_slivers(m), 0);
  EXPECT_EQ(m.tets.size(), tets);
}

TEST(CapSliversTest, TheLastTetrahedronIsNeverRemovedAndUnusedNodesGo) {
  TetMesh m;
  m.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0.01), Vec3(5, 5, 5)};
  m.tets = {{0, 1, 2, 3}}; // a lone sliver: all four faces on the boundary
  EXPECT_EQ(remove_cap_slivers(m), 0);
  EXPECT_EQ(m.tets.size(), 1u);
  // Two lone slivers sharing nothing: one goes, its nodes with it, the other stays.
  TetMesh two;
  two.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0.01),
               Vec3(3, 0, 0), Vec3(4, 0, 0), Vec3(3, 1, 0), Vec3(4, 1, 0.01)};
  two.tets = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  EXPECT_EQ(remove_cap_slivers(two), 1);
  ASSERT_EQ(two.tets.size(), 1u);
  EXPECT_EQ(two.nodes.size(), 4u);
  EXPECT_EQ(two.nodes[two.tets[0][1]], Vec3(4, 0, 0));
}

} // namespace
} // namespace blunt
