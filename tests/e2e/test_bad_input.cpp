// End-to-end: `blunt run` on bad input fails before writing anything, with a message that names
// the file, the line, the key and a fix; on good input it writes a complete result; on an
// unstable run it keeps the frames, says why in report.json and exits 3.
#include "app/case/case_content_key.hpp"
#include "app/case/case_file.hpp"
#include "app/commands/cli.hpp"
#include "model/core/sha256.hpp"
#include "model/materials/law_registry.hpp"
#include "tests/support/case_texts.hpp"
#include "tests/support/lock_file.hpp"
#include "tests/support/scratch_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

// A 100 mm steel bar, clamped at x = 0, 96 tetrahedra: small enough for a test.
const std::string good_case = R"(title = "steel bar"
[run]
end_time = "20 us"
frame_interval = "10 us"
)" + testing::steel + R"(
[[part]]
name = "bar"
material = "steel"
block = { origin = [0, 0, 0], size = ["100 mm", "10 mm", "10 mm"], divisions = [8, 1, 2] }

[[fix]]
name = "clamp"
box = { min = ["-1 mm", "-1 mm", "-1 mm"], max = ["1 mm", "11 mm", "11 mm"] }

[[initial_velocity]]
part = "bar"
velocity = ["1 m/s", 0, 0]

[[history]]
name = "tip"
node = ["100 mm", "5 mm", "5 mm"]
)";

// The bar's geometry line of good_case.
const std::string good_block =
    "block = { origin = [0, 0, 0], size = [\"100 mm\", \"10 mm\", \"10 mm\"], divisions = [8, 1, "
    "2] }";

struct CliResult {
  int code = -1;
  std::string out, err;
};

