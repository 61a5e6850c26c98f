// One number as text, printf-style (for example "%.4g"): the formatter that reports, help texts
// and messages share instead of each keeping its own buffer and snprintf.
#pragma once

#include <cstdio>
#include <string>

namespace blunt {

inline std::string number_text(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

} // namespace blunt
