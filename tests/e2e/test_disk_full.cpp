// A disk that fills up while a run writes, on a real tmpfs of a chosen size (mounted by the test,
// which needs root or CAP_SYS_ADMIN; skipped, saying why, where it cannot mount one). At the
// frames: exit 4, nothing half-written kept, the previous result untouched. At the figures: no
// truncated image and no stray temporary stays, and every warning is in report.json.
#include "app/commands/cli.hpp"
#include "app/figures/figure_files.hpp"
#include "app/output/exit_codes.hpp"
#include "tests/support/scratch_folder.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/mount.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

const std::string kCase = std::string(BLUNT_SOURCE_DIR) + "/cases/examples/steel_bar.toml";

// What a result folder takes on a tmpfs: every file rounded up to whole 4 KiB pages.
std::uintmax_t pages_of(const fs::path& dir) {
  std::uintmax_t bytes = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) bytes += (e.file_size() + 4095) / 4096 * 4096;
  return bytes;
}

int run(const std::vector<std::string>& extra, const fs::path& out_dir, std::string& log) {
  std::vector<std::string> args{"blunt", "run", kCase, "-o", out_dir.string(), "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::ostringstream out, err;
  const int code = run_cli(args, out, err);
  log = out.str() + err.str();
  return code;
}

// A tmpfs of `bytes` at `path`, unmounted at the end.
struct SmallDisk {
  fs::path path;
  bool mounted = false;
  std::string why;
  SmallDisk(fs::path at, std::uintmax_t bytes) : path(std::move(at)) {
    fs::create_directories(path);
    const std::string options = "size=" + std::to_string(bytes);
    mounted = ::mount("tmpfs", path.c_str(), "tmpfs", 0, options.c_str()) == 0;
    if (!mounted) why = std::strerror(errno);
  }
  ~SmallDisk() {
    if (mounted) ::umount2(path.c_str(), MNT_DETACH);
  }
};

// The sizes of the bar's result with and without its figures, measured here, so that the disks
// below fill up where each test wants them to.
struct ResultSizes {
  std::uintmax_t without_figures = 0, with_figures = 0;
};
ResultSizes measure(const fs::path& scratch) {
  ResultSizes s;
  std::string log;
  EXPECT_EQ(run({"--no-figures"}, scratch / "bare", log), exit_code::ok) << log;
  EXPECT_EQ(run({}, scratch / "full", log), exit_code::ok) << log;
  s.without_figures = pages_of(scratch / "bare");
  s.with_figures = pages_of(scratch / "full");
  return s;
}

TEST(DiskFull, AtTheFramesNothingHalfWrittenStaysAndThePreviousResultStands) {
  const testing::ScratchFolder scratch("disk_full_frames");
  const ResultSizes sizes = measure(scratch.path);
  // Room for one result and half another: the second run fills the disk while it writes.
  SmallDisk disk(scratch.path / "disk", sizes.without_figures * 3 / 2);
  if (!disk.mounted) GTEST_SKIP() << "cannot mount a tmpfs here: " << disk.why;
  const fs::path out = disk.path / "out";
  std::string log;
  ASSERT_EQ(run({"--no-figures"}, out, log), exit_code::ok) << log;
  std::ifstream before_file(out / "report.json");
  const std::string before((std::istreambuf_iterator<char>(before_file)), {});
  EXPECT_EQ(run({"--no-figures", "--set", "title=\"second\""}, out, log), exit_code::failure)
      << log;
  EXPECT_NE(log.find("disk full"), std::string::npos) << log;
  EXPECT_NE(log.find("nothing of them was kept"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(disk.path / "out.partial"));
  EXPECT_FALSE(fs::exists(disk.path / "out.lock"));
  std::ifstream after_file(out / "report.json");
  const std::string after((std::istreambuf_iterator<char>(after_file)), {});
  EXPECT_EQ(after, before);
}

TEST(DiskFull, AtTheFiguresNoBrokenFileStaysAndEveryWarningIsInTheReport) {
  const testing::ScratchFolder scratch("disk_full_figures");
  const ResultSizes sizes = measure(scratch.path);
  ASSERT_GT(sizes.with_figures, sizes.without_figures + 64 * 1024);
  // Room for the results and half the figures.
  SmallDisk disk(scratch.path / "disk",
                 sizes.without_figures + (sizes.with_figures - sizes.without_figures) / 2);
  if (!disk.mounted) GTEST_SKIP() << "cannot mount a tmpfs here: " << disk.why;
  const fs::path out = disk.path / "out";
  std::string log;
  EXPECT_EQ(run({}, out, log), exit_code::ok) << log; // the run's results are whole
  ASSERT_TRUE(fs::exists(out / "report.json")) << log;
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(out / "report.json"));
  EXPECT_TRUE(report["run"]["completed"].get<bool>());
  size_t figure_warnings = 0;
  for (const auto& w : report["run"]["warnings"])
    figure_warnings += w.get<std::string>().rfind("figures", 0) == 0;
  EXPECT_GT(figure_warnings, 0u) << report["run"]["warnings"];
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(figure_file_complete(e.path())) << name;
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
    EXPECT_EQ(name.find(".gnuplot"), std::string::npos) << name;
  }
  EXPECT_FALSE(fs::exists(disk.path / "out.partial"));
}

} // namespace
} // namespace blunt
