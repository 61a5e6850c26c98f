// place = { above } may name a part defined further down the file, and a chain of placements is
// laid in the order it depends on, whatever the file's order: each part rests `gap` above the
// top of the one under it once that one is where it stays; a ring of placements is refused.
#include "app/case/case_file.hpp"
#include "model/build/build_model.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <limits>
#include <string>

namespace blunt {
namespace {

std::string stacked(const std::string& base_place) {
  const auto block = [](const std::string& name, const std::string& place) {
    return "[[part]]\nname = \"" + name +
           "\"\nmaterial = \"rubber\"\nblock = { origin = [0, 0, 0], size = [0.01, 0.01, 0.01], "
           "divisions = [1, 1, 1] }\n" +
           place + "\n";
  };
  return "[run]\nend_time = \"1 us\"\n[[material]]\nname = \"rubber\"\nlaw = \"elastic\"\n"
         "density = 1000\nE = \"1 MPa\"\nnu = 0.3\n" +
         block("top", "place = { above = \"middle\", gap = \"1 mm\" }") +
         block("middle", "place = { above = \"base\", gap = \"2 mm\" }") +
         block("base", base_place);
}

// The lowest and highest z of part `name`'s nodes.
std::pair<real, real> z_range(const Model& m, const Case& c, const std::string& name) {
  const auto p = std::find_if(c.parts.begin(), c.parts.end(),
                              [&](const PartCase& q) { return q.name == name; }) -
                 c.parts.begin();
  real lo = std::numeric_limits<real>::infinity(), hi = -lo;
  for (const index_t n : m.part_nodes[static_cast<std::size_t>(p)]) {
    lo = std::min(lo, m.x0[static_cast<std::size_t>(n)].z());
    hi = std::max(hi, m.x0[static_cast<std::size_t>(n)].z());
  }
  return {lo, hi};
}

TEST(PlacementOrder, AChainNamedDownTheFileIsLaidFromTheBottomUp) {
  const Case c = parse_case_text(stacked(""), "stack.toml");
  const auto model = build_model(c, nullptr);
  const auto [base_lo, base_hi] = z_range(*model, c, "base");
  const auto [middle_lo, middle_hi] = z_range(*model, c, "middle");
  const auto [top_lo, top_hi] = z_range(*model, c, "top");
  EXPECT_NEAR(base_lo, 0, 1e-15);
  EXPECT_NEAR(middle_lo, base_hi + 0.002, 1e-12);
  EXPECT_NEAR(top_lo, middle_hi + 0.001, 1e-12); // on the middle block where it rests
  EXPECT_NEAR(top_hi - top_lo, 0.01, 1e-12);
}

TEST(PlacementOrder, ARingOfPlacementsIsRefused) {
  const Case c =
      parse_case_text(stacked("place = { above = \"top\", gap = \"1 mm\" }"), "stack.toml");
  try {
    build_model(c, nullptr);
    ADD_FAILURE() << "a ring of placements was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a ring of parts each above the next"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("stack.toml"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace blunt
