// read_msh on small hand-written meshes in tests/data (MSH 4.1 and 2.2): node numbering, parts,
// node sets, units, and each input error the reader must diagnose.
#include "model/core/error.hpp"
#include "model/io/msh_reader.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <omp.h>
#include <thread>

namespace blunt {
namespace {

std::string data_file(const std::string& name) {
  return std::string(BLUNT_SOURCE_DIR) + "/tests/data/" + name;
}

real signed_volume(const ImportedMesh& m, std::size_t e) {
  const auto& n = m.tets[e];
  const Vec3& a = m.nodes[n[0]];
  return (m.nodes[n[1]] - a).cross(m.nodes[n[2]] - a).dot(m.nodes[n[3]] - a) / 6;
}

// Runs read_msh and returns the InputError it must throw.
InputError read_error(const std::string& path, real scale = 1.0) {
  try {
    read_msh(path, scale);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "read_msh(" << path << ") did not throw";
  return InputError({}, "", "");
}

TEST(MshReader, ReadsCubeWithTwoPartsAndNodeSets) {
  const ImportedMesh m = read_msh(data_file("cube_two_parts.msh"));
  ASSERT_EQ(m.nodes.size(), 8u);
  ASSERT_EQ(m.tets.size(), 6u);
  // Dense ids follow ascending node tags: tag 7 is the corner (1, 1, 1).
  EXPECT_EQ(m.nodes[0], Vec3(0, 0, 0));
  EXPECT_EQ(m.nodes[6], Vec3(1, 1, 1));
  real total = 0;
  for (std::size_t e = 0; e < m.tets.size(); ++e) {
    EXPECT_NEAR(signed_volume(m, e), 1.0 / 6, 1e-15);
    total += signed_volume(m, e);
  }
  EXPECT_NEAR(total, 1.0, 1e-14); // the six tets fill the unit cube

  ASSERT_EQ(m.groups, (std::vector<std::string>{"soft", "hard"}));
  EXPECT_EQ(m.tet_group, (std::vector<int>{0, 0, 0, 1, 1, 1}));

  ASSERT_EQ(m.node_sets.count("bottom"), 1u);
  const auto& bottom = m.node_sets.at("bottom");
  EXPECT_EQ(bottom.size(), 4u);
  for (index_t n : bottom)
    EXPECT_EQ(m.nodes[n].z(), 0.0);
  EXPECT_EQ(m.node_sets.at("tip"), (std::vector<index_t>{6}));
}

TEST(MshReader, ScalesCoordinatesToMetres) {
  const ImportedMesh m = read_msh(data_file("cube_two_parts.msh"), 0.001); // mm -> m
  EXPECT_EQ(m.nodes[6], Vec3(0.001, 0.001, 0.001));
  EXPECT_NEAR(signed_volume(m, 0), 1e-9 / 6, 1e-24);
}

TEST(MshReader, ReadsMsh22WithSparseTagsAndUngroupedTets) {
  const ImportedMesh m = read_msh(data_file("cube_msh22.msh"));
  ASSERT_EQ(m.nodes.size(), 8u); // tags 101..108 -> 0..7
  ASSERT_EQ(m.tets.size(), 6u);
  EXPECT_EQ(m.nodes[0], Vec3(0, 0, 0));
  EXPECT_EQ(m.nodes[7], Vec3(0, 1, 1));
  for (const auto& tet : m.tets)
    for (index_t n : tet)
      EXPECT_TRUE(n >= 0 && n < 8);
  // Physical volume 5 has no name; the other tets have physical tag 0, i.e. no group.
  ASSERT_EQ(m.groups, (std::vector<std::string>{"volume_5", ""}));
  EXPECT_EQ(m.tet_group, (std::vector<int>{0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(m.node_sets.at("bottom").size(), 4u);
}

TEST(MshReader, InvertedTetNamesElementAndVolume) {
  const std::string path = data_file("inverted_tet.msh");
  const InputError e = read_error(path);
  const std::string msg = e.what();
  EXPECT_EQ(e.where().file, path);
  EXPECT_EQ(e.where().key, "mesh.file");
  EXPECT_NE(msg.find("tetrahedron 42"), std::string::npos) << msg;
  EXPECT_NE(msg.find("inverted"), std::string::npos) << msg;
  EXPECT_NE(msg.find("-0.333333"), std::string::npos) << msg;
  EXPECT_NE(msg.find("swap two nodes"), std::string::npos) << msg;
}

TEST(MshReader, MissingFile) {
  const std::string path = data_file("no_such_mesh.msh");
  const InputError e = read_error(path);
  EXPECT_EQ(e.where().file, path);
  EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
}

TEST(MshReader, SurfaceMeshHasNoTetrahedra) {
  const InputError e = read_error(data_file("surface_only.msh"));
  EXPECT_NE(std::string(e.what()).find("no tetrahedra"), std::string::npos) << e.what();
}

TEST(MshReader, SecondOrderTetsAreRefused) {
  const InputError e = read_error(data_file("second_order_tet.msh"));
  EXPECT_NE(std::string(e.what()).find("only linear"), std::string::npos) << e.what();
}

TEST(MshReader, UnreadableFile) {
  const auto path = std::filesystem::path(testing::TempDir()) / "blunt_garbage.msh";
  std::ofstream(path) << "this is not a mesh\n";
  const InputError e = read_error(path.string());
  EXPECT_NE(std::string(e.what()).find("Gmsh cannot read"), std::string::npos) << e.what();
  std::filesystem::remove(path);
}

TEST(MshReader, NonPositiveScaleIsAnInputError) {
  const InputError e = read_error(data_file("cube_two_parts.msh"), 0.0);
  EXPECT_EQ(e.where().key, "mesh.scale");
}

TEST(MshReader, ReadsAgainAfterAnError) { // the Gmsh session was closed on the error path
  EXPECT_THROW(read_msh(data_file("inverted_tet.msh")), InputError);
  EXPECT_EQ(read_msh(data_file("cube_two_parts.msh")).tets.size(), 6u);
}

TEST(MshReader, RestoresOpenMpThreadCount) { // gmsh::initialize sets it to 1
  const int before = omp_get_max_threads();
  omp_set_num_threads(3);
  read_msh(data_file("cube_two_parts.msh"));
  EXPECT_EQ(omp_get_max_threads(), 3);
  omp_set_num_threads(before);
}

TEST(MshReader, ConcurrentReadsAreSerialized) {
  std::vector<std::size_t> counts(4, 0);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < counts.size(); ++i)
    threads.emplace_back([&, i] {
      counts[i] = read_msh(data_file(i % 2 ? "cube_two_parts.msh" : "cube_msh22.msh")).tets.size();
    });
  for (auto& t : threads)
    t.join();
  EXPECT_EQ(counts, (std::vector<std::size_t>{6, 6, 6, 6}));
}

} // namespace
} // namespace blunt
