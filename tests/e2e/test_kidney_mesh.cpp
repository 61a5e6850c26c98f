// Kidney 5 of the Umale set (seed 000 Table 2: 73 g at 2.4 m/s) meshed from its template: the
// boundary cap sliver Gmsh leaves on it (altitude 0.195 mm under 3.8-6.1 mm edges,
// docs/kidney5_time_step.md) is gone, so the stable step is set by the regular tets (423 ns
// before the 0.9 safety factor, measured on the frames) instead of the cap (73 ns).
#include "app/case_file.hpp"
#include "model/build/build_model.hpp"

#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace blunt {
namespace {

std::string replaced(std::string text, const std::string& key, const std::string& value) {
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at))
    text.replace(at, key.size(), value);
  return text;
}

TEST(KidneyMesh, KidneyFiveStepsAtItsRegularTetsNotAtACapSliver) {
  const std::string dir = std::string(BLUNT_SOURCE_DIR) + "/cases/validation";
  std::ifstream file(dir + "/umale_kidney.case.toml");
  std::stringstream text;
  text << file.rdbuf();
  std::string c = replaced(text.str(), "{{template_dir}}", dir);
  c = replaced(c, "{{id}}", "5");
  c = replaced(c, "{{mass}}", "\"73 g\"");
  c = replaced(c, "{{velocity}}", "\"-2.4 m/s\"");
  const auto model = build_model(parse_case_text(c, dir + "/kidney5.toml"), nullptr);
  const ModelSummary& s = summarize(*model);
  EXPECT_GT(s.initial_dt, 0.8 * 0.9 * 423e-9) << "a sliver still sets the step";
  EXPECT_LT(s.initial_dt, 1.1 * 0.9 * 423e-9);
  const auto kidney = std::find_if(s.parts.begin(), s.parts.end(),
                                   [](const PartSummary& p) { return p.name == "kidney"; });
  ASSERT_NE(kidney, s.parts.end());
  EXPECT_NEAR(kidney->mass, 0.073, 1e-9); // the template's mass, exactly
}

} // namespace
} // namespace blunt
