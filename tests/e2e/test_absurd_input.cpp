// End-to-end: absurd input, as a hostile new user tries it, gives the clean exit-2 error the
// README promises (file, line, key, fix; nothing written) from the `blunt` executable itself,
// never an abort, a question on the terminal or minutes of meshing.
#include "app/commands/cli.hpp"
#include "tests/support/case_texts.hpp"
#include "tests/support/run_executable.hpp"
#include "tests/support/scratch_folder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using blunt::testing::steel;

// A steel part whose geometry is `geometry`, and `extra` sections after it.
std::string case_with(const std::string& geometry, const std::string& extra = "",
                      const std::string& run_extra = "") {
  return R"(title = "absurd"
[run]
end_time = "20 us"
)" + run_extra +
         steel + R"(
[[part]]
name = "bar"
material = "steel"
)" + geometry +
         "\n" + extra;
}

const std::string bar_block =
    R"(block = { origin = [0, 0, 0], size = ["100 mm", "10 mm", "10 mm"], divisions = [8, 1, 2] })";

class AbsurdInputTest : public ::testing::Test {
protected:
  // The read-only folder of the last test below is made writable again before the scratch
  // folder is removed with everything in it.
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_ / "locked", fs::perms::owner_all, ec);
  }

  std::string write_case(const std::string& text) const {
    const fs::path p = dir_ / "case.toml";
    std::ofstream(p) << text;
    return p.string();
  }

  // `blunt check` and `blunt run` on the case, each expected to fail with exit 2 within the
  // timeout; returns the run's output.
  std::string expect_refused(const std::string& text, const std::string& key,
                             const std::string& message, std::chrono::seconds timeout = 60s) {
    const std::string path = write_case(text);
    std::string run_output;
    for (const std::string command : {"check", "run"}) {
      SCOPED_TRACE(command);
      std::vector<std::string> args{BLUNT_EXECUTABLE, command, path};
      if (command == "run") args.insert(args.end(), {"-o", out_dir_.string()});
      const testing::ExecutableResult r = testing::run_executable(args, timeout);
      EXPECT_FALSE(r.timed_out) << "no answer within the timeout:\n" << r.output;
      EXPECT_EQ(r.exit_code, exit_code::input) << r.output;
      EXPECT_NE(r.output.find("case.toml:"), std::string::npos) << r.output;
      EXPECT_NE(r.output.find("key '" + key + "'"), std::string::npos) << r.output;
      EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
      EXPECT_NE(r.output.find("\n  fix: "), std::string::npos) << r.output;
      EXPECT_EQ(r.output.find("Do you really want"), std::string::npos) << r.output;
      run_output = r.output;
    }
    EXPECT_FALSE(fs::exists(out_dir_));
    EXPECT_FALSE(fs::exists(out_dir_.string() + ".partial"));
    return run_output;
  }

  const testing::ScratchFolder scratch_{
      "absurd_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())};
  const fs::path dir_ = scratch_.path, out_dir_ = dir_ / "result";
};

// Used to end in an uncaught Gmsh exception thrown inside Gmsh's OpenMP surface meshing (exit
// 134, in check and run).
TEST_F(AbsurdInputTest, PlateOfAbsurdSizeIsRefusedBeforeGmsh) {
  for (const std::string length : {"1e30 mm", "1e12 mm"}) {
    SCOPED_TRACE(length);
    expect_refused(case_with(R"(shape = { kind = "plate", size = ["10 mm", ")" + length +
                             R"(", "10 mm"], element_size = "5 mm" })"),
                   "part[1].shape.size", "outside what blunt meshes (1e-06 m to 100 m)");
  }
}

// Used to make Gmsh ask "Do you really want to continue?" and wait for an answer on stdin,
// which here is a pipe that stays open: a question fails the test by its timeout.
TEST_F(AbsurdInputTest, SphereOfAbsurdRadiusNeverPrompts) {
  expect_refused(
      case_with(R"(shape = { kind = "sphere", radius = "1e30 mm", element_size = "5 mm" })"),
      "part[1].shape.radius", "the radius is 1e+27 m, outside what blunt meshes");
}

