// "Measured" force curves for the crushed block's curve set (crushed_block_set.hpp): per speed,
// the model run with a hidden effect switched on (case-key overrides), its plate force taken by
// the same code as the calibration's simulated curve (filtered at CFC 180), then scaled by
// 1 + noise * a_i and stretched in time by 1 + noise * b_i (fixed standard-normal-like draws),
// written in ms and kN with the data table that names the files.
#pragma once

#include "app/case/csv_table.hpp"
#include "app/commands/cli.hpp"
#include "app/studies/validation_curves.hpp"
#include "crushed_block_set.hpp"

#include <array>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace blunt::testing {

constexpr std::array<double, 8> curve_speeds = {0.4, 0.55, 0.7, 0.85, 1.0, 1.15, 1.3, 1.45};
constexpr double curve_draws[2][8] = {{0.6, -1.1, 0.9, -0.4, 1.3, -0.8, 0.2, -0.7},
                                      {-0.5, 1.0, -1.2, 0.3, 0.8, -0.9, 1.1, -0.1}};

// Returns an empty string, or what went wrong.
inline std::string
write_curve_measurements(const std::filesystem::path& dir,
                         const std::vector<std::pair<std::string, std::string>>& hidden,
                         double noise) {
  std::ostringstream table;
  table << "id,velocity_m_s,mean_file\n";
  CurveComparison channel;
  channel.force = {"plate_block.fz"};
  channel.cfc = 180;
  for (size_t i = 0; i < curve_speeds.size(); ++i) {
    const std::string id = "B" + std::to_string(i + 1);
    std::ostringstream v;
    v << '"' << -curve_speeds[i] << " m/s\"";
    std::string text = crushed_block_curve_template();
    text.replace(text.find("{{velocity}}"), 12, v.str());
    text.replace(text.find("{{id}}"), 6, id);
    const std::filesystem::path input = dir / ("truth_" + id + ".toml"),
                                out = dir / ("truth_" + id);
    std::ofstream(input) << text;
    std::vector<std::string> args{"blunt",     "run", input.string(), "-o", out.string(),
                                  "--threads", "1",   "--quiet"};
    for (const auto& [key, value] : hidden) {
      args.push_back("--set");
      args.push_back(key + "=" + value);
    }
    std::ostringstream o, e;
    if (run_cli(args, o, e) != 0) return "truth run of " + id + " failed: " + e.str();
    const calibrate::Curve c = simulated_curve(channel, read_csv((out / "histories.csv").string()));
    const double scale = 1 + noise * curve_draws[0][i], stretch = 1 + noise * curve_draws[1][i];
    const std::string file = "mean_" + id + ".csv";
    std::ofstream f(dir / file);
    f << std::setprecision(12) << "Time [ms];Force [kN]\n";
    for (size_t k = 0; k < c.x.size(); ++k)
      f << 1e3 * stretch * c.x[k] << ';' << 1e-3 * scale * c.y[k] << '\n';
    table << id << ',' << curve_speeds[i] << ',' << file << '\n';
    std::filesystem::remove_all(out);
  }
  std::ofstream(dir / "data.csv") << table.str();
  return "";
}

} // namespace blunt::testing
