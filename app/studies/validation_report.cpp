#include "app/studies/validation_report.hpp"

#include "app/output/report.hpp"
#include "blunt_version.hpp"
#include "calibrate/near_replicates.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace blunt {
namespace {

std::optional<double> error_pct(const std::optional<double>& sim, double measured) {
  if (!sim) return std::nullopt;
  return 100 * (*sim - measured) / measured;
}

struct Stats {
  int n = 0;
  double mean_signed = 0, mean_abs = 0, rms = 0;
};

Stats stats_of(const std::vector<double>& errors) {
  Stats s;
  s.n = static_cast<int>(errors.size());
  for (const double e : errors) {
    s.mean_signed += e / s.n;
    s.mean_abs += std::abs(e) / s.n;
    s.rms += e * e / s.n;
  }
  s.rms = std::sqrt(s.rms);
  return s;
}

std::string fixed(std::optional<double> v, int digits) {
  if (!v) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << *v;
  return o.str();
}

// Decimals shown for a measured value: 3 below 10 (a strain), else none (a force in N).
int digits_of(double measured) {
  return std::abs(measured) < 10 ? 3 : 0;
}

// The ISO/TS 18571 columns of validation.csv: empty for a scalar comparison.
std::string curve_csv(const ComparisonRow& row) {
  if (!row.curve) return ",,,,,,,";
  const calibrate::IsoRating& r = row.curve->rating;
  std::ostringstream o;
  o << ',' << fixed(r.overall, 4) << ',' << fixed(r.corridor, 4) << ',' << fixed(r.phase, 4) << ','
    << fixed(r.magnitude, 4) << ',' << fixed(r.slope, 4) << ','
    << calibrate::iso18571_grade(r.overall) << ',' << fixed(row.curve->share_inside, 4);
  return o.str();
}

// summary.md's table of curve ratings and report.json's "curves"; nothing without curve rows.
nlohmann::ordered_json write_curve_table(const ValidationSet& set,
                                         const std::vector<ComparisonRow>& rows, std::ostream& md) {
  nlohmann::ordered_json curves = nlohmann::ordered_json::array();
  bool header = false;
  for (const Comparison& c : set.comparisons) {
    if (c.kind != Comparison::Kind::curve) continue;
    const bool deflection = c.curve.deflection;
    for (const ComparisonRow& row : rows) {
      if (row.comparison != c.name) continue;
      if (!header) {
        md << "\n## Curves (ISO/TS 18571)\n\nR = 0.4 corridor + 0.2 phase + 0.2 magnitude + 0.2 "
              "slope against the test mean; grades: excellent > 0.94, good > 0.80, fair > 0.58, "
              "poor. Shift > 0: blunt lags the test.\n\n"
              "| case | comparison | R | grade | corridor | phase | magnitude | slope | shift | "
              "peak measured N | peak blunt N | inside test corridor | plot |\n"
              "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
        header = true;
      }
      nlohmann::ordered_json j{{"id", row.id}, {"comparison", c.name}, {"note", row.note}};
      if (!row.curve) {
        md << "| " << row.id << " | " << c.name << " | - | - | - | - | - | - | - | "
           << fixed(row.measured, 0) << " | - | - | " << row.note << " |\n";
        curves.push_back(j);
        continue;
      }
      const CurveOutcome& o = *row.curve;
      const calibrate::IsoRating& r = o.rating;
      const std::string share =
          o.share_inside ? fixed(100 * *o.share_inside, 1) + " %" : std::string("-");
      md << "| " << row.id << " | " << c.name << " | " << fixed(r.overall, 3) << " | "
         << calibrate::iso18571_grade(r.overall) << " | " << fixed(r.corridor, 3) << " | "
         << fixed(r.phase, 3) << " | " << fixed(r.magnitude, 3) << " | " << fixed(r.slope, 3)
         << " | " << fixed(1e3 * o.shift, 2) << (deflection ? " mm" : " ms") << " | "
         << fixed(o.measured_peak, 0) << " | " << fixed(o.simulated_peak, 0) << " | " << share
         << " | figures/curve_" << c.name << "_" << row.id << ".png |\n";
      j["iso_rating"] = r.overall;
      j["grade"] = calibrate::iso18571_grade(r.overall);
      j["corridor"] = r.corridor;
      j["phase"] = r.phase;
      j["magnitude"] = r.magnitude;
      j["slope"] = r.slope;
      j["shift_samples"] = r.shift;
      j["shift"] = o.shift; // s or m
      j["magnitude_error"] = r.magnitude_error;
      j["slope_error"] = r.slope_error;
      j["samples"] = r.samples;
      j["interval"] = {o.start, o.end};
      j["abscissa"] = deflection ? "deflection" : "time";
      j["measured_peak_N"] = o.measured_peak;
      j["simulated_peak_N"] = o.simulated_peak;
      if (o.share_inside) j["share_inside_corridor"] = *o.share_inside;
      curves.push_back(j);
    }
  }
  return curves;
}

// summary.md's table of fracture comparisons and report.json's "fractures"; nothing without
// them. The tests' columns are the share of subjects in each count class.
nlohmann::ordered_json write_fracture_table(const ValidationSet& set,
                                            const std::vector<ComparisonRow>& rows,
                                            std::ostream& md) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Comparison& c : set.comparisons) {
    if (c.kind != Comparison::Kind::fractures) continue;
    const size_t classes = c.fractures.at_least.size() + 1;
    md << "\n## Fractures (" << c.name << ", parts " << c.fractures.parts
       << ")\n\nA run is one subject: its count of fractured parts is placed among the tests' "
          "subjects, by the share of them with as many (the tests' count classes).\n\n"
          "| case | fractured | tests with as many |";
    for (size_t k = 0; k < classes; ++k)
      md << " tests " << count_class_name(k, classes) << " |";
    md << " where (part, time, region of the part) |\n|---|---:|---:|";
    for (size_t k = 0; k < classes; ++k)
      md << "---:|";
    md << "---|\n";
    for (const ComparisonRow& row : rows) {
      if (row.comparison != c.name) continue;
      nlohmann::ordered_json j{{"id", row.id}, {"comparison", c.name}, {"note", row.note}};
      if (!row.fractures) {
        md << "| " << row.id << " | - | - |";
        for (size_t k = 0; k < classes; ++k)
          md << " - |";
        md << " " << row.note << " |\n";
        out.push_back(j);
        continue;
      }
      const FractureOutcome& o = *row.fractures;
      md << "| " << row.id << " | " << o.count << " | " << fixed(100 * o.share_of_run_class, 1)
         << " % |";
      for (const double share : o.class_shares)
        md << " " << fixed(100 * share, 1) << " % |";
      std::string where;
      nlohmann::ordered_json sites = nlohmann::ordered_json::array();
      for (const FractureSite& f : o.sites) {
        where +=
            (where.empty() ? "" : "; ") + f.part + " " + fixed(1e3 * f.time, 1) + " ms " + f.region;
        sites.push_back({{"part", f.part}, {"time_s", f.time}, {"region", f.region}});
      }
      md << " " << (where.empty() ? std::string("none") : where) << " |\n";
      j["fractured"] = o.count;
      j["count_class"] = count_class_name(o.run_class, classes);
      j["tests_share_of_count_class"] = o.share_of_run_class;
      j["tests_modal_class"] = count_class_name(o.tests_modal_class, classes);
      nlohmann::ordered_json shares = nlohmann::ordered_json::object();
      for (size_t k = 0; k < classes; ++k)
        shares[count_class_name(k, classes)] = o.class_shares[k];
      j["tests_class_shares"] = shares;
      j["sites"] = sites;
      out.push_back(j);
    }
  }
  return out;
}

