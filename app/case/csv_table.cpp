#include "app/case/csv_table.hpp"

#include "model/core/error.hpp"

#include <charconv>
#include <fstream>

namespace blunt {

namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

} // namespace

std::optional<double> parse_number(const std::string& field) {
  size_t start = field.find_first_not_of(' ');
  size_t end = field.find_last_not_of(' ');
  if (start == std::string::npos) return std::nullopt;
  double v = 0;
  const char* first = field.data() + start;
  const char* last = field.data() + end + 1;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return v;
}

int CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const int c = column(name);
  if (c < 0) {
    std::string known;
    for (const std::string& h : header)
      known += (known.empty() ? "" : ", ") + h;
    throw InputError({file, 1, name}, "no column '" + name + "'", "columns are: " + known);
  }
  std::vector<double> out;
  for (size_t r = 0; r < rows.size(); ++r) {
    const std::optional<double> v = parse_number(rows[r][c]);
    if (!v)
      throw InputError({file, row_lines[r], name},
                       "'" + rows[r][c] + "' in column '" + name + "' is not a number",
                       "correct the table");
    out.push_back(*v);
  }
  return out;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError({path, 0, ""}, "cannot read the table",
                     "check the path (relative paths are taken from the file that names it)");
  CsvTable t;
  t.file = path;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields = split_fields(line);
    if (t.header.empty()) {
      t.header = std::move(fields);
      continue;
    }
    if (fields.size() != t.header.size())
      throw InputError({path, number, ""},
                       "row has " + std::to_string(fields.size()) + " fields, the header " +
                           std::to_string(t.header.size()),
                       "quote fields that contain commas");
    t.rows.push_back(std::move(fields));
    t.row_lines.push_back(number);
  }
  return t;
}

} // namespace blunt
