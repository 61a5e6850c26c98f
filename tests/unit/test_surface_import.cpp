// Organ import: read_surface (assimp), check_surface / require_closed_manifold, mesh_volume
// (Gmsh), scale_to_mass and the principal orientation, on a unit cube written by the test in OBJ
// and STL, broken variants of it, and the BodyParts3D liver when its file is there.
#include "model/core/error.hpp"
#include "model/io/msh_reader.hpp"
#include "model/io/surface_reader.hpp"
#include "model/mesh/surface_check.hpp"
#include "model/mesh/surface_transform.hpp"
#include "model/mesh/volume_mesher.hpp"
#include "tests/support/input_error.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <memory>
#include <omp.h>
#include <thread>

namespace blunt {
namespace {

// Unit cube [0,1]^3, vertex i = (bit 0, bit 1, bit 2) of i, 12 triangles, normals outward.
TriangleSurface unit_cube() {
  TriangleSurface s;
  for (int i = 0; i < 8; ++i)
    s.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    s.triangles.push_back({q[0], q[1], q[2]});
    s.triangles.push_back({q[0], q[2], q[3]});
  }
  return s;
}

std::string temp_path(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  return ::testing::TempDir() + "blunt_" + test->name() + "_" + name;
}

std::string write_obj(const TriangleSurface& s, const std::string& name) {
  const std::string path = temp_path(name);
  std::ofstream out(path);
  out.precision(17);
  for (const Vec3& v : s.vertices)
    out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : s.triangles)
    out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return path;
}

