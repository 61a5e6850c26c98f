// blunt's VTU frames read back exactly as written (the inline encodings) or to their types'
// precision (the compressed default), the .pvd list, and clear refusals of files that are not
// blunt's.
#include "model/io/vtu_reader.hpp"
#include "model/io/vtu_writer.hpp"
#include "tests/render/box_mesh.hpp"
#include "tests/support/scratch_folder.hpp"

#include <cmath>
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

TEST(VtuReader, ReadsBackExactlyWhatTheWriterWroteInTheInlineEncodings) {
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

// The compressed frames: the points come back exactly, the displacement (so the reference
// geometry) and the other Float32 fields to single precision, the topology exactly; the stress
// tensor is left out when asked; and a field of one value takes a few bytes where the earlier
// writer spent eleven characters per value.
TEST(VtuReader, ReadsBackTheCompressedFramesToTheirPrecision) {
  const testing::ScratchFolder scratch("vtu_reader");
  const testing::BoxScene s = moved_box();
  const std::string path = (scratch.path / "z.vtu").string();
  write_vtu(path, s.topology, s.frame);
  {
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    EXPECT_NE(text.find("type=\"Float32\" Name=\"pressure\""), std::string::npos);
    EXPECT_NE(text.find("type=\"Float32\" Name=\"displacement\""), std::string::npos);
    EXPECT_NE(text.find("type=\"Float64\" Name=\"Points\""), std::string::npos);
  }
  const VtuFrame r = read_vtu(path);
  EXPECT_EQ(r.frame.time, s.frame.time);
  ASSERT_EQ(r.frame.positions.size(), s.frame.positions.size());
  for (std::size_t i = 0; i < s.frame.positions.size(); ++i) {
    EXPECT_EQ(r.frame.positions[i], s.frame.positions[i]);
    const Vec3 u = s.frame.positions[i] - s.topology.reference_positions[i];
    const Vec3 u_read = r.frame.positions[i] - r.topology.reference_positions[i];
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(u_read[k], static_cast<float>(u[k]), 1e-15);
      EXPECT_EQ(r.frame.velocities[i][k], static_cast<float>(s.frame.velocities[i][k]));
    }
  }
  EXPECT_EQ(r.topology.tets, s.topology.tets);
  EXPECT_EQ(r.topology.tet_part, s.topology.tet_part);
  const std::vector<real>& p0 = s.frame.element_fields.at("pressure");
  const std::vector<real>& p1 = r.frame.element_fields.at("pressure");
  ASSERT_EQ(p1.size(), p0.size());
  for (std::size_t e = 0; e < p0.size(); ++e) {
    EXPECT_EQ(p1[e], static_cast<float>(p0[e]));
    EXPECT_NEAR(p1[e], p0[e], 6e-8 * std::abs(p0[e]));
  }
  ASSERT_TRUE(r.frame.element_tensors.count("cauchy_stress"));
  EXPECT_EQ(r.frame.element_tensors.at("cauchy_stress")[0][5], 6.5);

  write_vtu(path, s.topology, s.frame, VtuOptions{VtuEncoding::zlib, false});
  EXPECT_FALSE(read_vtu(path).frame.element_tensors.count("cauchy_stress"));
}

TEST(VtuWriter, AUniformFieldCompressesToAFewHundredBytes) {
  const testing::ScratchFolder scratch("vtu_writer_size");
  testing::BoxScene s;
  testing::add_box(s, Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1), 12, 0, 0.0);
  const std::size_t m = s.topology.tets.size();
  ASSERT_GT(m, 10000u);
  const auto bytes = [&](VtuOptions o) {
    const fs::path p = scratch.path / "f.vtu";
    write_vtu(p.string(), s.topology, s.frame, o);
    return static_cast<double>(fs::file_size(p));
  };
  const double base = bytes({VtuEncoding::base64, true}), zlib = bytes({VtuEncoding::zlib, true});
  s.frame.element_fields["uniform"].assign(m, 1.0); // as "alive" is while nothing erodes
  const double base_alive = bytes({VtuEncoding::base64, true});
  const double zlib_alive = bytes({VtuEncoding::zlib, true});
  // base64 Float64: 8 bytes in 4/3 characters each; zlib: a run of one Float32 value.
  EXPECT_NEAR(base_alive - base, 8.0 * 4 / 3 * double(m), 0.01 * 8 * double(m));
  EXPECT_LT(zlib_alive - zlib, 0.05 * double(m)); // under 1/80 of its 4 m raw bytes, tag included
  EXPECT_LT(zlib, base / 4); // the mesh itself: Int32 and compressed against Int64 in base64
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
