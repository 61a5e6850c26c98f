// Runs the cases of a validation set as separate `blunt run` processes, a number at a time,
// each writing its own output folder and log.
#pragma once

#include <chrono>
#include <filesystem>
#include <ostream>
#include <string>
#include <sys/types.h>
#include <vector>

namespace blunt {

struct CaseRun {
  std::string id;
  size_t row = 0; // in the set's data table
  std::filesystem::path input, output, log;
  pid_t pid = -1;
  int exit_status = -1;
  double wall_seconds = 0;
  std::chrono::steady_clock::time_point started;
  int threads = 1;
  std::vector<std::string> extra_args; // after the standard ones, e.g. --set key=value
};

// Runs `exe run <input> -o <output> --threads <threads> --quiet <extra_args>` for every run, `jobs`
// at a time, with stdout and stderr in its log; records each exit status and wall time and prints a
// line per finished case to `out`.
void run_all(const std::string& exe, std::vector<CaseRun>& runs, int jobs, std::ostream& out);

// The program_identity() of the blunt at `exe` (its `--version` line); this one's for
// "/proc/self/exe". Throws std::runtime_error when it cannot be run or prints nothing.
std::string program_identity_of(const std::string& exe);

} // namespace blunt
