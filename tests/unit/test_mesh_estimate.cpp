// The element estimate made before meshing, against Gmsh's actual meshes; and the Gmsh session
// that never asks a question on the terminal.
#include "model/build/element_budget.hpp"
#include "model/io/gmsh_session.hpp"
#include "model/materials/law_registry.hpp"
#include "model/mesh/mesh_estimate.hpp"
#include "model/mesh/shape_mesher.hpp"
#include "tests/support/input_error.hpp"

#include <gmsh.h>
#include <gtest/gtest.h>

namespace blunt {
namespace {

ShapeSource shape_source(std::variant<CylinderShape, BoxShape, FistShape, SphereShape> shape,
                         real element_size) {
  ShapeSource s;
  s.shape = shape;
  s.element_size = element_size;
  return s;
}

// Fine meshes are the ones a limit is for: there the estimate must be close, on curved and flat
// solids alike (the calibration in mesh_estimate.cpp: 0.55 to 0.57 regular tetrahedra).
TEST(MeshEstimate, FineGmshMeshesAreEstimatedWithinFifteenPercent) {
  SphereShape sphere;
  sphere.radius = 0.05;
  FistShape fist;
  fist.size = {0.09, 0.1, 0.08};
  fist.edge_radius = 0.02;
  const real h = 0.005;
  const double sphere_tets = static_cast<double>(mesh_sphere(sphere, h, "sphere").tets.size());
  const double fist_tets = static_cast<double>(mesh_fist(fist, h, "fist").tets.size());
  const double sphere_estimate = estimated_gmsh_tets(shape_volume(shape_source(sphere, h)), h);
  const double fist_estimate = estimated_gmsh_tets(shape_volume(shape_source(fist, h)), h);
  EXPECT_NEAR(sphere_estimate / sphere_tets, 1, 0.15) << sphere_tets;
  EXPECT_NEAR(fist_estimate / fist_tets, 1, 0.15) << fist_tets;
}

TEST(MeshEstimate, TetrahedraGrowAsTheCubeOfTheInverseElementSize) {
  EXPECT_NEAR(estimated_gmsh_tets(1e-3, 0.001) / estimated_gmsh_tets(1e-3, 0.002), 8, 1e-9);
  BlockSource block;
  block.divisions = {10, 20, 30};
  EXPECT_EQ(block_tets(block), 36000);
}

TEST(MeshEstimate, ShapeDimensionsOutsideMillimetresToMetresAreRefused) {
  SphereShape sphere;
  sphere.radius = 1e27;
  const InputError e =
      testing::input_error([&] { check_shape_dimensions(shape_source(sphere, 0.005), "sphere"); });
  EXPECT_EQ(e.where().key, "radius");
  EXPECT_NE(e.problem().find("1e+27 m"), std::string::npos) << e.problem();
  sphere.radius = 0.05;
  const InputError tiny =
      testing::input_error([&] { check_shape_dimensions(shape_source(sphere, 1e-9), "sphere"); });
  EXPECT_EQ(tiny.where().key, "element_size");
  sphere.radius = std::numeric_limits<real>::infinity();
  EXPECT_EQ(
      testing::input_error([&] { check_shape_dimensions(shape_source(sphere, 0.005), "sphere"); })
          .where()
          .key,
      "radius");
}

// A 10 mm x 100 m x 10 mm plate kept Gmsh's Delaunay busy for minutes; 1000:1 passes.
TEST(MeshEstimate, ShapesMoreElongatedThanAThousandToOneAreRefused) {
  BoxShape plate;
  plate.size = {0.01, 100, 0.01};
  const InputError e =
      testing::input_error([&] { check_shape_dimensions(shape_source(plate, 0.005), "plate"); });
  EXPECT_EQ(e.where().key, "size");
  EXPECT_NE(e.problem().find("more elongated than the 1000:1"), std::string::npos) << e.problem();
  plate.size = {0.01, 10, 0.01};
  check_shape_dimensions(shape_source(plate, 0.005), "plate");
  CylinderShape rod;
  rod.radius = 0.001;
  rod.height = 3;
  EXPECT_EQ(
      testing::input_error([&] { check_shape_dimensions(shape_source(rod, 0.001), "cylinder"); })
          .where()
          .key,
      "height");
}

// Measured: a 600k-tet elastic block peaks at 605 bytes per tetrahedron more than a 75k one.
TEST(MeshEstimate, MemoryPerTetrahedronIsNearTheMeasuredPeak) {
  Material elastic;
  elastic.law = make_law("elastic", 7850, {{"E", 210e9}, {"nu", 0.3}}, {});
  EXPECT_NEAR(bytes_per_tet(elastic), 605, 0.15 * 605);
  Material rigid; // no law: topology only
  EXPECT_LT(bytes_per_tet(rigid), 0.2 * bytes_per_tet(elastic));
}

// Gmsh's Msg::GetAnswer reads stdin unless General.NoPopup is set: an unattended run must never
// wait for an answer.
TEST(GmshSessionOptions, NeverAsksAQuestion) {
  GmshSession session;
  double no_popup = 0;
  gmsh::option::getNumber("General.NoPopup", no_popup);
  EXPECT_EQ(no_popup, 1);
}

} // namespace
} // namespace blunt
