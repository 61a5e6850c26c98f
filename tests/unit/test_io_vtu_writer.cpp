// write_vtu and PvdWriter: the files are read back as text (and base64 decoded) and checked
// against the frame that was written.
#include "model/io/vtu_writer.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <system_error>

namespace blunt {
namespace {

namespace fs = std::filesystem;

// A fresh directory for one test, removed again when the test ends.
class ScratchDir {
public:
  explicit ScratchDir(const std::string& name)
      : path_(fs::path(testing::TempDir()) / ("blunt_vtu_" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Two tets sharing a face; nodes move by (0.1 i, 0, 0), velocities (0, i, 0).
struct Sample {
  FrameTopology topo;
  Frame frame;
  Sample() {
    topo.reference_positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    topo.tets = {{0, 1, 2, 3}, {2, 1, 4, 3}};
    topo.tet_part = {0, 1};
    topo.part_names = {"liver", "rib"};
    frame.time = 0.25;
    for (std::size_t i = 0; i < 5; ++i) {
      frame.positions.push_back(topo.reference_positions[i] + Vec3(0.1 * i, 0, 0));
      frame.velocities.push_back(Vec3(0, static_cast<real>(i), 0));
    }
    frame.element_fields["von_mises"] = {1.5e3, 2.25e4};
    frame.element_fields["a<b"] = {0, 1};
    frame.element_tensors["cauchy_stress"] = {{{1, 2, 3, 4, 5, 6}}, {{7, 8, 9, 10, 11, 12}}};
  }
};

// Text between the '>' closing <DataArray ... Name="name" ...> and the next </DataArray>.
std::string array_body(const std::string& xml, const std::string& name) {
  const auto at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return "";
  const auto begin = xml.find('>', at) + 1;
  return xml.substr(begin, xml.find("</DataArray>", begin) - begin);
}

std::vector<double> ascii_values(const std::string& body) {
  std::istringstream in(body);
  std::vector<double> v;
  for (double x; in >> x;)
    v.push_back(x);
  return v;
}

std::vector<unsigned char> base64_decode(const std::string& text) {
  static const std::string kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  unsigned bits = 0;
  int count = 0;
  for (char c : text) {
    const auto pos = kAlphabet.find(c);
    if (pos == std::string::npos) continue; // whitespace and '=' padding
    bits = (bits << 6) | static_cast<unsigned>(pos);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<unsigned char>((bits >> count) & 0xFF));
    }
  }
  return out;
}

TEST(VtuWriter, AsciiFileHoldsEveryArrayWithItsValues) {
  const Sample s;
  const ScratchDir dir("ascii");
  const fs::path path = dir.path() / "frame.vtu";
  write_vtu(path.string(), s.topo, s.frame, VtuEncoding::ascii);
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  const std::string xml = slurp(path);

  EXPECT_NE(xml.find("type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfPoints=\"5\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfCells=\"2\""), std::string::npos);
  EXPECT_EQ(ascii_values(array_body(xml, "TimeValue")), (std::vector<double>{0.25}));
  std::vector<double> displacement; // shortest round-trip text: read back bit for bit
  for (std::size_t i = 0; i < 5; ++i)
    for (int k = 0; k < 3; ++k)
      displacement.push_back(s.frame.positions[i][k] - s.topo.reference_positions[i][k]);
  EXPECT_EQ(ascii_values(array_body(xml, "displacement")), displacement);
  EXPECT_NEAR(displacement[12], 0.4, 1e-15);
  EXPECT_EQ(ascii_values(array_body(xml, "velocity")),
            (std::vector<double>{0, 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0, 4, 0}));
  EXPECT_EQ(ascii_values(array_body(xml, "Points"))[3], 1.1);
  EXPECT_EQ(ascii_values(array_body(xml, "part")), (std::vector<double>{0, 1}));
  EXPECT_EQ(ascii_values(array_body(xml, "von_mises")), (std::vector<double>{1500, 22500}));
  EXPECT_EQ(ascii_values(array_body(xml, "cauchy_stress")),
            (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
  EXPECT_NE(xml.find("Name=\"cauchy_stress\" NumberOfComponents=\"6\" ComponentName0=\"XX\""),
            std::string::npos);
  EXPECT_NE(xml.find("ComponentName5=\"XZ\""), std::string::npos);
  EXPECT_NE(xml.find("Name=\"a&lt;b\""), std::string::npos); // names are XML-escaped
  EXPECT_EQ(ascii_values(array_body(xml, "connectivity")),
            (std::vector<double>{0, 1, 2, 3, 2, 1, 4, 3}));
  EXPECT_EQ(ascii_values(array_body(xml, "offsets")), (std::vector<double>{4, 8}));
  EXPECT_EQ(ascii_values(array_body(xml, "types")), (std::vector<double>{10, 10}));
}

TEST(VtuWriter, Base64ArraysDecodeToTheFrameValues) {
  const Sample s;
  const ScratchDir dir("base64");
  const fs::path path = dir.path() / "frame.vtu";
  write_vtu(path.string(), s.topo, s.frame, VtuEncoding::base64);
  const std::string xml = slurp(path);
  EXPECT_NE(xml.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_NE(xml.find("format=\"binary\""), std::string::npos);

  const auto bytes = base64_decode(array_body(xml, "cauchy_stress"));
  ASSERT_EQ(bytes.size(), 8u + 12 * 8);
  std::uint64_t header = 0;
  std::memcpy(&header, bytes.data(), 8);
  EXPECT_EQ(header, 12u * 8);
  for (int i = 0; i < 12; ++i) {
    double v = 0;
    std::memcpy(&v, bytes.data() + 8 + 8 * i, 8);
    EXPECT_EQ(v, i + 1.0);
  }
  const auto types = base64_decode(array_body(xml, "types"));
  ASSERT_EQ(types.size(), 8u + 2);
  EXPECT_EQ(types[8], 10);
  EXPECT_EQ(types[9], 10);
  const auto parts = base64_decode(array_body(xml, "part"));
  ASSERT_EQ(parts.size(), 8u + 2 * 4);
  std::int32_t second_part = 0;
  std::memcpy(&second_part, parts.data() + 12, 4);
  EXPECT_EQ(second_part, 1);
}

TEST(VtuWriter, MismatchedSizesAreRejectedBeforeWriting) {
  Sample s;
  s.frame.element_fields["von_mises"].push_back(1.0);
  const ScratchDir dir("bad");
  const fs::path path = dir.path() / "frame.vtu";
  EXPECT_THROW(write_vtu(path.string(), s.topo, s.frame), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
}

struct PvdEntry {
  double time;
  std::string file;
};

std::string attribute(const std::string& element, const std::string& name) {
  const auto at = element.find(name + "=\"") + name.size() + 2;
  return element.substr(at, element.find('"', at) - at);
}

std::vector<PvdEntry> pvd_entries(const fs::path& pvd) {
  const std::string xml = slurp(pvd);
  std::vector<PvdEntry> entries;
  for (auto at = xml.find("<DataSet"); at != std::string::npos; at = xml.find("<DataSet", at + 1)) {
    const std::string element = xml.substr(at, xml.find("/>", at) - at);
    entries.push_back({std::stod(attribute(element, "timestep")), attribute(element, "file")});
  }
  return entries;
}

TEST(PvdWriter, ListsTimestepsInOrderAfterEveryAdd) {
  const ScratchDir scratch("pvd");
  const fs::path& dir = scratch.path();
  PvdWriter pvd(dir.string(), "run");
  EXPECT_EQ(pvd.path(), (dir / "run.pvd").string());
  pvd.add(0.0, "run_0000.vtu");
  ASSERT_EQ(pvd_entries(dir / "run.pvd").size(), 1u); // valid after the first frame already
  pvd.add(1e-4, "run_0001.vtu");
  pvd.add(2.5e-4, "run_0002.vtu");
  EXPECT_FALSE(fs::exists(dir / "run.pvd.tmp"));
  const auto entries = pvd_entries(dir / "run.pvd");
  ASSERT_EQ(entries.size(), 3u);
  const double times[] = {0.0, 1e-4, 2.5e-4};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(entries[i].time, times[i]);
    EXPECT_EQ(entries[i].file, "run_000" + std::to_string(i) + ".vtu");
  }
  const std::string xml = slurp(dir / "run.pvd");
  EXPECT_NE(xml.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(xml.find("</VTKFile>"), std::string::npos);
}

TEST(PvdWriter, RefusesTimeGoingBackwards) {
  const ScratchDir dir("pvd_back");
  PvdWriter pvd(dir.path().string(), "run");
  pvd.add(1.0, "a.vtu");
  EXPECT_THROW(pvd.add(1.0, "b.vtu"), std::invalid_argument);
  EXPECT_THROW(pvd.add(0.5, "b.vtu"), std::invalid_argument);
}

} // namespace
} // namespace blunt