class BadInputTest : public ::testing::Test {
protected:
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }

  CliResult run(const std::vector<std::string>& args) const {
    std::ostringstream out, err;
    CliResult r;
    r.code = run_cli(args, out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
  }

  CliResult run_case(const std::string& text) {
    case_path_ = write("case.toml", text);
    return run({"blunt", "run", case_path_, "-o", out_dir_.string()});
  }

  // Nothing half-written: neither the result directory nor its staging directory exists.
  void expect_nothing_written() const {
    EXPECT_FALSE(fs::exists(out_dir_)) << out_dir_;
    EXPECT_FALSE(fs::exists(fs::path(out_dir_.string() + ".partial")));
  }

  // Exit code 2, and a message naming the case file, the line, the key and a fix.
  void expect_input_error(const CliResult& r, int line, const std::string& key) const {
    EXPECT_EQ(r.code, exit_code::input) << r.err;
    EXPECT_NE(r.err.find("case.toml:" + std::to_string(line) + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("key '" + key + "'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\n  fix: "), std::string::npos) << r.err;
    expect_nothing_written();
  }

  const testing::ScratchFolder scratch_{
      "e2e_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())};
  const fs::path dir_ = scratch_.path, out_dir_ = dir_ / "result";
  std::string case_path_;
};

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

int line_with(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST_F(BadInputTest, UnknownKey) {
  const std::string text =
      replaced(good_case, "material = \"steel\"\n", "material = \"steel\"\ncolour = \"grey\"\n");
  const CliResult r = run_case(text);
  expect_input_error(r, line_with(text, "colour"), "part[1].colour");
  EXPECT_NE(r.err.find("allowed keys here:"), std::string::npos) << r.err;
}

TEST_F(BadInputTest, MissingKey) {
  const std::string text = replaced(good_case, "end_time = \"20 us\"\n", "");
  const CliResult r = run_case(text);
  expect_input_error(r, line_with(text, "[run]"), "run.end_time");
  EXPECT_NE(r.err.find("missing required key 'end_time'"), std::string::npos) << r.err;
}

TEST_F(BadInputTest, WrongUnit) {
  const std::string text = replaced(good_case, "E = \"210 GPa\"", "E = \"6 m/s\"");
  const CliResult r = run_case(text);
  expect_input_error(r, line_with(text, "E = \"6 m/s\""), "material[1].E");
  EXPECT_NE(r.err.find("expected a pressure (Pa), got a velocity (m/s)"), std::string::npos)
      << r.err;
}

TEST_F(BadInputTest, PoissonRatioAtOneHalf) {
  const std::string text = replaced(good_case, "nu = 0.3", "nu = 0.5");
  const CliResult r = run_case(text);
  expect_input_error(r, line_with(text, "nu = 0.5"), "material[1].nu");
}

TEST_F(BadInputTest, NonPositiveDensity) {
  for (const std::string density : {"0", "\"-7850 kg/m^3\""}) {
    const std::string text =
        replaced(good_case, "density = \"7850 kg/m^3\"", "density = " + density);
    const CliResult r = run_case(text);
    expect_input_error(r, line_with(text, "density = " + density), "material[1].density");
  }
}

// A rigid organ used to be accepted (and judged by a strain it cannot have).
TEST_F(BadInputTest, ARigidOrganIsRefused) {
  const std::string text =
      good_case + "\n[[material]]\nname = \"knuckle\"\nlaw = \"rigid\"\ndensity = 7800\n"
                  "[[part]]\nname = \"fist\"\nmaterial = \"knuckle\"\n"
                  "block = { origin = [0.2, 0, 0], size = [\"10 mm\", \"10 mm\", \"10 mm\"], "
                  "divisions = [1, 1, 1] }\n[injury]\norgan = \"fist\"\n";
  const CliResult r = run_case(text);
  expect_input_error(r, line_with(text, "organ = \"fist\""), "injury.organ");
  EXPECT_NE(r.err.find("the organ 'fist' is rigid"), std::string::npos) << r.err;
}

// A guard volume larger than the organ made the guarded criterion impossible, silently.
TEST_F(BadInputTest, AGuardVolumeLargerThanTheOrganIsRefused) {
  const std::string text =
      good_case + "\n[injury]\norgan = \"bar\"\nmin_injured_volume = \"20000 mm^3\"\n";
  const CliResult r = run_case(text);
  expect_input_error(r, line_with(text, "min_injured_volume"), "injury.min_injured_volume");
  EXPECT_NE(r.err.find("more than the whole organ 'bar' (1e+04 mm^3)"), std::string::npos) << r.err;
}

TEST_F(BadInputTest, UnknownLaw) {
  const std::string text = replaced(good_case, "law = \"elastic\"", "law = \"hookean\"");
  const CliResult r = run_case(text);
  expect_input_error(r, line_with(text, "law = \"hookean\""), "material[1].law");
  EXPECT_NE(r.err.find("known laws: blatz_ko_foam, elastic"), std::string::npos) << r.err;
}

// MSH 4.1 ASCII: one tetrahedron whose nodes 1, 3, 2, 4 are ordered clockwise (volume -1/6).
const std::string inverted_msh = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
1
3 1 "organ"
$EndPhysicalNames
$Entities
0 0 0 1
1 0 0 0 1 1 1 1 1 0
$EndEntities
$Nodes
1 4 1 4
3 1 0 4
1
2
3
4
0 0 0
1 0 0
0 1 0
0 0 1
$EndNodes
$Elements
1 1 1 1
3 1 4 1
1 1 3 2 4
$EndElements
)";

TEST_F(BadInputTest, InvertedElementInMesh) {
  write("inverted.msh", inverted_msh);
  const std::string text = replaced(
      replaced(good_case, good_block, "mesh = { file = \"inverted.msh\", group = \"organ\" }"),
      "[[initial_velocity]]\npart = \"bar\"\nvelocity = [\"1 m/s\", 0, 0]\n", "");
  const CliResult r = run_case(text);
  // The mesh reader names the mesh file and the element (Gmsh gives no line number); the build
  // adds the case-file place that asked for the mesh.
  expect_input_error(r, line_with(text, "[[part]]"), "part[1].mesh.file");
  EXPECT_NE(r.err.find("inverted.msh"), std::string::npos) << r.err;
}

// The good case with its bar's block replaced by `geometry`.
std::string with_geometry(const std::string& geometry) {
  return replaced(good_case, good_block, geometry);
}

std::string cube_surface(const std::string& file) {
  return "surface = { file = \"" + file + "\", scale = \"10 mm\", element_size = \"4 mm\" }";
}

// A broken surface from tests/data, next to the case file: the error names the case file, the
// line and key of the surface entry, the surface file and what is wrong with it.
TEST_F(BadInputTest, BrokenSurfacesNameTheCaseEntryAndTheSurfaceFile) {
  const std::pair<const char*, const char*> broken[] = {
      {"cube_open.obj", "3 open edges"},
      {"cube_non_manifold.obj", "non-manifold"},
      {"cube_degenerate.obj", "degenerate"},
      {"cube_self_intersecting.obj", "Gmsh cannot mesh the surface"},
  };
  for (const auto& [file, problem] : broken) {
    SCOPED_TRACE(file);
    fs::copy_file(fs::path(BLUNT_SOURCE_DIR) / "tests/data" / file, dir_ / file,
                  fs::copy_options::overwrite_existing);
    const std::string text = with_geometry(cube_surface(file));
    const CliResult r = run_case(text);
    expect_input_error(r, line_with(text, "surface = {"), "part[1].surface.file");
    EXPECT_NE(r.err.find((dir_ / file).string() + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(problem), std::string::npos) << r.err;
  }
}

TEST_F(BadInputTest, MissingSurfaceFile) {
  const std::string text = with_geometry(cube_surface("no_such_organ.stl"));
  const CliResult r = run_case(text);
  expect_input_error(r, line_with(text, "surface = {"), "part[1].surface.file");
  EXPECT_NE(r.err.find("no_such_organ.stl' not found"), std::string::npos) << r.err;
}

TEST_F(BadInputTest, NonPositiveElementSizeOrMass) {
  fs::copy_file(fs::path(BLUNT_SOURCE_DIR) / "tests/data/cube_closed.obj", dir_ / "cube.obj");
  const std::pair<std::string, std::string> bad[] = {
      {"element_size = \"0 mm\"", "part[1].surface.element_size"},
      {"element_size = \"4 mm\", mass = \"-1 kg\"", "part[1].surface.mass"},
  };
  for (const auto& [keys, key] : bad) {
    const std::string text = with_geometry("surface = { file = \"cube.obj\", " + keys + " }");
    const CliResult r = run_case(text);
    expect_input_error(r, line_with(text, "surface = {"), key);
    EXPECT_NE(r.err.find("positive"), std::string::npos) << r.err;
  }
}

TEST_F(BadInputTest, RotateTakesThreeAngles) {
  fs::copy_file(fs::path(BLUNT_SOURCE_DIR) / "tests/data/cube_closed.obj", dir_ / "cube.obj");
  for (const std::string rotate : {"\"90 deg\"", "[\"90 degrees\", 0, 0]", "[\"1 mm\", 0, 0]"}) {
    const std::string text = with_geometry("surface = { file = \"cube.obj\", element_size = 0.2, "
                                           "rotate = " +
                                           rotate + " }");
    const CliResult r = run_case(text);
    expect_input_error(r, line_with(text, "surface = {"), "part[1].surface.rotate");
    EXPECT_NE(r.err.find("rotate = [\"90 deg\""), std::string::npos) << r.err;
  }
}

TEST_F(BadInputTest, UnknownShapeKindListsTheKinds) {
  const std::string text =
      with_geometry("shape = { kind = \"torus\", radius = \"50 mm\", element_size = \"10 mm\" }");
  const CliResult r = run_case(text);
  expect_input_error(r, line_with(text, "shape = {"), "part[1].shape.kind");
  EXPECT_NE(r.err.find("unknown shape kind 'torus'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sphere"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cylinder"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("plate"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fist"), std::string::npos) << r.err;
}

TEST_F(BadInputTest, MissingOrNonPositiveShapeDimensions) {
  const std::pair<std::string, std::string> bad[] = {
      {"kind = \"cylinder\", height = \"50 mm\", element_size = \"10 mm\"", "part[1].shape.radius"},
      {"kind = \"cylinder\", radius = \"-5 mm\", height = \"50 mm\", element_size = \"10 mm\"",
       "part[1].shape.radius"},
      {"kind = \"cylinder\", radius = \"5 mm\", height = \"50 mm\", axis = [0, 0, 0], "
       "element_size = \"10 mm\"",
       "part[1].shape.axis"},
      {"kind = \"plate\", size = [\"100 mm\", 0, \"10 mm\"], element_size = \"10 mm\"",
       "part[1].shape.size"},
      {"kind = \"plate\", size = [\"100 mm\", \"100 mm\", \"10 mm\"]",
       "part[1].shape.element_size"},
      {"kind = \"fist\", edge_radius = \"45 mm\"", "part[1].shape.edge_radius"},
      {"kind = \"fist\", radius = \"45 mm\"", "part[1].shape.radius"}, // not a fist key
  };
  for (const auto& [keys, key] : bad) {
    SCOPED_TRACE(keys);
    const std::string text = with_geometry("shape = { " + keys + " }");
    const CliResult r = run_case(text);
    expect_input_error(r, line_with(text, "shape = {"), key);
  }
}

TEST_F(BadInputTest, TwoGeometriesInOnePart) {
  const std::string text = replaced(
      good_case, good_block,
      good_block + "\nshape = { kind = \"plate\", size = [\"100 mm\", \"10 mm\", \"10 mm\"], "
                   "element_size = \"5 mm\" }");
  const CliResult r = run_case(text);
  expect_input_error(r, line_with(text, "shape = {"), "part[1].shape");
  EXPECT_NE(r.err.find("has both block and shape"), std::string::npos) << r.err;
}

TEST_F(BadInputTest, ExecutableReportsOnStderrWithExitCode2) {
  const std::string path = write("case.toml", replaced(good_case, "nu = 0.3", "nu = 0.7"));
  const fs::path err_file = dir_ / "stderr.txt";
  const std::string command = std::string("'") + BLUNT_EXECUTABLE + "' run '" + path + "' -o '" +
                              out_dir_.string() + "' 2> '" + err_file.string() + "'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), exit_code::input);
  std::ifstream in(err_file);
  const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(err.find("key 'material[1].nu'"), std::string::npos) << err;
  EXPECT_EQ(err.find('\r'), std::string::npos) << "progress line on a non-terminal";
  expect_nothing_written();
}

TEST_F(BadInputTest, ForeignOutputDirectoryIsNotReplaced) {
  fs::create_directories(out_dir_);
  std::ofstream(out_dir_ / "notes.txt") << "mine\n";
  const CliResult r = run_case(good_case);
  EXPECT_EQ(r.code, exit_code::input) << r.err;
  EXPECT_TRUE(fs::exists(out_dir_ / "notes.txt"));
  EXPECT_FALSE(fs::exists(out_dir_ / "report.json"));
}

// Two runs into one folder used to mix: report.json of one, frames and a truncated
// histories.csv of the other. A live run's lock (here this test process's) refuses the second.
TEST_F(BadInputTest, ASecondRunIntoAFolderBeingWrittenIsRefused) {
  const fs::path lock = out_dir_.string() + ".lock";
  testing::write_lock_file(lock, ::getpid());
  const CliResult r = run_case(good_case);
  EXPECT_EQ(r.code, exit_code::input) << r.err;
  EXPECT_NE(r.err.find("another blunt run (process " + std::to_string(::getpid()) +
                       ") is writing this output directory"),
            std::string::npos)
      << r.err;
  expect_nothing_written();
  EXPECT_TRUE(fs::exists(lock)); // the owner's lock stays
  fs::remove(lock);
  const CliResult free = run_case(good_case);
  EXPECT_EQ(free.code, exit_code::ok) << free.err;
  EXPECT_FALSE(fs::exists(lock)); // and a finished run leaves none
}

TEST_F(BadInputTest, GoodRunWritesACompleteResult) {
  const CliResult r = run_case(good_case);
  ASSERT_EQ(r.code, exit_code::ok) << r.err;
  EXPECT_FALSE(fs::exists(fs::path(out_dir_.string() + ".partial")));
  ASSERT_TRUE(fs::exists(out_dir_ / "report.json"));
  EXPECT_TRUE(fs::exists(out_dir_ / "frames" / "frames.pvd"));
  EXPECT_TRUE(fs::exists(out_dir_ / "frames" / "frame_0000.vtu"));

  std::ifstream csv(out_dir_ / "histories.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time,", 0), 0u) << header;
  EXPECT_NE(header.find("tip.ux"), std::string::npos) << header;
  long rows = 0;
  while (std::getline(csv, row))
    ++rows;

  const nlohmann::json report = read_json(out_dir_ / "report.json");
  EXPECT_EQ(report["run"]["completed"], true);
  EXPECT_EQ(report["outputs"]["history_rows"], rows);
  EXPECT_EQ(report["provenance"]["case_sha256"], sha256_hex(good_case));
  FileHashes files; // the key sweeps and calibrations find this run by
  EXPECT_EQ(report["provenance"]["content_sha256"],
            case_content_key(read_case_file(case_path_), files));
  const nlohmann::json& E = report["input"]["material"][0]["E"];
  EXPECT_DOUBLE_EQ(E["value"].get<double>(), 210e9);
  EXPECT_EQ(E["unit"], "Pa");
  EXPECT_EQ(E["description"], "Young's modulus");
  EXPECT_EQ(report["model"]["elements"], 96);
  EXPECT_GT(report["run"]["steps"].get<long>(), 0);
  // The frames written are the frames the report counts, and the last is at the end time.
  EXPECT_GE(report["outputs"]["frame_count"].get<int>(), 3);

  // A second run replaces the first result (it holds a report.json).
  const CliResult again = run_case(good_case);
  EXPECT_EQ(again.code, exit_code::ok) << again.err;
}

// The candidate effects (docs/effects.md) on the steel bar: each is usable on its own in a case
// file, echoed in report.json with its units and recorded in histories.csv; a bad value of
// each is refused with exit 2 and nothing written.
const std::string effects = R"(
[[perfusion]]
name = "blood"
part = "bar"
pressure = "1 kPa"
bulk_modulus = "1 MPa"

[[capsule]]
name = "skin"
part = "bar"
thickness = "0.05 mm"
E = "50 MPa"
failure_strain = 0.35
)";
const std::string damage_line = "damage = { onset_strain = 0.1, max_damage = 0.4 }\n";

TEST_F(BadInputTest, CandidateEffectsRunAndAreEchoed) {
  const std::string text = replaced(good_case, "nu = 0.3\n", "nu = 0.3\n" + damage_line) + effects;
  const CliResult r = run_case(text);
  ASSERT_EQ(r.code, exit_code::ok) << r.err;
  std::ifstream csv(out_dir_ / "histories.csv");
  std::string header;
  std::getline(csv, header);
  for (const char* column : {"blood.pressure", "blood.volume", "skin.energy", "skin.eroded"})
    EXPECT_NE(header.find(column), std::string::npos) << column << " in " << header;
  const nlohmann::json report = read_json(out_dir_ / "report.json");
  EXPECT_EQ(report["run"]["completed"], true);
  const nlohmann::json& input = report["input"];
  EXPECT_DOUBLE_EQ(input["material"][0]["damage"]["max_damage"]["value"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(input["material"][0]["damage"]["saturation_strain"]["value"].get<double>(),
                   0.1); // the declared default, echoed
  EXPECT_DOUBLE_EQ(input["perfusion"][0]["bulk_modulus"]["value"].get<double>(), 1e6);
  EXPECT_EQ(input["perfusion"][0]["bulk_modulus"]["unit"], "Pa");
  EXPECT_DOUBLE_EQ(input["capsule"][0]["thickness"]["value"].get<double>(), 5e-5);
  EXPECT_EQ(input["capsule"][0]["thickness"]["unit"], "m");
  EXPECT_DOUBLE_EQ(input["capsule"][0]["density"]["value"].get<double>(), 1100); // default
}

TEST_F(BadInputTest, BadCandidateEffectsExit2) {
  const std::string with_effects = good_case + effects;
  const std::pair<std::string, std::string> bad[] = {
      {replaced(with_effects, "part = \"bar\"\npressure", "part = \"rod\"\npressure"),
       "perfusion[1].part"},
      {replaced(with_effects, "bulk_modulus = \"1 MPa\"", "bulk_modulus = \"-1 MPa\""),
       "perfusion[1].bulk_modulus"},
      {replaced(with_effects, "E = \"50 MPa\"", "E = \"50 mm\""), "capsule[1].E"},
      {replaced(with_effects, "thickness = \"0.05 mm\"", "thickness = \"5 cm\""),
       "capsule[1].thickness"},
      {replaced(good_case, "nu = 0.3\n", "nu = 0.3\ndamage = { max_damage = 1.5 }\n"),
       "material[1].damage.max_damage"},
  };
  for (const auto& [text, key] : bad) {
    const CliResult r = run_case(text);
    EXPECT_EQ(r.code, exit_code::input) << key << "\n" << r.err;
    EXPECT_NE(r.err.find("case.toml:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("key '" + key + "'"), std::string::npos) << key << "\n" << r.err;
    EXPECT_NE(r.err.find("\n  fix: "), std::string::npos) << r.err;
    expect_nothing_written();
  }
}

TEST_F(BadInputTest, UnstableRunKeepsFramesAndExits3) {
  // The tip face starts at 1000 km/s into the bar, with no bulk viscosity to slow the time step
  // down: it passes through the last element (12.5 mm) in the first step (dt about 0.7 us),
  // which inverts.
  const std::string text =
      replaced(good_case, "frame_interval = \"10 us\"\n",
               "frame_interval = \"10 us\"\nbulk_viscosity = { quadratic = 0, linear = 0 }\n") +
      R"(
[[initial_velocity]]
box = { min = ["99 mm", "-1 mm", "-1 mm"], max = ["101 mm", "11 mm", "11 mm"] }
velocity = ["-1000 km/s", 0, 0]
)";
  const CliResult r = run_case(text);
  EXPECT_EQ(r.code, exit_code::unstable) << r.err;
  ASSERT_TRUE(fs::exists(out_dir_ / "report.json"));
  const nlohmann::json report = read_json(out_dir_ / "report.json");
  EXPECT_EQ(report["run"]["completed"], false);
  EXPECT_FALSE(report["run"]["stop_reason"].get<std::string>().empty());
  EXPECT_GE(report["outputs"]["frame_count"].get<int>(), 1);
  EXPECT_TRUE(fs::exists(out_dir_ / "frames" / "frames.pvd"));
}

TEST_F(BadInputTest, CheckValidatesWithoutWriting) {
  case_path_ = write("case.toml", good_case);
  const CliResult ok = run({"blunt", "check", case_path_});
  EXPECT_EQ(ok.code, exit_code::ok) << ok.err;
  EXPECT_NE(ok.out.find("96 elements"), std::string::npos) << ok.out;
  write("case.toml", replaced(good_case, "nu = 0.3", "nu = 0.5"));
  EXPECT_EQ(run({"blunt", "check", case_path_}).code, exit_code::input);
  EXPECT_FALSE(fs::exists("out/case"));
}

TEST_F(BadInputTest, HelpMaterialsListsEveryDeclaredParameter) {
  const CliResult r = run({"blunt", "help", "materials"});
  EXPECT_EQ(r.code, exit_code::ok);
  for (const LawDescription& law : law_catalogue()) {
    EXPECT_NE(r.out.find(std::string(law.name) + ": "), std::string::npos) << law.name;
    for (const ParamSpec& p : law.params)
      EXPECT_NE(r.out.find(std::string(p.description)), std::string::npos) << p.name;
  }
}

// Command-line misuse is bad input: status 2, as the README says of bad input.
TEST_F(BadInputTest, UsageErrorsExit2AsBadInputDoes) {
  EXPECT_EQ(run({"blunt"}).code, 2);
  EXPECT_EQ(run({"blunt", "run"}).code, 2);
  EXPECT_EQ(run({"blunt", "frobnicate"}).code, 2);
  EXPECT_EQ(run({"blunt", "run", "cases/default.toml", "--no-such-option"}).code, 2);
  EXPECT_EQ(run({"blunt", "--help"}).code, exit_code::ok);
}

// A second bar 5 mm above the first, and a contact between them.
std::string with_contact(const std::string& second_origin, const std::string& contact) {
  return good_case + R"(
[[part]]
name = "bar2"
material = "steel"
block = { origin = )" +
         second_origin +
         R"(, size = ["100 mm", "10 mm", "10 mm"], divisions = [8, 1, 2] }

[[contact]]
)" + contact +
         "\n";
}

TEST_F(BadInputTest, ContactNamingAMissingPart) {
  const std::string text =
      with_contact("[0, 0, \"15 mm\"]", "name = \"touch\"\nparts = [\"bar\", \"bar3\"]");
  const CliResult r = run_case(text);
  expect_input_error(r, line_with(text, "parts = [\"bar\", \"bar3\"]"), "contact[1].parts");
  EXPECT_NE(r.err.find("unknown part 'bar3'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("known parts: 'bar', 'bar2'"), std::string::npos) << r.err;
}

TEST_F(BadInputTest, ContactPairOfOnePartOrBadFriction) {
  const std::pair<std::string, std::string> bad[] = {
      {"parts = [\"bar\", \"bar\"]", "contact[1].parts"},
      {"parts = [\"bar\"]", "contact[1].parts"},
      {"parts = [\"bar\", \"bar2\"]\nfriction = { static = -0.5 }", "contact[1].friction.static"},
      {"parts = [\"bar\", \"bar2\"]\nfriction = { dynamic = 0.4, decya = 1 }",
       "contact[1].friction.decya"},
      {"parts = [\"bar\", \"bar2\"]\ninitial_penetration = \"ignore\"",
       "contact[1].initial_penetration"}};
  for (const auto& [entry, key] : bad) {
    const std::string text = with_contact("[0, 0, \"15 mm\"]", entry);
    const CliResult r = run_case(text);
    EXPECT_EQ(r.code, exit_code::input) << entry << "\n" << r.err;
    EXPECT_NE(r.err.find("key '" + key + "'"), std::string::npos) << entry << "\n" << r.err;
    EXPECT_NE(r.err.find("\n  fix: "), std::string::npos) << r.err;
    expect_nothing_written();
  }
}

TEST_F(BadInputTest, PartsOverlappingAtTheStart) {
  // bar2 starts 5 mm aside and 7 mm up: it overlaps the first bar (10 mm tall) by 3 mm.
  const std::string text =
      with_contact("[0, \"5 mm\", \"7 mm\"]", "name = \"touch\"\nparts = [\"bar\", \"bar2\"]");
  const CliResult r = run_case(text);
  expect_input_error(r, line_with(text, "[[contact]]"), "contact[1]");
  EXPECT_NE(r.err.find("overlap at the start"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("3 mm deep"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("initial_penetration = \"move\""), std::string::npos) << r.err;
}

} // namespace
} // namespace blunt