// ASCII STL: every facet repeats its vertices, as STL files do.
std::string write_stl(const TriangleSurface& s, const std::string& name) {
  const std::string path = temp_path(name);
  std::ofstream out(path);
  out.precision(17);
  out << "solid cube\n";
  for (const auto& t : s.triangles) {
    const Vec3 n = (s.vertices[t[1]] - s.vertices[t[0]])
                       .cross(s.vertices[t[2]] - s.vertices[t[0]])
                       .normalized();
    out << " facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n  outer loop\n";
    for (index_t v : t)
      out << "   vertex " << s.vertices[v].x() << ' ' << s.vertices[v].y() << ' '
          << s.vertices[v].z() << '\n';
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid cube\n";
  return path;
}

real tet_volume(const TetMesh& m, std::size_t e) {
  const auto& n = m.tets[e];
  const Vec3& a = m.nodes[n[0]];
  return (m.nodes[n[1]] - a).cross(m.nodes[n[2]] - a).dot(m.nodes[n[3]] - a) / 6;
}

real total_volume(const TetMesh& m) {
  real total = 0;
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    total += tet_volume(m, e);
  return total;
}

real min_tet_volume(const TetMesh& m) {
  real lowest = std::numeric_limits<real>::infinity();
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    lowest = std::min(lowest, tet_volume(m, e));
  return lowest;
}

using blunt::testing::input_error;

// An anatomy surface from the repository (cases/data/anatomy) or the shared data folder; empty
// when neither has it.
std::string anatomy_file(const std::string& name) {
  for (const char* dir : {"/cases/data/anatomy/", "/../shared/data/anatomy/"}) {
    const std::string path = std::string(BLUNT_SOURCE_DIR) + dir + name;
    if (std::filesystem::is_regular_file(path)) return path;
  }
  return "";
}

TEST(SurfaceImport, ObjCubeIsClosedWithUnitVolume) {
  const std::string path = write_obj(unit_cube(), "cube.obj");
  const TriangleSurface s = read_surface(path);
  EXPECT_EQ(s.vertices.size(), 8u);
  EXPECT_EQ(s.triangles.size(), 12u);
  const SurfaceReport r = check_surface(s);
  EXPECT_TRUE(r.closed_oriented());
  EXPECT_EQ(r.components, 1u);
  EXPECT_NEAR(r.signed_volume, 1.0, 1e-12);
  EXPECT_NEAR(r.area, 6.0, 1e-12);
  EXPECT_NO_THROW(require_closed_manifold(s, path));
}

TEST(SurfaceImport, StlCubeIsWeldedAndClosed) { // STL repeats every vertex per facet
  const std::string path = write_stl(unit_cube(), "cube.stl");
  const TriangleSurface s = read_surface(path);
  EXPECT_EQ(s.vertices.size(), 8u);
  EXPECT_EQ(s.triangles.size(), 12u);
  const SurfaceReport r = check_surface(s);
  EXPECT_TRUE(r.closed_oriented());
  EXPECT_NEAR(r.signed_volume, 1.0, 1e-12);
}

TEST(SurfaceImport, ScaleTurnsFileUnitsIntoMetres) {
  const TriangleSurface s = read_surface(write_obj(unit_cube(), "cube.obj"), 1e-3);
  EXPECT_NEAR(check_surface(s).signed_volume, 1e-9, 1e-21);
}

TEST(SurfaceImport, ReaderErrorsNameTheFile) {
  const std::string missing = temp_path("missing.obj");
  InputError e = input_error([&] { read_surface(missing); });
  EXPECT_EQ(e.where().file, missing);
  EXPECT_NE(e.problem().find("not found"), std::string::npos) << e.what();

  const std::string garbage = temp_path("garbage.stl");
  std::ofstream(garbage) << "this is not a surface\n";
  e = input_error([&] { read_surface(garbage); });
  EXPECT_EQ(e.where().file, garbage);
  EXPECT_NE(e.problem().find("assimp cannot read"), std::string::npos) << e.what();

  const std::string points = temp_path("points.obj"); // vertices, no faces
  std::ofstream(points) << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  e = input_error([&] { read_surface(points); });
  EXPECT_EQ(e.where().file, points);
  EXPECT_NE(std::string(e.what()).find(points), std::string::npos);

  e = input_error([&] { read_surface(write_obj(unit_cube(), "cube.obj"), -1); });
  EXPECT_NE(e.problem().find("scale"), std::string::npos) << e.what();
}

TEST(SurfaceCheck, OpenCubeNamesFileAndCount) {
  TriangleSurface s = unit_cube();
  s.triangles.pop_back();
  const std::string path = write_obj(s, "open.obj");
  const TriangleSurface read = read_surface(path);
  const SurfaceReport r = check_surface(read);
  EXPECT_EQ(r.boundary_edges, 3u);
  EXPECT_FALSE(r.closed_manifold());
  const InputError e = input_error([&] { require_closed_manifold(read, path); });
  EXPECT_EQ(e.where().file, path);
  EXPECT_NE(e.problem().find("3 open edges"), std::string::npos) << e.what();
  EXPECT_NE(e.problem().find(" near ("), std::string::npos) << e.what();
  EXPECT_NE(e.fix().find("-welded"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
}

TEST(SurfaceCheck, DuplicatedTriangleIsNonManifold) {
  TriangleSurface s = unit_cube();
  s.triangles.push_back(s.triangles[0]);
  const SurfaceReport r = check_surface(s);
  EXPECT_EQ(r.non_manifold_edges, 3u);
  EXPECT_EQ(r.boundary_edges, 0u);
  const InputError e = input_error([&] { require_closed_manifold(s, "dup.obj"); });
  EXPECT_EQ(e.where().file, "dup.obj");
  EXPECT_NE(e.problem().find("3 non-manifold edges"), std::string::npos) << e.what();
}

TEST(SurfaceCheck, DegenerateTrianglesAreFound) {
  TriangleSurface s = unit_cube();
  s.triangles.push_back({0, 0, 1}); // repeated vertex
  SurfaceReport r = check_surface(s);
  EXPECT_EQ(r.degenerate_triangles, 1u);
  EXPECT_EQ(r.boundary_edges, 0u); // its edges are not counted
  InputError e = input_error([&] { require_closed_manifold(s, "deg.obj"); });
  EXPECT_NE(e.problem().find("1 degenerate triangle "), std::string::npos) << e.what();

  // A zero-area sliver: split edge 0-1 at its midpoint and fill the gap with a flat triangle.
  s = unit_cube();
  s.vertices.emplace_back(0.5, 0, 0);
  s.triangles.push_back({0, 1, 8});
  r = check_surface(s);
  EXPECT_EQ(r.degenerate_triangles, 1u);
  e = input_error([&] { require_closed_manifold(s, "sliver.obj"); });
  EXPECT_NE(e.problem().find("degenerate"), std::string::npos) << e.what();
}

TEST(SurfaceCheck, FlippedTriangleIsInconsistent) {
  TriangleSurface s = unit_cube();
  std::swap(s.triangles[3][1], s.triangles[3][2]);
  const SurfaceReport r = check_surface(s);
  EXPECT_TRUE(r.closed_manifold());
  EXPECT_EQ(r.inconsistent_edges, 3u);
  const InputError e = input_error([&] { require_closed_manifold(s, "flip.obj"); });
  EXPECT_NE(e.problem().find("3 inconsistently oriented edges"), std::string::npos) << e.what();
  EXPECT_NE(e.fix().find("Re-Orient"), std::string::npos) << e.what();
  EXPECT_FALSE(orient_outward(s)); // nothing consistent to flip
}

TEST(SurfaceCheck, InwardCubeIsFlipped) {
  TriangleSurface s = unit_cube();
  for (auto& t : s.triangles)
    std::swap(t[1], t[2]);
  EXPECT_NEAR(check_surface(s).signed_volume, -1.0, 1e-12);
  EXPECT_NO_THROW(require_closed_manifold(s, "inward.obj"));
  EXPECT_TRUE(orient_outward(s));
  EXPECT_NEAR(check_surface(s).signed_volume, 1.0, 1e-12);
  EXPECT_FALSE(orient_outward(s)); // already outward
}

TEST(SurfaceCheck, TwoCubesAreTwoComponents) {
  TriangleSurface s = unit_cube();
  const TriangleSurface c = unit_cube();
  for (const Vec3& v : c.vertices)
    s.vertices.push_back(v + Vec3(2, 0, 0));
  for (const auto& t : c.triangles)
    s.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  const SurfaceReport r = check_surface(s);
  EXPECT_TRUE(r.closed_oriented());
  EXPECT_EQ(r.components, 2u);
  EXPECT_NEAR(r.signed_volume, 2.0, 1e-12);
  const InputError e = input_error([&] { mesh_volume(s, 0.5, "two.obj"); });
  EXPECT_NE(e.problem().find("2 separate pieces"), std::string::npos) << e.what();
}

TEST(VolumeMesher, CubeFillsUnitVolume) {
  const std::string path = write_obj(unit_cube(), "cube.obj");
  const TetMesh m = mesh_volume(read_surface(path), 0.25, path);
  std::printf("unit cube at h = 0.25: %zu nodes, %zu tets\n", m.nodes.size(), m.tets.size());
  EXPECT_GT(m.tets.size(), 100u);
  EXPECT_NEAR(total_volume(m), 1.0, 1e-9);
  EXPECT_GT(min_tet_volume(m), 0.0);
  for (const Vec3& p : m.nodes) { // the boundary stays on the cube's faces
    EXPECT_GE(p.minCoeff(), -1e-12);
    EXPECT_LE(p.maxCoeff(), 1 + 1e-12);
  }
}

TEST(VolumeMesher, InwardCubeGivesPositiveTets) {
  TriangleSurface s = unit_cube();
  for (auto& t : s.triangles)
    std::swap(t[1], t[2]);
  const TetMesh m = mesh_volume(s, 0.5, "inward.obj");
  EXPECT_NEAR(total_volume(m), 1.0, 1e-9);
  EXPECT_GT(min_tet_volume(m), 0.0);
}

TEST(VolumeMesher, HxtCubeFillsUnitVolume) {
  const TetMesh m = mesh_volume(unit_cube(), 0.25, "cube", TetAlgorithm::Hxt);
  EXPECT_GT(m.tets.size(), 100u);
  EXPECT_NEAR(total_volume(m), 1.0, 1e-9);
  EXPECT_GT(min_tet_volume(m), 0.0);
}

// Delaunay (the default) gives the same mesh again, whatever the heap looks like in between
// (Gmsh 4.8's HXT does not: it orders nodes by pointer).
TEST(VolumeMesher, SameInputSameMesh) {
  const TriangleSurface s = unit_cube();
  const TetMesh a = mesh_volume(s, 0.25, "cube");
  std::vector<std::unique_ptr<char[]>> clutter;
  for (int i = 0; i < 2000; ++i)
    clutter.emplace_back(new char[16 + (37 * i) % 300]);
  const TetMesh b = mesh_volume(s, 0.25, "cube");
  ASSERT_EQ(a.tets, b.tets);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    EXPECT_EQ(a.nodes[i], b.nodes[i]);
}

TEST(VolumeMesher, ErrorsNameTheSurface) {
  TriangleSurface open = unit_cube();
  open.triangles.pop_back();
  InputError e = input_error([&] { mesh_volume(open, 0.25, "open.stl"); });
  EXPECT_EQ(e.where().file, "open.stl");
  EXPECT_NE(e.problem().find("3 open edges"), std::string::npos) << e.what();
  e = input_error([&] { mesh_volume(unit_cube(), 0, "cube.stl"); });
  EXPECT_EQ(e.where().file, "cube.stl");
  EXPECT_NE(e.problem().find("element size"), std::string::npos) << e.what();
}

TEST(VolumeMesher, RestoresOpenMpThreadsAndSerializesWithMshReader) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(3);
  mesh_volume(unit_cube(), 0.5, "cube");
  EXPECT_EQ(omp_get_max_threads(), 3); // gmsh::initialize sets it to 1
  omp_set_num_threads(before);

  const std::string msh = std::string(BLUNT_SOURCE_DIR) + "/tests/data/cube_two_parts.msh";
  std::vector<std::size_t> tets(4, 0);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < tets.size(); ++i)
    threads.emplace_back([&, i] {
      tets[i] = i % 2 ? read_msh(msh).tets.size() : mesh_volume(unit_cube(), 0.5, "c").tets.size();
    });
  for (auto& t : threads)
    t.join();
  EXPECT_EQ(tets[1], 6u);
  EXPECT_EQ(tets[3], 6u);
  EXPECT_EQ(tets[0], tets[2]);
  EXPECT_GT(tets[0], 6u);
}

TEST(ScaleToMass, GivesTheExactMass) {
  TriangleSurface s = unit_cube();
  const real factor = scale_to_mass(s, 1040, 1.63, "cube");
  EXPECT_NEAR(factor * factor * factor, 1.63 / 1040, 1e-15);
  EXPECT_NEAR(1040 * check_surface(s).signed_volume, 1.63, 1e-12);
  // The centroid (0.5, 0.5, 0.5) stays put.
  Vec3 mean = Vec3::Zero();
  for (const Vec3& v : s.vertices)
    mean += v / 8;
  EXPECT_NEAR((mean - Vec3(0.5, 0.5, 0.5)).norm(), 0, 1e-15);

  TriangleSurface inward = unit_cube(); // either orientation
  for (auto& t : inward.triangles)
    std::swap(t[1], t[2]);
  scale_to_mass(inward, 1000, 2.0, "inward");
  EXPECT_NEAR(-1000 * check_surface(inward).signed_volume, 2.0, 1e-12);

  TriangleSurface open = unit_cube();
  open.triangles.pop_back();
  EXPECT_THROW(scale_to_mass(open, 1040, 1.63, "open"), InputError);
  EXPECT_THROW(scale_to_mass(s, -1, 1.63, "cube"), InputError);
  EXPECT_THROW(scale_to_mass(s, 1040, 0, "cube"), InputError);
}

// BodyParts3D liver (SOURCES.md: mm as stored, 1564.9 cm^3, 1.63 kg at 1040 kg/m^3).
// A 3 x 2 x 1 box turned by arbitrary angles is turned back by orient_principal: longest along
// x, thinnest along z (the box's extents exactly, about the same centroid), by a proper rotation.
TEST(PrincipalOrientation, TurnsATiltedBoxBackOntoItsBroadFace) {
  TriangleSurface box = unit_cube();
  for (Vec3& v : box.vertices)
    v = Vec3(3 * v.x(), 2 * v.y(), v.z()) + Vec3(5, -1, 2);
  // the box's shorter sides along x and y, and tilted: no world axis is one of its axes
  TriangleSurface turned = box;
  rotate_about_centroid(turned, Vec3(0.7, -0.4, 1.9));
  const Vec3 centroid = enclosed_solid(turned).centroid;
  const Mat3 R = principal_rotation(turned);
  EXPECT_NEAR((R * R.transpose() - Mat3::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1, 1e-12);
  orient_principal(turned);
  const BoundingBox b = bounding_box(turned.vertices);
  EXPECT_NEAR(b.max.x() - b.min.x(), 3, 1e-12);
  EXPECT_NEAR(b.max.y() - b.min.y(), 2, 1e-12);
  EXPECT_NEAR(b.max.z() - b.min.z(), 1, 1e-12);
  EXPECT_NEAR((enclosed_solid(turned).centroid - centroid).norm(), 0, 1e-12);
  EXPECT_NEAR(enclosed_solid(turned).volume, 6, 1e-12);
  // Fixed for a given surface: the same vertices give the same rotation, bit for bit.
  TriangleSurface again = box;
  rotate_about_centroid(again, Vec3(0.7, -0.4, 1.9));
  EXPECT_EQ(principal_rotation(again), R);
}

TEST(OrganImport, BodyParts3DLiverMeshesAt10mm) {
  const std::string path = anatomy_file("FMA7197_Liver-welded.obj");
  if (path.empty()) GTEST_SKIP() << "FMA7197_Liver-welded.obj not found";
  const TriangleSurface s = read_surface(path, 1e-3);
  EXPECT_EQ(s.vertices.size(), 1943u);
  EXPECT_EQ(s.triangles.size(), 3882u);
  const SurfaceReport r = check_surface(s);
  ASSERT_TRUE(r.closed_oriented()) << r.boundary_edges << " open, " << r.non_manifold_edges
                                   << " non-manifold, " << r.inconsistent_edges << " inconsistent";
  EXPECT_EQ(r.components, 1u);
  EXPECT_NEAR(r.signed_volume, 1564.9e-6, 0.1e-6);
  EXPECT_NEAR(1040 * r.signed_volume, 1.63, 0.005);

  const auto start = std::chrono::steady_clock::now();
  const TetMesh m = mesh_volume(s, 0.010, path);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const real volume = total_volume(m);
  std::printf("liver at 10 mm: %zu nodes, %zu tets, %.1f cm^3 (surface %.1f cm^3), %.2f s\n",
              m.nodes.size(), m.tets.size(), volume * 1e6, r.signed_volume * 1e6, seconds);
  EXPECT_GT(m.tets.size(), 2000u);
  EXPECT_LT(m.tets.size(), 20000u);
  EXPECT_GT(min_tet_volume(m), 0.0);
  EXPECT_NEAR(volume, r.signed_volume, 0.02 * r.signed_volume);
}

// The original BodyParts3D file repeats 22 positions along seams (open by index, SOURCES.md);
// read_surface welds by position, so it comes in as closed as the -welded copy.
TEST(OrganImport, BodyParts3DSeamsAreWeldedByTheReader) {
  const std::string path = anatomy_file("FMA7197_Liver.obj");
  if (path.empty()) GTEST_SKIP() << "FMA7197_Liver.obj not found";
  const TriangleSurface s = read_surface(path, 1e-3);
  EXPECT_EQ(s.vertices.size(), 1943u);
  EXPECT_TRUE(check_surface(s).closed_oriented());
}

} // namespace
} // namespace blunt
