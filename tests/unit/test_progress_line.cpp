// The progress of a run: in place on a terminal, one plain line every 5 % of the simulated time
// (or after a quiet minute) in a log, so a run whose output goes to a file says how far it is.
#include "app/output/progress.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace blunt {
namespace {

long lines_of(const std::string& text) {
  return std::count(text.begin(), text.end(), '\n');
}

TEST(ProgressLine, ALogGetsOneLineAtEveryFivePercentOfTheSimulatedTime) {
  std::ostringstream log;
  ProgressLine line(log, ProgressStyle::log);
  for (int k = 0; k < 200; ++k) // 0.5 % steps of 10 ms, 0.1 s of wall time apart
    line.on_progress(Progress{0.01 * k / 200, 0.01, 64L * k, 0.1 * k});
  line.finish();
  const std::string text = log.str();
  EXPECT_EQ(lines_of(text), 20); // 0, 5, ..., 95 %
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.rfind("progress: t = 0 s / 10 ms (0%)", 0), 0u) << text;
  EXPECT_NE(text.find(" / 10 ms (95%)"), std::string::npos) << text;
}

TEST(ProgressLine, ALogGetsALineAfterAQuietMinuteWithinOneStep) {
  std::ostringstream log;
  ProgressLine line(log, ProgressStyle::log);
  line.on_progress(Progress{0.001, 1.0, 10, 1});  // 0.1 %: the first line
  line.on_progress(Progress{0.002, 1.0, 20, 30}); // same 5 % step, 29 s later: none
  line.on_progress(Progress{0.003, 1.0, 30, 61}); // 60 s after the first: one
  line.on_progress(Progress{0.004, 1.0, 40, 90}); // 29 s after that: none
  EXPECT_EQ(lines_of(log.str()), 2) << log.str();
}

TEST(ProgressLine, ATerminalGetsOneLineRewrittenInPlace) {
  std::ostringstream term;
  ProgressLine line(term, ProgressStyle::terminal);
  for (int k = 1; k <= 10; ++k)
    line.on_progress(Progress{0.001 * k, 0.01, 64L * k, 0.1 * k});
  const std::string text = term.str();
  EXPECT_EQ(lines_of(text), 0);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 10);
  line.finish();
  EXPECT_EQ(lines_of(term.str()), 1);
}

} // namespace
} // namespace blunt