// The rows of every comparison in the CSV and the markdown table; returns the statistics per
// comparison (ours and the seed's) as report.json's "summary".
nlohmann::ordered_json write_rows(const ValidationSet& set, const std::vector<ComparisonRow>& rows,
                                  std::ostream& csv, std::ostream& md) {
  nlohmann::ordered_json summary = nlohmann::ordered_json::array();
  for (const Comparison& c : set.comparisons) {
    if (c.kind == Comparison::Kind::fractures) { // a count in a population: no error
      for (const ComparisonRow& row : rows)
        if (row.comparison == c.name)
          csv << row.id << ',' << c.name << ',' << row.measured << ',' << fixed(row.simulated, 0)
              << ",,,,\"" << row.note << "\"" << curve_csv(row) << "\n";
      continue;
    }
    std::vector<double> ours, seeds;
    for (const ComparisonRow& row : rows) {
      if (row.comparison != c.name) continue;
      const std::optional<double> e = error_pct(row.simulated, row.measured);
      const std::optional<double> se = row.seed ? error_pct(row.seed, row.measured) : std::nullopt;
      if (e) ours.push_back(*e);
      if (se) seeds.push_back(*se);
      csv << row.id << ',' << c.name << ',' << row.measured << ',' << fixed(row.simulated, 3) << ','
          << fixed(e, 2) << ',' << fixed(row.seed, 3) << ',' << fixed(se, 2) << ",\"" << row.note
          << "\"" << curve_csv(row) << "\n";
      const int digits = digits_of(row.measured);
      md << "| " << row.id << " | " << c.name << " | " << fixed(row.measured, digits) << " | "
         << fixed(row.simulated, digits) << " | " << fixed(e, 1) << " | " << fixed(row.seed, 0)
         << " | " << fixed(se, 1) << " | " << row.note << " |\n";
    }
    const Stats s = stats_of(ours), ss = stats_of(seeds);
    std::vector<double> ratings;
    for (const ComparisonRow& row : rows)
      if (row.comparison == c.name && row.curve) ratings.push_back(row.curve->rating.overall);
    summary.push_back({{"comparison", c.name},
                       {"cases", s.n},
                       {"mean_signed_error_pct", s.mean_signed},
                       {"mean_absolute_error_pct", s.mean_abs},
                       {"rms_error_pct", s.rms},
                       {"seed_cases", ss.n},
                       {"seed_mean_signed_error_pct", ss.mean_signed},
                       {"seed_mean_absolute_error_pct", ss.mean_abs},
                       {"seed_rms_error_pct", ss.rms}});
    if (c.kind == Comparison::Kind::curve) {
      double mean = 0;
      for (const double r : ratings)
        mean += r / static_cast<double>(ratings.size());
      summary.back()["rated_cases"] = ratings.size();
      summary.back()["mean_iso_rating"] = ratings.empty() ? 0.0 : mean;
    }
  }
  return summary;
}

