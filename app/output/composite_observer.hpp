// Forwards every event of a run to several observers, in the order they were added.
#pragma once

#include "model/data/observer.hpp"

#include <vector>

namespace blunt {

class CompositeObserver : public Observer {
public:
  void add(Observer& o) { observers_.push_back(&o); }

  void on_start(const FrameTopology& topology, const std::vector<std::string>& columns) override {
    for (Observer* o : observers_)
      o->on_start(topology, columns);
  }
  void on_history(std::span<const real> row) override {
    for (Observer* o : observers_)
      o->on_history(row);
  }
  void on_frame(const Frame& frame) override {
    for (Observer* o : observers_)
      o->on_frame(frame);
  }
  void on_progress(const Progress& p) override {
    for (Observer* o : observers_)
      o->on_progress(p);
  }

private:
  std::vector<Observer*> observers_; // not owned; they outlive the run
};

} // namespace blunt
