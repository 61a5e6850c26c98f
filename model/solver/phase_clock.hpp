// A stopwatch per phase of the time loop, owned by the run (Laghos' TimingData): each lap books
// the time since the previous lap on one phase, so the phases never overlap and never add up to
// more than the wall time.
#pragma once

#include "model/data/summary.hpp"

#include <chrono>

namespace blunt {

class PhaseClock {
public:
  void lap(double PhaseSeconds::*phase) {
    const auto now = std::chrono::steady_clock::now();
    seconds_.*phase += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  // Starts the next lap now, booking the time since the last one nowhere.
  void skip() { last_ = std::chrono::steady_clock::now(); }
  const PhaseSeconds& seconds() const { return seconds_; }

private:
  PhaseSeconds seconds_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

} // namespace blunt
