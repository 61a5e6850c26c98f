// The subcommands behind the command line (app/commands/cli.cpp parses, these do the work).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace blunt {

struct RunOptions {
  std::string case_path;
  std::string output_dir;             // empty: out/<case-stem>
  int threads = -1;                   // < 0: as the case file says
  bool quiet = false;                 // no progress line and no summary on stdout
  bool progress_on_terminal = false;  // stderr is a terminal: one line rewritten in place;
                                      // otherwise (unless quiet) a log line every 5 %
  std::vector<std::string> overrides; // "key=value", --set (app/case/case_overrides.hpp)
  bool figures = true;                // figures/ and report.html (app/figures/run_figures.hpp)
};

// Validates everything (case file, model, output directory) before writing anything, runs, and
// writes histories.csv, frames/, report.json and (unless options.figures is false) figures/ and
// report.html. Returns an exit_code.
int run_command(const RunOptions& options, std::ostream& out, std::ostream& err);

// Parses the case and builds the model, without running or writing; with lanczos_steps > 0 also
// prints the assembled critical step (model/solver/assembled_step.hpp). Returns an exit_code.
int check_command(const std::string& case_path, const std::vector<std::string>& overrides,
                  int lanczos_steps, std::ostream& out, std::ostream& err);

} // namespace blunt
