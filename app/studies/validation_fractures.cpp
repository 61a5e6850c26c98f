#include "app/studies/validation_fractures.hpp"

#include "app/case/csv_table.hpp"
#include "app/case/toml_reader.hpp"
#include "model/core/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <fnmatch.h>
#include <numbers>

namespace blunt {

FractureComparison read_fracture_comparison(TableReader& t, const CsvTable& data) {
  FractureComparison c;
  c.parts = t.string("parts").value_or(c.parts);
  c.at_least = t.string_list("at_least").value_or(std::vector<std::string>{});
  if (c.at_least.empty())
    t.fail_missing("at_least", "a fracture comparison needs the tests' shares",
                   "name the data columns of the share of subjects with at least 1, 2, ... "
                   "fractured ribs: at_least = [\"ribs_1plus_pct\", \"ribs_2plus_pct\"]");
  c.share_scale = t.quantity("share_scale", dim::none).value_or(1.0);
  for (const std::string& column : c.at_least)
    if (data.column(column) < 0)
      t.fail("at_least", "the data table has no column '" + column + "'",
             "use a column of " + data.file);
  for (size_t row = 0; row < data.rows.size(); ++row) {
    double before = 1;
    for (const std::string& column : c.at_least) {
      const std::optional<double> v = parse_number(data.rows[row][data.column(column)]);
      const double share = v ? c.share_scale * *v : -1;
      if (!v || share < 0 || share > 1 || share > before)
        throw InputError({data.file, data.row_lines[row], column},
                         "'" + data.rows[row][data.column(column)] +
                             "' is not a share of subjects that can follow " +
                             number_text("%g", before / c.share_scale) + " in the column before",
                         "give a number in [0, " + number_text("%g", 1 / c.share_scale) +
                             "] (after share_scale), no larger than the share with fewer "
                             "fractures");
      before = share;
    }
  }
  t.check_unknown_keys();
  return c;
}

std::vector<double> at_least_shares(const FractureComparison& c, const CsvTable& data, size_t row) {
  std::vector<double> shares;
  for (const std::string& column : c.at_least)
    shares.push_back(c.share_scale * parse_number(data.rows[row][data.column(column)]).value());
  return shares;
}

std::vector<double> count_class_shares(std::span<const double> at_least) {
  std::vector<double> classes;
  double fewer = 1; // the share with at least k fractures, k = 0 first
  for (const double a : at_least) {
    classes.push_back(fewer - a);
    fewer = a;
  }
  classes.push_back(fewer);
  return classes;
}

std::string count_class_name(size_t k, size_t classes) {
  if (k == 0) return "none";
  return std::to_string(k) + (k + 1 == classes ? "+" : "");
}

std::string rib_region(const double position[3], const double box_min[3], const double box_max[3]) {
  const double dx = position[0] - 0.5 * (box_min[0] + box_max[0]);
  const double dy = position[1] - 0.5 * (box_min[1] + box_max[1]);
  const double from_back = std::atan2(std::abs(dx), dy) * 180 / std::numbers::pi;
  if (from_back < 60) return "posterior";
  if (from_back > 120) return "anterior";
  return "lateral";
}

namespace {

// The part's bounding box from report.json's model summary; false when it is not there.
bool part_box(const nlohmann::json& report, const std::string& part, double lo[3], double hi[3]) {
  if (!report.contains("model") || !report["model"].contains("parts")) return false;
  for (const nlohmann::json& p : report["model"]["parts"]) {
    if (p.value("name", "") != part || !p.contains("bounding_box")) continue;
    for (int i = 0; i < 3; ++i) {
      lo[i] = p["bounding_box"]["min"][i].get<double>();
      hi[i] = p["bounding_box"]["max"][i].get<double>();
    }
    return true;
  }
  return false;
}

} // namespace

FractureOutcome evaluate_fractures(const FractureComparison& c, std::span<const double> at_least,
                                   const nlohmann::json& report) {
  FractureOutcome o;
  o.class_shares = count_class_shares(at_least);
  if (report.contains("injury") && report["injury"].contains("fractures")) {
    std::vector<std::string> seen;
    for (const nlohmann::json& f : report["injury"]["fractures"]) {
      const std::string part = f.value("part", "");
      if (fnmatch(c.parts.c_str(), part.c_str(), 0) != 0) continue;
      if (std::find(seen.begin(), seen.end(), part) != seen.end()) continue; // one rib once
      seen.push_back(part);
      FractureSite site{part, "-", f.value("time_s", 0.0)};
      double lo[3], hi[3], at[3];
      if (f.contains("position_m") && part_box(report, part, lo, hi)) {
        for (int i = 0; i < 3; ++i)
          at[i] = f["position_m"][i].get<double>();
        site.region = rib_region(at, lo, hi);
      }
      o.sites.push_back(site);
    }
  }
  o.count = static_cast<int>(o.sites.size());
  o.run_class = std::min(static_cast<size_t>(o.count), o.class_shares.size() - 1);
  o.share_of_run_class = o.class_shares[o.run_class];
  o.tests_modal_class = static_cast<size_t>(
      std::max_element(o.class_shares.begin(), o.class_shares.end()) - o.class_shares.begin());
  return o;
}

} // namespace blunt
