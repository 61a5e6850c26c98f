// Case files whose parts are imported surfaces and built-in shapes: the BodyParts3D liver scaled
// to a mass and set down on z = 0, a rotated liver, a cube surface given by a relative path,
// and a rigid cylinder (with a deformable plate beside it) run through `blunt run`.
#include "app/case/case_file.hpp"
#include "app/commands/cli.hpp"
#include "model/build/build_model.hpp"
#include "tests/support/scratch_folder.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

namespace blunt {
namespace {

namespace fs = std::filesystem;

const std::string liver_file =
    std::string(BLUNT_SOURCE_DIR) + "/cases/data/anatomy/FMA7197_Liver-welded.obj";

class GeometryCase : public ::testing::Test {
protected:
  // A case with one material (law and density as given) and the given [[part]] tables.
  std::string write_case(const std::string& law_and_density, const std::string& parts,
                         const std::string& extra = "") const {
    const fs::path path = dir_ / "case.toml";
    std::ofstream(path) << "[run]\nend_time = \"1 ms\"\n\n[[material]]\nname = \"m\"\n"
                        << law_and_density << "\n\n"
                        << parts << "\n"
                        << extra;
    return path.string();
  }

  const testing::ScratchFolder scratch_{
      "geometry_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())};
  const fs::path dir_ = scratch_.path;
};

std::string liver_part(const std::string& name, const std::string& size, const std::string& more) {
  return "[[part]]\nname = \"" + name + "\"\nmaterial = \"m\"\nsurface = { file = \"" + liver_file +
         "\", scale = \"1 mm\", element_size = \"" + size + "\"" + more + " }\n";
}

const std::string soft = "law = \"elastic\"\ndensity = 1040\nE = \"50 kPa\"\nnu = 0.45";

real total_mass(const Model& m) {
  real sum = 0;
  for (const real x : m.mass)
    sum += x;
  return sum;
}

// Volume centroid of a part's tetrahedra.
Vec3 centroid(const Model& m, int part) {
  const FrameTopology& t = m.topology;
  real volume = 0;
  Vec3 moment = Vec3::Zero();
  for (std::size_t e = 0; e < t.tets.size(); ++e) {
    if (t.tet_part[e] != part) continue;
    const auto& n = t.tets[e];
    const Vec3 &a = m.x0[n[0]], &b = m.x0[n[1]], &c = m.x0[n[2]], &d = m.x0[n[3]];
    const real v = (b - a).cross(c - a).dot(d - a) / 6;
    volume += v;
    moment += v * (a + b + c + d) / 4;
  }
  return moment / volume;
}

Vec3 extent(const PartSummary& p) {
  return p.box_max - p.box_min;
}

TEST_F(GeometryCase, LiverGetsItsMassAndSitsOnItsBottomCenter) {
  const Vec3 target(0.01, -0.02, 0);
  {
    const char* size = "8 mm";
    const std::string path = write_case(
        soft, liver_part("liver", size,
                         ", mass = \"1.588 kg\", bottom_center = [\"10 mm\", \"-20 mm\", 0]"));
    const auto start = std::chrono::steady_clock::now();
    const auto model = build_model(read_case_file(path));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const PartSummary& p = model->summary.parts.at(0);
    std::printf("liver at %s: %ld tets, %ld nodes, meshed volume %.2f %% off the surface's, "
                "%.2f s to read, scale, mesh and build\n",
                size, p.elements, model->summary.nodes,
                100 * (p.meshed_volume / p.surface_volume - 1), seconds);
    EXPECT_EQ(p.geometry, "surface");
    // The mass asked for: to 0.5 % by the surface scaling alone, exactly after the final
    // scaling of the tetrahedra.
    EXPECT_NEAR(total_mass(*model), 1.588, 1e-9);
    EXPECT_NEAR(p.mass, 1.588, 1e-9);
    EXPECT_NEAR(1040 * p.surface_volume, 1.588, 1e-9);
    EXPECT_NEAR(1040 * p.meshed_volume, 1.588, 0.005 * 1.588);
    EXPECT_LT(p.meshed_volume, p.surface_volume); // the re-meshed boundary cuts bulges
    const Vec3 bottom((p.box_min.x() + p.box_max.x()) / 2, (p.box_min.y() + p.box_max.y()) / 2,
                      p.box_min.z());
    EXPECT_LT((bottom - target).norm(), 1e-9) << bottom.transpose();
    // The BodyParts3D liver is about 20 cm across (x): the file's millimetres became metres.
    EXPECT_GT(extent(p).x(), 0.18);
    EXPECT_LT(extent(p).x(), 0.22);
  }
}

TEST_F(GeometryCase, RotatingNinetyDegreesAboutZSwapsTheExtentsInXAndY) {
  const std::string parts = liver_part("plain", "12 mm", "") + "\n" +
                            liver_part("turned", "12 mm", ", rotate = [0, 0, \"90 deg\"]");
  const auto model = build_model(read_case_file(write_case(soft, parts)));
  const PartSummary& plain = model->summary.parts.at(0);
  const PartSummary& turned = model->summary.parts.at(1);
  ASSERT_EQ(turned.name, "turned");
  const Vec3 a = extent(plain), b = extent(turned);
  std::printf("liver extents (mm): %.2f %.2f %.2f; turned: %.2f %.2f %.2f\n", 1e3 * a.x(),
              1e3 * a.y(), 1e3 * a.z(), 1e3 * b.x(), 1e3 * b.y(), 1e3 * b.z());
  // Within the remeshing tolerance: a bounding box is set by a few boundary nodes, which
  // move by a fraction of the element size between the two meshes.
  const real tolerance = 0.001;
  EXPECT_NEAR(b.x(), a.y(), tolerance);
  EXPECT_NEAR(b.y(), a.x(), tolerance);
  EXPECT_NEAR(b.z(), a.z(), tolerance);
  EXPECT_GT(std::abs(a.x() - a.y()), 10 * tolerance); // a swap is visible at all
  // About the centroid: it stays where it was (to the remeshing).
  const Vec3 moved = centroid(*model, 1) - centroid(*model, 0);
  EXPECT_LT(moved.norm(), 0.001) << moved.transpose();
  EXPECT_NEAR(turned.volume, plain.volume, 0.01 * plain.volume);
}

TEST_F(GeometryCase, CubeSurfaceByRelativePathKeepsItsSize) {
  fs::copy_file(fs::path(BLUNT_SOURCE_DIR) / "tests/data/cube_closed.obj", dir_ / "cube.obj");
  const std::string path = write_case(
      soft, "[[part]]\nname = \"cube\"\nmaterial = \"m\"\n"
            "surface = { file = \"cube.obj\", scale = \"20 mm\", element_size = \"5 mm\" }\n");
  const auto model = build_model(read_case_file(path));
  const PartSummary& p = model->summary.parts.at(0);
  const real v = 8e-6; // (20 mm)^3
  EXPECT_NEAR(p.volume, v, 1e-9 * v);
  EXPECT_NEAR(p.meshed_volume, v, 1e-9 * v);
  EXPECT_NEAR(p.mass, 1040 * v, 1e-9 * 1040 * v);
  EXPECT_LT((p.box_min - Vec3::Zero()).norm(), 1e-12);
  EXPECT_LT((p.box_max - Vec3::Constant(0.02)).norm(), 1e-12);
  EXPECT_GT(p.elements, 100);
}

std::vector<std::map<std::string, double>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');)
    names.push_back(name);
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::map<std::string, double> values;
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(row, cell, ','); ++i)
      values[names[i]] = std::stod(cell);
    rows.push_back(values);
  }
  return rows;
}

