// A fracture comparison of a validation set ([[compare]] kind = "fractures",
// cases/validation/README.md): how many ribs a run broke, and where on each rib, against the
// share of the tested subjects who had at least 1, 2, 3, ... fractured ribs (the form in which
// the SAFER HBM catalogue gives the Lebarbé 2012 tests' fractures).
//
// A deterministic model is one subject; the tests are a population. So the run's count is not
// given an error but placed in the tests' distribution: the share of subjects whose count falls
// in the same class (none, exactly 1, ..., K or more) as the run's.
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

namespace blunt {

class TableReader;
struct CsvTable;

struct FractureComparison {
  std::string parts = "rib_*_cortical"; // fnmatch pattern of report.json's fracture parts
  std::vector<std::string> at_least;    // data columns: share with >= 1, >= 2, ... fractures
  double share_scale = 1;               // times the columns: 0.01 for per cent
};

// Reads the keys of a fracture comparison from `t` (kind = "fractures" already read) and checks
// every row's shares: numbers in [0, 1] after scaling, never rising with the count.
FractureComparison read_fracture_comparison(TableReader& t, const CsvTable& data);

// The share of subjects in each count class from the shares with at least 1..K fractures:
// [P(N = 0), P(N = 1), ..., P(N = K - 1), P(N >= K)], that is 1 - a1, a1 - a2, ..., aK.
std::vector<double> count_class_shares(std::span<const double> at_least);

// Where on a rib a point lies, by its angle in the transverse plane about the centre of the
// rib's bounding box, measured from the back (+y; blunt's torso faces -y): "posterior" within
// 60 deg of the back, "anterior" within 60 deg of the front, "lateral" between (the thirds by
// which clinical and PMHS studies place rib fractures, e.g. Kent et al. 2005).
std::string rib_region(const double position[3], const double box_min[3], const double box_max[3]);

struct FractureSite {
  std::string part, region;
  double time = 0; // s
};

struct FractureOutcome {
  int count = 0;                    // fractured parts that match the pattern
  std::vector<FractureSite> sites;  // in the order they broke
  std::vector<double> class_shares; // the tests', see count_class_shares
  size_t run_class = 0;             // index into class_shares of the run's count
  double share_of_run_class = 0;    // the tests' share of subjects in that class
  size_t tests_modal_class = 0;     // the tests' most common class
};

// From a run's report.json (injury.fractures, model.parts' bounding boxes) and the row's shares
// (already scaled). A report without an injury section counts no fracture.
FractureOutcome evaluate_fractures(const FractureComparison& c, std::span<const double> at_least,
                                   const nlohmann::json& report);

// "none", "1", ..., "3+" for class k of `classes` classes.
std::string count_class_name(size_t k, size_t classes);

// The row's shares, scaled, from the data table.
std::vector<double> at_least_shares(const FractureComparison& c, const CsvTable& data, size_t row);

} // namespace blunt