// Near-replicates (calibrate/near_replicates.hpp): cases built from template parameters within
// 5 % of each other, whose measured scatter no model of those inputs can remove. One markdown
// paragraph per comparison that has a pair; the floors per comparison go to report.json.
constexpr double replicate_tolerance = 0.05;

std::string write_replicates(const ValidationSet& set, const std::vector<ComparisonRow>& rows,
                             nlohmann::ordered_json& summary) {
  std::ostringstream md;
  const size_t id_col = set.data.column(set.id_column);
  for (size_t k = 0; k < set.comparisons.size(); ++k) {
    if (set.comparisons[k].kind == Comparison::Kind::fractures) continue; // not in `summary`
    std::vector<std::vector<double>> inputs, measured;
    std::vector<std::string> ids;
    for (const ComparisonRow& row : rows) {
      if (row.comparison != set.comparisons[k].name) continue;
      for (const auto& data_row : set.data.rows)
        if (data_row[id_col] == row.id) {
          std::vector<double>& in = inputs.emplace_back();
          for (const TemplateParameter& p : set.parameters)
            in.push_back(parse_number(data_row[set.data.column(p.column)]).value_or(0));
        }
      measured.push_back({row.measured});
      ids.push_back(row.id);
    }
    if (inputs.size() != measured.size()) continue; // an id twice in the table: not checked
    const calibrate::ReplicateFloor r =
        calibrate::near_replicate_floor(inputs, measured, replicate_tolerance);
    nlohmann::ordered_json& entry = *std::find_if(summary.begin(), summary.end(), [&](auto& e) {
      return e["comparison"] == set.comparisons[k].name;
    });
    entry["near_replicate_floor_pct"] = r.pairs.empty() ? 0.0 : 100 * r.mean_absolute[0];
    if (r.pairs.empty()) continue;
    md << "\nNear-replicates in " << set.comparisons[k].name
       << " (every template parameter within 5 %):";
    for (const calibrate::NearReplicatePair& pair : r.pairs)
      md << " " << ids[pair.first] << " & " << ids[pair.second] << ", measured "
         << fixed(measured[pair.first][0], digits_of(measured[pair.first][0])) << " / "
         << fixed(measured[pair.second][0], digits_of(measured[pair.second][0])) << " (inputs "
         << fixed(100 * pair.input_difference, 1) << " % apart, scatter floor "
         << fixed(100 * pair.floor[0], 1) << " %);";
    md << " a model of these inputs that gives each pair one value errs by at least "
       << fixed(100 * r.mean_absolute[0], 1) << " % mean absolute over the " << measured.size()
       << " cases, whatever its parameters (docs/calibration.md).\n";
  }
  return md.str();
}

