// Small case-file texts for the parser tests: a [run], a steel material, a bar part, and the
// minimal case made of the three.
#pragma once

#include <algorithm>
#include <gtest/gtest.h>
#include <string>

namespace blunt::testing {

inline const std::string run_block = R"([run]
end_time = "1 ms"
)";

inline const std::string steel = R"(
[[material]]
name = "steel"
law = "elastic"
density = "7850 kg/m^3"
E = "210 GPa"
nu = 0.3
)";

inline const std::string bar = R"(
[[part]]
name = "bar"
material = "steel"
block = { origin = [0, 0, 0], size = ["100 mm", "10 mm", "10 mm"], divisions = [20, 2, 2] }
)";

inline const std::string minimal = run_block + steel + bar;

// A [run] and a cortical-bone-like plastic material, and a one-cell part of it.
inline const std::string plastic_rib = run_block + R"(
[[material]]
name = "rib"
law = "plastic_kinematic"
density = 2000
E = "11.5 GPa"
nu = 0.3
sigma_y = "88 MPa"
)";
inline const std::string rib_part = R"(
[[part]]
name = "rib"
material = "rib"
block = { size = [1, 1, 1], divisions = [1, 1, 1] }
)";

// 1-based number of the first line of `text` containing `needle`.
inline int line_with(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

// `text` with the first `from` replaced by `to` (a test failure when there is none).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// `text` with `added` inserted just before the first `anchor`.
inline std::string inserted_before(std::string text, const std::string& anchor,
                                   const std::string& added) {
  const std::size_t at = text.find(anchor);
  EXPECT_NE(at, std::string::npos) << anchor;
  if (at != std::string::npos) text.insert(at, added);
  return text;
}

} // namespace blunt::testing
