// What a calibration fits (`targets` of a calibration set, docs/calibration.md): a scalar
// comparison of the validation set by its name ("peak_force"), or a feature of a curve
// comparison ("<curve>.peak", "<curve>.time_of_peak", "<curve>.impulse"; for a force against
// deflection "<curve>.deflection_at_peak" and "<curve>.work"), each measured on the row's test
// mean and simulated on the run's curve by the same code (calibrate/curve_features.hpp), over
// the curve comparison's interval. The ISO/TS 18571 rating of each curve is computed here for the
// report, and is not a target.
#pragma once

#include "app/case/csv_table.hpp"
#include "app/studies/validation_metrics.hpp"
#include "app/studies/validation_set.hpp"

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace blunt {

class TableReader;

enum class CurveFeature { none, peak, x_of_peak, area };

struct CalibrationTarget {
  std::string name;                          // "peak_force", "force.time_of_peak"
  size_t comparison = 0;                     // index into the validation set's comparisons
  CurveFeature feature = CurveFeature::none; // none: the scalar comparison itself
};

// "peak", "time_of_peak" or "deflection_at_peak", "impulse" or "work".
std::string feature_name(CurveFeature f, bool deflection);

// The set's `targets` (every scalar comparison when the key is absent: a curve gives targets
// only when they are named). Fails on `root`'s key naming the comparisons and features known.
std::vector<CalibrationTarget> read_targets(TableReader& root, const ValidationSet& v);

// The interval a curve target is measured over: the comparison's start and end where given, else
// the test mean's own range. The simulated curve is measured over the part of it that it covers.
struct FeatureInterval {
  double start = 0, end = 0;
};
FeatureInterval feature_interval(const CurveComparison& c, const MeasuredCurves& m);

// The measured value of `t` for data row `row`: the table's column (times measured_scale), or the
// feature of the row's test mean. None when the test mean does not cover a step of the interval.
std::optional<double> measured_value(const ValidationSet& v, const CalibrationTarget& t,
                                     size_t row);

// The simulated value of `t` for a run of data row `row`.
Simulated simulated_value(const ValidationSet& v, const CalibrationTarget& t, size_t row,
                          const CsvTable& histories, const nlohmann::json& report);

// A curve comparison of the set rated for one run (ISO/TS 18571,
// app/studies/validation_curves.hpp): what the calibration report gives per case, before and after
// the fit.
struct RunCurve {
  size_t comparison = 0;
  std::optional<double> rating; // none: not rated (the note says why)
  double simulated_peak = 0, measured_peak = 0;
  std::string note;
};

// Every curve comparison of the set, for a run of data row `row`.
std::vector<RunCurve> rate_run_curves(const ValidationSet& v, size_t row,
                                      const CsvTable& histories);

} // namespace blunt
