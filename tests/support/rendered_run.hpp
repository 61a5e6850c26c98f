// A finished run with figures for the render and report tests: the pulled rubber bar
// (tests/support/pulled_bar_case.hpp) to 18 ms with frames every 2 ms and [injury] on the bar,
// run through `blunt run` into a fresh folder. At 18 ms its log strain is about
// ln(1 + 0.5 m/s (18 - 1.3) ms / 20 mm) = 0.349, nearly uniform.
#pragma once

#include "app/commands/cli.hpp"
#include "tests/support/pulled_bar_case.hpp"
#include "tests/support/scratch_folder.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace blunt::testing {

inline std::string rendered_bar_case() {
  return pulled_rubber_bar(R"([run]
end_time = "18 ms"
frame_interval = "2 ms"
history_interval = "0.2 ms"
)",
                           "[6, 3, 3]",
                           R"(
[[history]]
name = "pull"
node = ["20 mm", "5 mm", "5 mm"]

[injury]
organ = "bar"
)");
}

// Runs the case into `folder`/out (the caller's ScratchFolder, which removes it all when the test
// is done); returns that folder, or an empty path with the run's messages in `log` when the run
// failed.
inline std::filesystem::path run_rendered_bar(const ScratchFolder& folder, std::string& log,
                                              const std::vector<std::string>& extra = {}) {
  namespace fs = std::filesystem;
  const fs::path& root = folder.path;
  const fs::path case_file = root / "pulled_bar.toml";
  std::ofstream(case_file) << rendered_bar_case();
  std::vector<std::string> args{"blunt", "run", case_file.string(), "-o", (root / "out").string(),
                                "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::ostringstream out, err;
  const int code = run_cli(args, out, err);
  log = out.str() + err.str();
  return code == exit_code::ok ? root / "out" : fs::path();
}

} // namespace blunt::testing
