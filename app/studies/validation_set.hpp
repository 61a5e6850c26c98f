// A validation set: measured experiments (a CSV table with its source), a case template whose
// {{placeholders}} take each row's values, and what to compare (cases/validation/README.md).
#pragma once

#include "app/case/csv_table.hpp"
#include "app/studies/validation_curve_set.hpp"
#include "app/studies/validation_fractures.hpp"

#include <string>
#include <vector>

namespace blunt {

struct TemplateParameter { // {{name}} <- the row's `column` times scale, as "<value> <unit>"
  std::string name, column, unit;
  double scale = 1; // e.g. -1 for a speed that becomes a downward velocity
  // text = true: the row's field as written, unquoted (a name in a title, a group that several
  // rows share so that their runs are one).
  bool text = false;
};

struct Comparison {
  enum class Kind {
    peak,        // the largest value of `value` (times sign) over the run
    at_strain,   // `value` when the compression reaches the row's measured strain
    peak_strain, // the largest compression |travel - travel at first contact| / height
    // `value` at the time of the largest compression: Sparks et al. 2007 define the peak
    // force so ("at the time of maximum liver compression", seed 000), which is below the
    // largest force where a rate-dependent force has fallen by the time the impactor stops
    at_peak_compression,
    // a whole curve (force against time or deflection) against the test mean and its corridor,
    // rated by ISO/TS 18571 (`curve`, app/studies/validation_curve_set.hpp); its row's measured and
    // simulated values are the two curves' peaks
    curve,
    // the ribs a run broke against the tests' shares of subjects with at least 1, 2, ...
    // fractures (`fractures`, app/studies/validation_fractures.hpp); not a calibration target
    fractures
  } kind = Kind::peak;
  std::string name;
  std::string measured_column; // measured value in the data table
  double measured_scale = 1;   // times the column: 0.01 for a strain in per cent
  std::string seed_column;     // the seed study's own simulated value (optional)
  std::string value;           // histories.csv column
  double sign = 1;
  // at_strain, peak_strain and at_peak_compression (whose `value` is the contact force that marks
  // first contact): compression = |travel - travel at first contact| over the initial height of
  // `height_part` (its bounding box along z, from report.json); the row's strain is
  // strain_column times strain_scale (0.01 for a column in per cent).
  std::string travel, strain_column, height_part;
  double strain_scale = 1;
  CurveComparison curve;        // kind == curve
  FractureComparison fractures; // kind == fractures
};

struct ValidationSet {
  std::string file, title;
  std::string template_path, template_text;
  std::string id_column;
  std::vector<std::string> cases; // ids to run; all rows when empty
  std::vector<TemplateParameter> parameters;
  std::vector<Comparison> comparisons;
  std::vector<std::string> seed_reported; // the seed's own published error figures, as text
  std::string source;                     // where the measurements come from
  CsvTable data;
};

// Throws InputError naming the file, line and key for any problem with the set, its template
// or its table (a missing column, an unknown case id, a placeholder without a parameter).
ValidationSet read_validation_set(const std::string& path);

// The case file of one row: every {{name}} replaced by the row's value and unit, {{id}} by the
// row's id and {{template_dir}} by the template's directory (absolute).
std::string expand_template(const ValidationSet& set, size_t row);

size_t row_of(const ValidationSet& set, const std::string& id);

} // namespace blunt
