// histories.csv: a header from the run's history columns, then one row per history event.
// Values are written in the shortest form that reads back to the same double, so the CSV holds
// exactly what the solver computed.
#pragma once

#include "model/data/observer.hpp"

#include <fstream>
#include <string>

namespace blunt {

class HistoryWriter : public Observer {
public:
  explicit HistoryWriter(std::string path);

  void on_start(const FrameTopology&, const std::vector<std::string>& columns) override;
  void on_history(std::span<const real> row) override;

  long rows() const { return rows_; }
  // Flushes and closes; throws std::runtime_error when anything failed to reach the disk.
  void finish();

private:
  std::string path_;
  std::ofstream out_;
  std::size_t columns_ = 0;
  long rows_ = 0;
};

} // namespace blunt
