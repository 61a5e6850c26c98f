// What a run hands to the outside world while it goes: the frame topology once, history rows,
// frames and progress. Writers, injury accumulators and renderers are observers; nothing
// downstream reaches into the solver.
#pragma once

#include "model/data/frame.hpp"

#include <span>
#include <string>
#include <vector>

namespace blunt {

struct Progress {
  real time = 0;
  real end_time = 0;
  long steps = 0;
  double wall_seconds = 0;
};

class Observer {
public:
  virtual ~Observer() = default;
  virtual void on_start(const FrameTopology&, const std::vector<std::string>& /*history_columns*/) {
  }
  virtual void on_history(std::span<const real> /*row, same order as the columns*/) {}
  virtual void on_frame(const Frame&) {}
  virtual void on_progress(const Progress&) {}
};

} // namespace blunt
