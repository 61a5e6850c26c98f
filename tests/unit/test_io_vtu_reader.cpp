// blunt's VTU frames read back exactly as written (both encodings), the .pvd list, and clear
// refusals of files that are not blunt's.
#include "model/io/vtu_reader.hpp"
#include "model/io/vtu_writer.hpp"
#include "tests/render/box_mesh.hpp"
#include "tests/support/scratch_folder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

testing::BoxScene moved_box() {
  testing::BoxScene s;
  testing::add_box(s, Vec3(0, 0, 0), Vec3(0.1, 0.2, 0.3), 2, 0, 0.25);
  testing::add_box(s, Vec3(0.2, 0, 0), Vec3(0.3, 0.1, 0.1), 1, 1, 0.5);
  s.frame.time = 1.25e-3;
  for (std::size_t i = 0; i < s.frame.positions.size(); ++i) {
    s.frame.positions[i] += Vec3(1e-3 * i, -2e-4, 1.0 / 3.0 * 1e-3);
    s.frame.velocities.push_back(Vec3(0.1 * i, 1.0 / 7.0, -2));
  }
  s.frame.element_fields["pressure"].assign(s.topology.tets.size(), 0);
  for (std::size_t e = 0; e < s.topology.tets.size(); ++e)
    s.frame.element_fields["pressure"][e] = 1000.0 / (e + 1);
  s.frame.element_tensors["cauchy_stress"].assign(s.topology.tets.size(), {1, 2, 3, 4, 5, 6.5});
  return s;
}

TEST(VtuReader, ReadsBackExactlyWhatTheWriterWroteInBothEncodings) {
  const testing::ScratchFolder scratch("vtu_reader");
  const testing::BoxScene s = moved_box();
  for (VtuEncoding enc : {VtuEncoding::base64, VtuEncoding::ascii}) {
    const std::string path =
        (scratch.path / (enc == VtuEncoding::ascii ? "a.vtu" : "b.vtu")).string();
    write_vtu(path, s.topology, s.frame, enc);
    const VtuFrame r = read_vtu(path);
    EXPECT_EQ(r.frame.time, s.frame.time);
    ASSERT_EQ(r.frame.positions.size(), s.frame.positions.size());
    for (std::size_t i = 0; i < s.frame.positions.size(); ++i) {
      EXPECT_EQ(r.frame.positions[i], s.frame.positions[i]);
      EXPECT_EQ(r.frame.velocities[i], s.frame.velocities[i]);
      // reference = points - displacement: equal to within the rounding of one subtraction.
      EXPECT_NEAR((r.topology.reference_positions[i] - s.topology.reference_positions[i]).norm(), 0,
                  1e-15);
    }
    EXPECT_EQ(r.topology.tets, s.topology.tets);
    EXPECT_EQ(r.topology.tet_part, s.topology.tet_part);
    EXPECT_EQ(r.frame.element_fields, s.frame.element_fields);
    EXPECT_EQ(r.frame.element_tensors, s.frame.element_tensors);
  }
}

TEST(VtuReader, ReadsThePvdTimesAndFiles) {
  const testing::ScratchFolder scratch("vtu_reader");
  const fs::path dir = scratch.path / "pvd";
  fs::create_directories(dir);
  PvdWriter pvd(dir.string(), "frames");
  pvd.add(0.0, "frame_0000.vtu");
  pvd.add(1.0 / 3.0, "frame_0001.vtu");
  const std::vector<PvdEntry> e = read_pvd(pvd.path());
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[1].time, 1.0 / 3.0);
  EXPECT_EQ(e[1].file, "frame_0001.vtu");
}

TEST(VtuReader, RefusesMissingTruncatedAndForeignFilesNamingThem) {
  const testing::ScratchFolder scratch("vtu_reader");
  EXPECT_THROW(read_vtu((scratch.path / "none.vtu").string()), VtuReadError);
  const testing::BoxScene s = moved_box();
  const std::string path = (scratch.path / "t.vtu").string();
  write_vtu(path, s.topology, s.frame);
  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  {
    std::ofstream out(path, std::ios::trunc);
    out << text.substr(0, text.size() / 2);
  }
  try {
    read_vtu(path);
    FAIL() << "a truncated file was read";
  } catch (const VtuReadError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  {
    std::ofstream out(path, std::ios::trunc);
    out << "<?xml version=\"1.0\"?><VTKFile type=\"PolyData\"></VTKFile>";
  }
  EXPECT_THROW(read_vtu(path), VtuReadError);
}

} // namespace
} // namespace blunt
