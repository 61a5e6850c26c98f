// Validation plots: one simulated-against-measured plot per comparison and one residual plot per
// numeric covariate; a column that is not numeric is named in a note instead.
#include "app/studies/validation_plots.hpp"
#include "render/plot.hpp"
#include "render/png_file.hpp"
#include "tests/support/scratch_folder.hpp"

#include <filesystem>
#include <gtest/gtest.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

TEST(ValidationPlots, OnePlotPerComparisonAndOneResidualPlotPerNumericCovariate) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed (gnuplot-nox)";
  const testing::ScratchFolder scratch("vplots");
  const fs::path dir = scratch.path / "validation"; // not there yet: the plots make it
  ValidationSet set;
  set.title = "drops";
  set.data.header = {"id", "speed", "label", "force"};
  set.data.rows = {{"a", "2", "x", "100"}, {"b", "4", "y", "210"}, {"c", "6", "z", "290"}};
  set.data.row_lines = {2, 3, 4};
  set.parameters = {{"speed", "speed", "m/s", 1}, {"label", "label", "", 1}};
  Comparison c;
  c.name = "peak_force";
  c.measured_column = "force";
  set.comparisons = {c};
  std::vector<CaseRun> runs(3);
  std::vector<ComparisonRow> rows;
  const double simulated[] = {110, 200, 330};
  for (std::size_t i = 0; i < 3; ++i) {
    runs[i].id = set.data.rows[i][0];
    runs[i].row = i;
    rows.push_back(
        {runs[i].id, "peak_force", "", std::stod(set.data.rows[i][3]), simulated[i], std::nullopt});
  }
  std::vector<std::string> notes;
  const auto written = write_validation_plots(dir, set, runs, rows, notes);
  EXPECT_EQ(written, (std::vector<std::string>{"figures/validation_peak_force.png",
                                               "figures/residual_peak_force_speed.png"}));
  for (const std::string& f : written) {
    const cv::Mat image = read_png((dir / f).string());
    EXPECT_EQ(image.cols, 1200) << f;
  }
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("'label': not a numeric column"), std::string::npos) << notes[0];
}

} // namespace
} // namespace blunt