void write_summary_table(const nlohmann::ordered_json& summary, std::ostream& md) {
  md << "\n## Summary\n\n| comparison | cases | mean signed % | mean absolute % | RMS % | seed "
        "cases | seed mean signed % | seed mean absolute % | seed RMS % |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& s : summary) {
    const bool seed = s["seed_cases"].get<int>() > 0;
    const auto seed_stat = [&](const char* key) {
      return seed ? fixed(s[key].get<double>(), 1) : std::string("-");
    };
    md << "| " << s["comparison"].get<std::string>() << " | " << s["cases"] << " | "
       << fixed(s["mean_signed_error_pct"].get<double>(), 1) << " | "
       << fixed(s["mean_absolute_error_pct"].get<double>(), 1) << " | "
       << fixed(s["rms_error_pct"].get<double>(), 1) << " | " << s["seed_cases"] << " | "
       << seed_stat("seed_mean_signed_error_pct") << " | "
       << seed_stat("seed_mean_absolute_error_pct") << " | " << seed_stat("seed_rms_error_pct")
       << " |\n";
  }
}

nlohmann::ordered_json set_report(const ValidationSet& set, const std::vector<CaseRun>& runs,
                                  const nlohmann::ordered_json& summary, const SetTiming& timing) {
  nlohmann::ordered_json report{{"set", set.file},
                                {"title", set.title},
                                {"template", set.template_path},
                                {"cases", runs.size()},
                                {"wall_seconds", timing.wall_seconds},
                                {"jobs", timing.jobs},
                                {"overrides", timing.overrides},
                                {"summary", summary},
                                {"provenance", {{"version", version_string}, {"git", git_hash}}}};
  nlohmann::ordered_json per_case = nlohmann::ordered_json::array();
  for (const CaseRun& r : runs)
    per_case.push_back(
        {{"id", r.id}, {"exit_status", r.exit_status}, {"wall_seconds", r.wall_seconds}});
  report["runs"] = per_case;
  return report;
}

} // namespace

std::string write_validation_results(const std::filesystem::path& dir, const ValidationSet& set,
                                     const std::vector<CaseRun>& runs,
                                     const std::vector<ComparisonRow>& rows,
                                     const SetTiming& timing) {
  std::ostringstream md, csv;
  csv << "case,comparison,measured,simulated,error_pct,seed_simulated,seed_error_pct,note,"
         "iso_rating,iso_corridor,iso_phase,iso_magnitude,iso_slope,iso_grade,share_in_corridor\n";
  md << "# " << set.title << "\n\n";
  if (!set.source.empty()) md << "Measurements: " << set.source << "\n\n";
  md << "| case | comparison | measured | blunt | error % | seed LS-DYNA | seed error % | note "
        "|\n"
        "|---|---|---:|---:|---:|---:|---:|---|\n";
  nlohmann::ordered_json summary = write_rows(set, rows, csv, md);
  write_summary_table(summary, md);
  md << write_replicates(set, rows, summary);
  const nlohmann::ordered_json curves = write_curve_table(set, rows, md);
  const nlohmann::ordered_json fractures = write_fracture_table(set, rows, md);
  if (!set.seed_reported.empty()) {
    md << "\nThe seed study's own figures, as published:\n\n";
    for (const std::string& line : set.seed_reported)
      md << "- " << line << "\n";
  }
  if (!timing.overrides.empty()) {
    md << "\nEvery case was run with:";
    for (const std::string& o : timing.overrides)
      md << " `--set " << o << "`";
    md << "\n";
  }
  md << "\nWall time for the set: " << fixed(timing.wall_seconds, 1) << " s (" << timing.jobs
     << " processes, 1 thread each).\n";
  std::ofstream(dir / "validation.csv") << csv.str();
  std::ofstream(dir / "summary.md") << md.str();
  nlohmann::ordered_json report = set_report(set, runs, summary, timing);
  if (!curves.empty()) report["curves"] = curves;
  if (!fractures.empty()) report["fractures"] = fractures;
  write_json_file((dir / "report.json").string(), report);
  return md.str();
}

} // namespace blunt
