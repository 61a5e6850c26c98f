// A curve comparison of a validation set ([[compare]] kind = "curve", cases/validation/README.md):
// the simulated curve built from histories.csv columns (a force against time or against the
// impactor's travel since first contact, optionally projected on a direction and CFC-filtered),
// and per data row the test mean curve and its corridor from the CSV files the row names. The
// measured curves are read and checked with the set, before anything runs.
#pragma once

#include "calibrate/curve.hpp"
#include "calibrate/curve_corridor.hpp"
#include "calibrate/curve_rating.hpp"
#include "model/core/error.hpp"
#include "model/core/types.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace blunt {

class TableReader;
struct CsvTable;

// Where one measured curve comes from: the data-table column that names its file, and the file's
// columns (names with {{column}} placeholders from the row, or "#k") with their units.
struct CurveColumns {
  std::string file_column, x, y;
  double x_scale = 1, y_scale = 1; // unit -> SI
  InputLocation where;             // the key in the set, for messages
};

struct MeasuredCurves {
  calibrate::Curve mean;                       // SI
  std::optional<calibrate::Corridor> corridor; // SI
  int runs = 0;                                // the mean was taken over this many runs (0: given)
  std::string source;                          // the files, for the report
};

struct CurveComparison {
  bool deflection = false;        // abscissa: the travel since first contact instead of time
  std::vector<std::string> force; // one histories column, or three (x, y, z) to project
  Vec3 direction = Vec3(0, 0, 1); // with three columns: the unit vector they are projected on
  double sign = 1;                // with one column
  // Deflection: the change since first contact of one column, or of three (x, y, z) projected on
  // `direction`, less the same of `relative_to` (the impactor's travel relative to the spine).
  std::vector<std::string> travel, relative_to;
  double cfc = 0;             // SAE J211 class of the simulated force; 0: unfiltered
  calibrate::RatingGrid grid; // evaluation interval and step (SI)
  std::optional<CurveColumns> mean, runs, corridor, lower, upper;
  std::vector<std::optional<MeasuredCurves>> measured; // per data row (the rows that run)
};

// Reads the keys of a curve comparison from `t` (kind = "curve" already read).
CurveComparison read_curve_comparison(TableReader& t, const CsvTable& data);

// Reads the measured curves of data row `row` into c.measured[row]; throws InputError naming the
// file, line, column or key.
void load_measured_curves(CurveComparison& c, const CsvTable& data, size_t row,
                          const std::filesystem::path& set_dir);

} // namespace blunt
