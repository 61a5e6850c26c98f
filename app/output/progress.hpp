// The progress line of a long run, rewritten in place with '\r':
//   t = 0.412 ms / 1 ms (41%)  12034 steps  8.1k steps/s  ETA 2 s
// Only for a terminal: the caller decides (isatty) whether to attach it at all.
#pragma once

#include "model/data/observer.hpp"

#include <ostream>
#include <string>

namespace blunt {

class ProgressLine : public Observer {
public:
  explicit ProgressLine(std::ostream& out) : out_(out) {}

  void on_progress(const Progress& p) override;
  // Ends the line so that what follows starts on a fresh one.
  void finish();

private:
  std::ostream& out_;
  bool shown_ = false;
};

// The text of one progress line (without '\r'), for tests.
std::string progress_text(const Progress& p);

// "1.5 ms", "12 us", "3.2 s": a time in the unit that reads best.
std::string readable_time(double seconds);

} // namespace blunt
