// The content key of a case (app/case/case_content_key.hpp): the same for the same keys and mesh
// bytes wherever they lie and however the file is laid out; another for another value, another
// mesh or another override.
#include "../support/scratch_folder.hpp"
#include "app/case/case_content_key.hpp"
#include "app/case/case_file.hpp"
#include "app/commands/cli.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <sstream>

namespace blunt {
namespace {

namespace fs = std::filesystem;

// A part on the mesh file beside the case (relative path), with `extra` at the end of [run].
std::string case_text(const std::string& extra = "") {
  return R"(title = "keyed"
[run]
end_time = "1 ms"
)" + extra +
         R"(
[[material]]
name = "gel"
law = "elastic"
density = "1000 kg/m^3"
E = "50 kPa"
nu = 0.45

[[part]]
name = "soft"
material = "gel"
mesh = { file = "cube.msh", group = "soft", scale = "10 mm" }
)";
}

// The case in its own folder with a copy of the two-part cube mesh; returns its path.
std::string place(const fs::path& folder, const std::string& text) {
  fs::create_directories(folder);
  fs::copy_file(fs::path(BLUNT_SOURCE_DIR) / "tests/data/cube_two_parts.msh", folder / "cube.msh",
                fs::copy_options::overwrite_existing);
  const fs::path file = folder / "case.toml";
  std::ofstream(file) << text;
  return file.string();
}

std::string key_of(const std::string& file, const std::vector<CaseOverride>& overrides = {}) {
  FileHashes files;
  return case_content_key(read_case_file(file, overrides), files);
}

TEST(CaseContentKey, TheSameInputsInAnotherFolderOrLayoutGiveTheSameKey) {
  const testing::ScratchFolder scratch("content_key");
  const std::string here = place(scratch.path / "a", case_text());
  const std::string key = key_of(here);
  EXPECT_EQ(key.size(), 64u);
  // Another folder, a comment and other spacing: the same inputs.
  EXPECT_EQ(key_of(place(scratch.path / "elsewhere/b",
                         "# a copy\n" + case_text("\n\n# nothing changed\n"))),
            key);
  // The mesh by its absolute path: the same bytes.
  std::string absolute = case_text();
  absolute.replace(absolute.find("\"cube.msh\""), 10,
                   "\"" + (scratch.path / "a" / "cube.msh").string() + "\"");
  EXPECT_EQ(key_of(place(scratch.path / "c", absolute)), key);
  // An override that sets what the file already says.
  EXPECT_EQ(key_of(here, {{"run.end_time", "\"1 ms\""}}), key);
}

TEST(CaseContentKey, AnotherValueMeshOrOverrideGivesAnotherKey) {
  const testing::ScratchFolder scratch("content_key_differs");
  const std::string here = place(scratch.path / "a", case_text());
  const std::string key = key_of(here);
  EXPECT_NE(key_of(place(scratch.path / "b", case_text("frame_interval = \"0.5 ms\"\n"))), key);
  EXPECT_NE(key_of(here, {{"material[gel].E", "\"60 kPa\""}}), key);
  // One byte more in the mesh file (a trailing newline Gmsh ignores): other bytes, another key.
  const std::string moved = place(scratch.path / "c", case_text());
  std::ofstream(scratch.path / "c" / "cube.msh", std::ios::app) << "\n";
  EXPECT_NE(key_of(moved), key);
}

// A sweep or calibration keys its runs by the identity of the blunt that runs them, which it
// reads from that binary's --version: the two must be the same string, and another program
// gives another key for the same content.
TEST(CaseContentKey, TheProgramIsPartOfTheKeyAsVersionPrintsIt) {
  std::ostringstream out, err;
  EXPECT_EQ(run_cli({"blunt", "--version"}, out, err), 0);
  EXPECT_EQ(out.str(), program_identity() + "\n");
  const testing::ScratchFolder scratch("content_key_program");
  FileHashes files;
  const Case c = read_case_file(place(scratch.path, case_text()));
  const std::string digest = case_content_digest(c, files);
  EXPECT_EQ(case_content_key(c, files), content_key(program_identity(), digest));
  EXPECT_NE(content_key("0.1.0 (000000000000)", digest), content_key(program_identity(), digest));
}

} // namespace
} // namespace blunt
