// Built-in shapes (model/mesh/shape_mesher): volumes against the exact solids, nodes on or inside
// the exact surfaces, orientation (a tilted cylinder axis, a fist facing +y), determinism and
// errors; and the placement helpers of model/mesh/surface_transform.
#include "model/core/error.hpp"
#include "model/mesh/gmsh_tets.hpp"
#include "model/mesh/shape_mesher.hpp"
#include "model/mesh/surface_transform.hpp"
#include "tests/support/input_error.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>

namespace blunt {
namespace {

constexpr real pi = std::numbers::pi;

using blunt::testing::input_error;

real min_tet_volume(const TetMesh& m) {
  real lowest = std::numeric_limits<real>::infinity();
  for (const auto& n : m.tets) {
    const Vec3& a = m.nodes[n[0]];
    lowest =
        std::min(lowest, (m.nodes[n[1]] - a).cross(m.nodes[n[2]] - a).dot(m.nodes[n[3]] - a) / 6);
  }
  return lowest;
}

TEST(Shapes, TiltedCylinderFillsItsVolumeAlongItsAxis) {
  CylinderShape c;
  c.base_center = Vec3(0.1, -0.05, 0.2);
  c.axis = Vec3(1, 1, 2); // not normalized on purpose
  c.radius = 0.06;        // the 120 mm impactor
  c.height = 0.05;
  const real h = 0.015;
  const auto start = std::chrono::steady_clock::now();
  const TetMesh m = mesh_cylinder(c, h, "cylinder");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const real exact = pi * c.radius * c.radius * c.height;
  const real volume = mesh_volume_of(m);
  std::printf("cylinder r 60 mm, h 50 mm at 15 mm: %zu tets, volume %.4f %% of pi r^2 h, %.2f s\n",
              m.tets.size(), 100 * volume / exact, seconds);
  EXPECT_GT(min_tet_volume(m), 0.0);
  // Nodes on the exact surface, so the faceted (inscribed) solid is a little smaller.
  EXPECT_LT(volume, exact * (1 + 1e-9));
  EXPECT_GT(volume, 0.98 * exact);
  const Vec3 a = c.axis.normalized();
  real max_radial = 0, min_along = 1, max_along = -1;
  for (const Vec3& p : m.nodes) {
    const Vec3 r = p - c.base_center;
    const real along = r.dot(a);
    const real radial = (r - along * a).norm();
    EXPECT_LE(radial, c.radius + 1e-9);
    max_radial = std::max(max_radial, radial);
    min_along = std::min(min_along, along);
    max_along = std::max(max_along, along);
  }
  EXPECT_NEAR(max_radial, c.radius, 1e-9); // the mantle's nodes are on the cylinder
  EXPECT_NEAR(min_along, 0, 1e-9);         // the base disc at base_center
  EXPECT_NEAR(max_along, c.height, 1e-9);  // the top disc one height along the axis
}

TEST(Shapes, PlateVolumeIsExact) {
  const BoxShape b{Vec3(0.01, -0.02, 0.03), Vec3(0.15, 0.10, 0.01)};
  const TetMesh m = mesh_box(b, 0.02, "plate");
  EXPECT_NEAR(mesh_volume_of(m), b.size.prod(), 1e-9 * b.size.prod());
  EXPECT_GT(min_tet_volume(m), 0.0);
  const BoundingBox box = bounding_box(m.nodes);
  EXPECT_LT((box.min - (b.center - b.size / 2)).norm(), 1e-12);
  EXPECT_LT((box.max - (b.center + b.size / 2)).norm(), 1e-12);
}

TEST(Shapes, RoundedBoxVolumeFormula) {
  const Vec3 size(0.09, 0.1, 0.08);
  EXPECT_NEAR(rounded_box_volume(size, 0), size.prod(), 1e-18);
  // A cube of edge 2r rounded at r is the ball of radius r.
  EXPECT_NEAR(rounded_box_volume(Vec3::Constant(0.04), 0.02), 4.0 / 3 * pi * 8e-6, 1e-18);
  // Gmsh's OpenCASCADE volume of the filleted default fist (occ::getMass): 6.38006e-4 m^3.
  EXPECT_NEAR(rounded_box_volume(size, 0.02), 6.38006e-4, 1e-9);
}

TEST(Shapes, FistIsARoundedBoxWithItsKnuckleFaceFacingTheGivenWay) {
  FistShape f;
  f.center = Vec3(0.3, 0.2, 1.0);
  f.size = Vec3(0.09, 0.10, 0.08); // width, height, depth
  f.edge_radius = 0.02;
  f.facing = Vec3(0, 1, 0);
  const auto start = std::chrono::steady_clock::now();
  const TetMesh m = mesh_fist(f, 0.01, "fist");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const real exact = rounded_box_volume(f.size, f.edge_radius);
  const real volume = mesh_volume_of(m);
  std::printf("fist 90 x 100 x 80 mm, edges 20 mm, at 10 mm: %zu tets, volume %.3f %% of the "
              "rounded box, %.2f s\n",
              m.tets.size(), 100 * volume / exact, seconds);
  EXPECT_GT(min_tet_volume(m), 0.0);
  // Between the filleted solid's volume, which the inscribed facets cannot exceed, and a few
  // per cent less; always well below the unrounded box.
  EXPECT_LT(volume, exact * (1 + 1e-9));
  EXPECT_GT(volume, 0.97 * exact);
  EXPECT_LT(exact, 0.9 * f.size.prod());
  // Local frame: depth along facing (+y), height along world z, width = height x depth (-x).
  const Vec3 width_axis(-1, 0, 0), height_axis(0, 0, 1), depth_axis(0, 1, 0);
  const real half_diagonal = f.size.norm() / 2;
  real max_depth = -1, min_depth = 1, max_height = 0, max_width = 0;
  for (const Vec3& p : m.nodes) {
    const Vec3 r = p - f.center;
    EXPECT_LE(r.norm(), half_diagonal);
    const Vec3 local(r.dot(width_axis), r.dot(height_axis), r.dot(depth_axis));
    // Inside the rounded box: within edge_radius of the inner (size - 2r) box.
    const Vec3 core = f.size / 2 - Vec3::Constant(f.edge_radius);
    const Vec3 outside = (local.cwiseAbs() - core).cwiseMax(0);
    EXPECT_LE(outside.norm(), f.edge_radius + 1e-9);
    max_depth = std::max(max_depth, local.z());
    min_depth = std::min(min_depth, local.z());
    max_height = std::max(max_height, std::abs(local.y()));
    max_width = std::max(max_width, std::abs(local.x()));
  }
  EXPECT_NEAR(max_depth, f.size.z() / 2, 1e-9); // the knuckle face, towards +y
  EXPECT_NEAR(min_depth, -f.size.z() / 2, 1e-9);
  EXPECT_NEAR(max_height, f.size.y() / 2, 1e-9); // 100 mm along z
  EXPECT_NEAR(max_width, f.size.x() / 2, 1e-9);  // 90 mm along x
}

TEST(Shapes, VerticalFistTakesYAsItsHeight) {
  FistShape f;
  f.size = Vec3(0.06, 0.08, 0.05);
  f.edge_radius = 0.01;
  f.facing = Vec3(0, 0, -1); // striking downwards
  const BoundingBox box = bounding_box(mesh_fist(f, 0.015, "fist").nodes);
  const Vec3 extent = box.max - box.min;
  EXPECT_NEAR(extent.x(), 0.06, 1e-9); // width along y x (-z) = -x
  EXPECT_NEAR(extent.y(), 0.08, 1e-9); // height along y
  EXPECT_NEAR(extent.z(), 0.05, 1e-9); // depth along the facing
}

TEST(Shapes, SameShapeSameMesh) {
  const CylinderShape c{Vec3::Zero(), Vec3(0, 1, 0), 0.02, 0.03};
  const TetMesh a = mesh_cylinder(c, 0.01, "cylinder");
  const TetMesh b = mesh_cylinder(c, 0.01, "cylinder");
  ASSERT_EQ(a.tets, b.tets);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    EXPECT_EQ(a.nodes[i], b.nodes[i]);
}

TEST(Shapes, BadDimensionsNameTheShape) {
  InputError e = input_error([] { mesh_cylinder({Vec3::Zero(), Vec3::UnitZ(), 0, 1}, 0.1, "c"); });
  EXPECT_EQ(e.where().file, "c");
  EXPECT_NE(e.problem().find("radius"), std::string::npos) << e.what();
  e = input_error([] { mesh_cylinder({Vec3::Zero(), Vec3::Zero(), 1, 1}, 0.1, "c"); });
  EXPECT_NE(e.problem().find("axis"), std::string::npos) << e.what();
  e = input_error([] { mesh_box({Vec3::Zero(), Vec3(1, 1, 1)}, -1, "p"); });
  EXPECT_NE(e.problem().find("element size"), std::string::npos) << e.what();
  e = input_error([] {
    mesh_fist({Vec3::Zero(), Vec3(0.09, 0.1, 0.08), 0.04, -Vec3::UnitX()}, 0.01, "f");
  });
  EXPECT_NE(e.problem().find("does not fit"), std::string::npos) << e.what();
}

TEST(SurfaceTransform, RotationIsAboutXThenYThenZ) {
  const Mat3 R = xyz_rotation(Vec3(pi / 2, pi / 2, 0));
  // x: untouched by Rx, then Ry(90) takes it to -z.
  EXPECT_LT((R * Vec3::UnitX() - Vec3(0, 0, -1)).norm(), 1e-15);
  // y: Rx(90) takes it to z, then Ry(90) to x.
  EXPECT_LT((R * Vec3::UnitY() - Vec3(1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((xyz_rotation(Vec3(0, 0, pi / 2)) * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-15);
}

TEST(SurfaceTransform, ScaleToVolumeAndBottomCenter) {
  TetMesh m;
  m.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  m.tets = {{0, 1, 2, 3}};
  const real factor = scale_to_volume(m, 8.0 / 6);
  EXPECT_NEAR(factor, 2, 1e-15);
  EXPECT_NEAR(mesh_volume_of(m), 8.0 / 6, 1e-14);
  // The centroid (1/4, 1/4, 1/4) stayed put.
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : m.nodes)
    mean += p / 4;
  EXPECT_LT((mean - Vec3::Constant(0.25)).norm(), 1e-15);
  place_bottom_center(m, Vec3(5, 6, 7));
  EXPECT_LT((bounding_box(m.nodes).bottom_center() - Vec3(5, 6, 7)).norm(), 1e-15);
}

} // namespace
} // namespace blunt