TEST_F(AbsurdInputTest, SurfaceOfAbsurdScaleIsRefusedBeforeGmsh) {
  fs::copy_file(fs::path(BLUNT_SOURCE_DIR) / "tests/data/cube_closed.obj", dir_ / "cube.obj");
  expect_refused(
      case_with(R"(surface = { file = "cube.obj", scale = "1e30 mm", element_size = "5 mm" })"),
      "part[1].surface.scale",
      "the surface's bounding-box diagonal is 1.732e+27 m, outside what blunt meshes");
}

// Used to run for 30 s into std::bad_alloc.
TEST_F(AbsurdInputTest, BlockOfABillionTetrahedraIsRefusedAtOnce) {
  const auto start = std::chrono::steady_clock::now();
  const std::string out = expect_refused(
      case_with(
          R"(block = { origin = [0, 0, 0], size = ["1 m", "1 m", "1 m"], divisions = [1000, 1000, 166] })"),
      "part[1].block.divisions",
      "part 'bar' would have 9.96e+08 tetrahedra (6 per cell of its divisions)");
  EXPECT_NE(out.find("the limit is 4000000 tetrahedra ([run] max_elements)"), std::string::npos)
      << out;
  EXPECT_NE(out.find("GB of memory"), std::string::npos) << out;
  EXPECT_NE(out.find("raise max_elements in [run]"), std::string::npos) << out;
  EXPECT_LT(std::chrono::steady_clock::now() - start, 20s);
}

// Used to mesh for minutes: the estimate refuses it before Gmsh runs.
TEST_F(AbsurdInputTest, FineSphereIsRefusedByItsEstimate) {
  const std::string out = expect_refused(
      case_with(R"(shape = { kind = "sphere", radius = "100 mm", element_size = "0.05 mm" })"),
      "part[1].shape.element_size", "part 'bar' would have about 1.71e+11 tetrahedra");
  EXPECT_NE(out.find("estimated from its volume, 0.00419 m^3, at element size 5e-05 m"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("use an element size about 35 times larger"), std::string::npos) << out;
}

// The limit is the case's: a lower one refuses the 96-tetrahedron bar, a higher one lets a
// model through that the default refuses.
TEST_F(AbsurdInputTest, MaxElementsIsTheCasesLimit) {
  expect_refused(case_with(bar_block, "", "max_elements = 50\n"), "part[1].block.divisions",
                 "the limit is 50 tetrahedra ([run] max_elements)");
  const std::string big =
      R"(block = { origin = [0, 0, 0], size = ["100 mm", "100 mm", "100 mm"], divisions = [100, 100, 70] })";
  expect_refused(case_with(big), "part[1].block.divisions", "would have 4.2e+06 tetrahedra");
  const std::string raised = write_case(case_with(
      R"(block = { origin = [0, 0, 0], size = ["100 mm", "10 mm", "10 mm"], divisions = [8, 1, 2] })",
      "", "max_elements = 96\n"));
  const testing::ExecutableResult ok =
      testing::run_executable({BLUNT_EXECUTABLE, "check", raised}, 60s);
  EXPECT_EQ(ok.exit_code, exit_code::ok) << ok.output;
}

// Used to pass check (first step 2.4e-149 us) and then run without end and without a word.
TEST_F(AbsurdInputTest, AnAbsurdModulusIsRefusedByTheStepBudget) {
  std::string text = case_with(bar_block);
  text.replace(text.find("E = \"210 GPa\""), std::string("E = \"210 GPa\"").size(),
               "E = \"1e308 Pa\"");
  const std::string out = expect_refused(text, "run.max_steps", "steps ([run] max_steps)");
  EXPECT_NE(out.find("set by part 'bar'"), std::string::npos) << out;
  EXPECT_NE(out.find("check the material of part 'bar'"), std::string::npos) << out;
}

TEST_F(AbsurdInputTest, AnAbsurdEndTimeIsRefusedByTheStepBudget) {
  std::string text = case_with(bar_block);
  text.replace(text.find("end_time = \"20 us\""), std::string("end_time = \"20 us\"").size(),
               "end_time = \"2e+300 us\"");
  expect_refused(text, "run.max_steps", "the limit is 10000000 steps ([run] max_steps)");
}

// The budget is the case's: the 20 us bar takes some tens of steps, refused under a limit of 5,
// run under the default.
TEST_F(AbsurdInputTest, MaxStepsIsTheCasesLimit) {
  expect_refused(case_with(bar_block, "", "max_steps = 5\n"), "run.max_steps",
                 "the limit is 5 steps ([run] max_steps)");
  const testing::ExecutableResult ok =
      testing::run_executable({BLUNT_EXECUTABLE, "check", write_case(case_with(bar_block))}, 60s);
  EXPECT_EQ(ok.exit_code, exit_code::ok) << ok.output;
}

// The README promises 1 um to 100 m for every body dimension; a block's size was not checked.
TEST_F(AbsurdInputTest, BlockOfAbsurdSizeIsRefused) {
  for (const std::string size : {"1e-9 m", "80 km"}) {
    SCOPED_TRACE(size);
    expect_refused(case_with(R"(block = { origin = [0, 0, 0], size = [")" + size +
                             R"(", "10 mm", "10 mm"], divisions = [8, 1, 2] })"),
                   "part[1].block.size", "component x");
  }
}

