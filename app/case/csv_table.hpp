// A small CSV reader for measured-data tables and blunt's own histories.csv: a header row, then
// rows of fields; lines starting with '#' are comments (the data files carry their source
// there); fields may be double-quoted ("a, b" and "" for a quote).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace blunt {

struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> row_lines; // 1-based line of each row in the file

  int column(const std::string& name) const; // -1 when absent
  // The numeric column, or throws InputError naming the file, the row's line and the column.
  std::vector<double> numbers(const std::string& name) const;
};

// Throws InputError when the file cannot be read or a row has the wrong number of fields.
CsvTable read_csv(const std::string& path);

// Field as a number, nullopt when empty or not a number.
std::optional<double> parse_number(const std::string& field);

} // namespace blunt
