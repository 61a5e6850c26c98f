#include "app/studies/validation_compare.hpp"

#include "app/studies/validation_metrics.hpp"
#include "model/core/number_text.hpp"

#include <fstream>

namespace blunt {
namespace {

namespace fs = std::filesystem;

// The outputs of one run that the comparisons read (absent when the run wrote none).
struct RunResults {
  std::optional<CsvTable> histories;
  nlohmann::json report;
};

RunResults read_results(const CaseRun& r) {
  RunResults results;
  if (fs::exists(r.output / "histories.csv"))
    results.histories = read_csv((r.output / "histories.csv").string());
  if (fs::exists(r.output / "report.json"))
    std::ifstream(r.output / "report.json") >> results.report;
  return results;
}

std::optional<double> cell(const ValidationSet& set, size_t row, const std::string& column) {
  return parse_number(set.data.rows[row][set.data.column(column)]);
}

ComparisonRow compare_curve(const Comparison& c, const CaseRun& r, const RunResults& results) {
  ComparisonRow row;
  row.id = r.id;
  row.comparison = c.name;
  const MeasuredCurves& m = *c.curve.measured.at(r.row);
  row.measured = calibrate::peak(m.mean);
  if (r.exit_status != 0) {
    row.note =
        "run failed (exit " + std::to_string(r.exit_status) + ", see cases/" + r.id + ".log)";
  } else if (results.histories) {
    const CurveEvaluation e = evaluate_curve(c.curve, m, *results.histories);
    row.note = e.note;
    row.curve = e.outcome;
    if (e.outcome) row.simulated = e.outcome->simulated_peak;
  }
  return row;
}

ComparisonRow compare_fractures(const ValidationSet& set, const Comparison& c, const CaseRun& r,
                                const RunResults& results) {
  ComparisonRow row;
  row.id = r.id;
  row.comparison = c.name;
  const std::vector<double> shares = at_least_shares(c.fractures, set.data, r.row);
  if (r.exit_status != 0 || results.report.is_null()) {
    row.note = r.exit_status != 0 ? "run failed (exit " + std::to_string(r.exit_status) +
                                        ", see cases/" + r.id + ".log)"
                                  : "the run wrote no report.json";
    return row;
  }
  const FractureOutcome o = evaluate_fractures(c.fractures, shares, results.report);
  row.fractures = o;
  row.measured = o.share_of_run_class;
  row.simulated = o.count;
  row.note = std::to_string(o.count) + " fractured (" +
             count_class_name(o.run_class, o.class_shares.size()) + "); " +
             number_text("%.1f", 100 * o.share_of_run_class) +
             " % of the tests' subjects had as many";
  return row;
}

ComparisonRow compare(const ValidationSet& set, const CaseRun& r, const RunResults& results,
                      const Comparison& c) {
  ComparisonRow row;
  row.id = r.id;
  row.comparison = c.name;
  if (c.kind == Comparison::Kind::curve) return compare_curve(c, r, results);
  if (c.kind == Comparison::Kind::fractures) return compare_fractures(set, c, r, results);
  row.measured = c.measured_scale * *cell(set, r.row, c.measured_column);
  if (!c.seed_column.empty()) row.seed = cell(set, r.row, c.seed_column);
  if (r.exit_status != 0) {
    row.note =
        "run failed (exit " + std::to_string(r.exit_status) + ", see cases/" + r.id + ".log)";
  } else if (results.histories) {
    const double strain = c.kind == Comparison::Kind::at_strain
                              ? c.strain_scale * *cell(set, r.row, c.strain_column)
                              : 0;
    const Simulated s = evaluate(c, *results.histories, results.report, strain);
    row.simulated = s.value;
    row.note = s.note;
  }
  return row;
}

} // namespace

std::vector<ComparisonRow> compare_runs(const ValidationSet& set,
                                        const std::vector<CaseRun>& runs) {
  std::vector<ComparisonRow> rows;
  for (const CaseRun& r : runs) {
    const RunResults results = read_results(r);
    for (const Comparison& c : set.comparisons)
      rows.push_back(compare(set, r, results, c));
  }
  return rows;
}

} // namespace blunt