TEST_F(AbsurdInputTest, HistoryPointFarFromEveryPartIsRefused) {
  const std::string out =
      expect_refused(case_with(bar_block, "[[history]]\nname = \"far\"\nnode = [\"10 m\", 0, 0]\n"),
                     "history[1].node",
                     "history 'far': the point [1e+04 mm, 0 mm, 0 mm] is 9900 mm from the nearest "
                     "node (of part 'bar', at [100 mm, 0 mm, 0 mm]), farther than the 16.77 mm "
                     "elements there");
  // A point on the surface or a little off it (less than an element) still takes its node.
  const std::string near = write_case(case_with(
      bar_block, "[[history]]\nname = \"tip\"\nnode = [\"105 mm\", \"5 mm\", \"5 mm\"]\n"));
  const testing::ExecutableResult ok =
      testing::run_executable({BLUNT_EXECUTABLE, "check", near}, 60s);
  EXPECT_EQ(ok.exit_code, exit_code::ok) << ok.output;
}

TEST_F(AbsurdInputTest, NumberOutOfRangeForADoubleSaysSo) {
  const std::string text = case_with(bar_block);
  const auto with_E = [&](const std::string& E) {
    std::string t = text;
    t.replace(t.find("E = \"210 GPa\""), std::string("E = \"210 GPa\"").size(), "E = " + E);
    return t;
  };
  expect_refused(with_E("\"1e400 Pa\""), "material[1].E",
                 "the number in '1e400 Pa' is out of range for a double");
  // toml++ refuses a bare 1e400 as a syntax error, which names the line but no key.
  const std::string path = write_case(with_E("1e400"));
  const testing::ExecutableResult r =
      testing::run_executable({BLUNT_EXECUTABLE, "check", path}, 60s);
  EXPECT_EQ(r.exit_code, exit_code::input) << r.output;
  EXPECT_NE(r.output.find("case.toml:9:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the number is out of range for a double"), std::string::npos)
      << r.output;
}

TEST_F(AbsurdInputTest, OutputFolderUnderAFileIsRefusedBeforeTheRun) {
  const std::string path = write_case(case_with(bar_block));
  std::ofstream(dir_ / "somefile") << "not a folder\n";
  const fs::path out = dir_ / "somefile" / "out";
  const testing::ExecutableResult r =
      testing::run_executable({BLUNT_EXECUTABLE, "run", path, "-o", out.string()}, 60s);
  EXPECT_EQ(r.exit_code, exit_code::input) << r.output;
  EXPECT_NE(r.output.find(out.string() + ": the output directory cannot be made: '" +
                          (dir_ / "somefile").string() + "' is a file, not a folder"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("fix: choose an output directory in a folder you can write, with -o"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find(".partial"), std::string::npos) << r.output;
}

TEST_F(AbsurdInputTest, OutputFolderInAReadOnlyFolderIsRefusedBeforeTheRun) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders; see the test above";
  const std::string path = write_case(case_with(bar_block));
  const fs::path locked = dir_ / "locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  const fs::path out = locked / "out";
  const testing::ExecutableResult r =
      testing::run_executable({BLUNT_EXECUTABLE, "run", path, "-o", out.string()}, 60s);
  EXPECT_EQ(r.exit_code, exit_code::input) << r.output;
  EXPECT_NE(r.output.find(out.string() + ": the output directory cannot be made in '" +
                          locked.string() + "': Permission denied"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

} // namespace
} // namespace blunt