TEST_F(GeometryCase, RigidCylinderShapeFliesFreelyThroughBluntRun) {
  const std::string text = R"([run]
end_time = "1 ms"
history_interval = "0.05 ms"

[[material]]
name = "steel"
law = "rigid"
density = "7850 kg/m^3"

[[material]]
name = "rubber"
law = "elastic"
density = "1100 kg/m^3"
E = "5 MPa"
nu = 0.45

[[part]]
name = "impactor"
material = "steel"
shape = { kind = "cylinder", base_center = ["0 mm", "0 mm", "100 mm"], axis = [1, 0, 1], radius = "60 mm", height = "40 mm", element_size = "20 mm" }
rigid = { velocity = ["6 m/s", "-1 m/s", "2 m/s"], angular_velocity = ["10 1/s", 0, "10 1/s"] }

[[part]]
name = "plate"
material = "rubber"
shape = { kind = "plate", center = [0, 0, "-50 mm"], size = ["150 mm", "150 mm", "20 mm"], element_size = "25 mm" }

[[part]]
name = "fist"
material = "steel"
shape = { kind = "fist", center = ["300 mm", 0, 0] }
rigid = { mass = "489.393 g", velocity = ["-6 m/s", 0, 0] }

[[history]]
name = "impactor"
part = "impactor"
)";
  const fs::path case_path = dir_ / "case.toml";
  std::ofstream(case_path) << text;
  const fs::path out_dir = dir_ / "result";
  std::ostringstream out, err;
  const int code =
      run_cli({"blunt", "run", case_path.string(), "-o", out_dir.string(), "-q"}, out, err);
  ASSERT_EQ(code, exit_code::ok) << err.str();

  std::ifstream report_file(out_dir / "report.json");
  const nlohmann::json report = nlohmann::json::parse(report_file);
  const nlohmann::json& parts = report["model"]["parts"];
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0]["geometry"], "cylinder");
  EXPECT_EQ(parts[1]["geometry"], "plate");
  EXPECT_EQ(parts[2]["geometry"], "fist");
  EXPECT_EQ(report["input"]["part"][2]["shape"]["kind"]["value"], "fist");
  const double cylinder = std::numbers::pi * 0.06 * 0.06 * 0.04;
  EXPECT_NEAR(parts[0]["volume"]["value"].get<double>(), cylinder, 0.02 * cylinder);
  EXPECT_NEAR(parts[1]["volume"]["value"].get<double>(), 0.15 * 0.15 * 0.02, 1e-12);
  const double mass = parts[0]["mass"]["value"].get<double>();

  const auto rows = read_csv(out_dir / "histories.csv");
  ASSERT_GT(rows.size(), 10u);
  // Free flight: momentum (mass times the part's velocity) stays what it was given, and the
  // kinetic energy of the whole model (the plate is at rest) stays put.
  for (const auto& row : rows) {
    EXPECT_NEAR(row.at("impactor.vx"), 6, 1e-12);
    EXPECT_NEAR(row.at("impactor.vy"), -1, 1e-12);
    EXPECT_NEAR(row.at("impactor.vz"), 2, 1e-12);
    EXPECT_NEAR(row.at("kinetic_energy") / rows.front().at("kinetic_energy"), 1, 1e-3);
  }
  const double translational = 0.5 * mass * (36 + 1 + 4) + 0.5 * 0.489393 * 36;
  EXPECT_GT(rows.front().at("kinetic_energy"), translational); // plus the spin
  EXPECT_LT(report["run"]["energy_error"].get<double>(), 1e-3);
}

} // namespace
} // namespace blunt
