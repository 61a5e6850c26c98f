#include "app/output/history_writer.hpp"

#include <array>
#include <charconv>
#include <stdexcept>

namespace blunt {

HistoryWriter::HistoryWriter(std::string path) : path_(std::move(path)) {}

void HistoryWriter::on_start(const FrameTopology&, const std::vector<std::string>& columns) {
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot open '" + path_ + "' for writing");
  for (std::size_t i = 0; i < columns.size(); ++i)
    out_ << (i ? "," : "") << columns[i];
  out_ << '\n';
  columns_ = columns.size();
}

void HistoryWriter::on_history(std::span<const real> row) {
  if (row.size() != columns_)
    throw std::logic_error("history row has " + std::to_string(row.size()) + " values for " +
                           std::to_string(columns_) + " columns");
  std::array<char, 32> buffer{};
  std::string line;
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i) line += ',';
    const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), row[i]);
    line.append(buffer.data(), r.ptr);
  }
  line += '\n';
  out_ << line;
  ++rows_;
  // A run that dies later keeps its rows; flushing every row would cost more than the step.
  if (rows_ % 256 == 0) out_.flush();
}

void HistoryWriter::finish() {
  if (!out_.is_open()) return;
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) throw std::runtime_error("error while writing '" + path_ + "' (disk full?)");
}

} // namespace blunt
