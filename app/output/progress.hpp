// The progress of a long run:
//   t = 0.412 ms / 1 ms (41%)  12034 steps  8.1k steps/s  ETA 2 s
// On a terminal one line, rewritten in place with '\r'. In a log (a file, a batch job's
// output: stderr is not a terminal) one plain line at every 5 % of the simulated time, or after
// a minute without one, as solvers' message files have it; the caller decides (isatty).
#pragma once

#include "model/data/observer.hpp"

#include <ostream>
#include <string>

namespace blunt {

enum class ProgressStyle { terminal, log };

class ProgressLine : public Observer {
public:
  explicit ProgressLine(std::ostream& out, ProgressStyle style = ProgressStyle::terminal)
      : out_(out), style_(style) {}

  void on_progress(const Progress& p) override;
  // Ends the line so that what follows starts on a fresh one.
  void finish();

private:
  // In a log: whether p is at a new 5 % step of the simulated time or a minute after the last.
  bool due_in_log(const Progress& p) const;

  std::ostream& out_;
  ProgressStyle style_;
  bool shown_ = false;
  long logged_step_ = -1;  // the last logged 5 % step of the simulated time
  double logged_wall_ = 0; // wall seconds of the last logged line
};

// The text of one progress line (without '\r'), for tests.
std::string progress_text(const Progress& p);

// "1.5 ms", "12 us", "3.2 s": a time in the unit that reads best.
std::string readable_time(double seconds);

} // namespace blunt
