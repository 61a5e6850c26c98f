// Gmsh errors during meshing come back as exceptions blunt can catch, never as an abort.
#include "model/io/gmsh_session.hpp"
#include "model/mesh/gmsh_tets.hpp"

#include <gmsh.h>
#include <gtest/gtest.h>

namespace blunt {
namespace {

// A 10 mm x 1e27 m x 10 mm box: Gmsh 4.8 fails on its faces ("Identical points in
// triangulation") inside the OpenMP region that meshes surfaces, where a thrown error cannot
// be caught and used to end blunt with exit 134. (blunt refuses such a shape before Gmsh; this
// checks the second line of defence on its own.)
TEST(GmshErrors, AnErrorInsideParallelSurfaceMeshingIsThrownAfterwards) {
  GmshSession session;
  gmsh::model::add("absurd");
  gmsh::model::occ::addBox(-0.005, -5e26, -0.005, 0.01, 1e27, 0.01);
  gmsh::model::occ::synchronize();
  set_tet_mesh_options(0.005, TetAlgorithm::Delaunay);
  try {
    generate_tet_mesh();
    ADD_FAILURE() << "no error thrown";
  } catch (const std::string& error) {
    EXPECT_NE(error.find("Identical points"), std::string::npos) << error;
  }
  double abort_on_error = 0;
  gmsh::option::getNumber("General.AbortOnError", abort_on_error);
  EXPECT_EQ(abort_on_error, 2) << "errors outside meshing must throw again";
}

} // namespace
} // namespace blunt
