#include "app/studies/validation_metrics.hpp"

#include <cmath>
#include <sstream>

namespace blunt {

namespace {

std::string percent(double fraction) {
  std::ostringstream o;
  o.precision(3);
  o << 100 * fraction << " %";
  return o.str();
}

} // namespace

std::optional<double> part_height(const nlohmann::json& report, const std::string& part) {
  if (part.empty() || !report.contains("model") || !report["model"].contains("parts"))
    return std::nullopt;
  for (const auto& p : report["model"]["parts"])
    if (p.value("name", "") == part && p.contains("bounding_box")) {
      const auto& box = p["bounding_box"];
      return box["max"][2].get<double>() - box["min"][2].get<double>();
    }
  return std::nullopt;
}

Simulated evaluate(const Comparison& c, const CsvTable& histories, const nlohmann::json& report,
                   double measured_strain) {
  Simulated s;
  const std::vector<double> value = histories.numbers(c.value);
  if (value.empty()) {
    s.note = "no history rows";
    return s;
  }
  if (c.kind == Comparison::Kind::peak) {
    double best = -INFINITY;
    for (const double v : value)
      best = std::max(best, c.sign * v);
    s.value = best;
    return s;
  }
  const std::vector<double> travel = histories.numbers(c.travel);
  const std::optional<double> height = part_height(report, c.height_part);
  if (!height || !(*height > 0)) {
    s.note = "no bounding box of part '" + c.height_part + "' in report.json";
    return s;
  }
  size_t first = 0;
  while (first < value.size() && !(c.sign * value[first] > 0))
    ++first;
  if (first == value.size()) {
    s.note = "never in contact";
    return s;
  }
  if (c.kind == Comparison::Kind::peak_strain || c.kind == Comparison::Kind::at_peak_compression) {
    double largest = 0;
    size_t at = first;
    for (size_t i = first; i < value.size(); ++i) {
      const double strain = std::abs(travel[i] - travel[first]) / *height;
      if (strain > largest) { // the first row of the largest
        largest = strain;
        at = i;
      }
    }
    s.value = c.kind == Comparison::Kind::peak_strain ? largest : c.sign * value[at];
    s.note = "initial height " + std::to_string(*height * 1e3) + " mm";
    return s;
  }
  double reached = 0;
  for (size_t i = first; i < value.size(); ++i) {
    const double strain = std::abs(travel[i] - travel[first]) / *height;
    if (strain >= measured_strain && i > first) {
      const double before = std::abs(travel[i - 1] - travel[first]) / *height;
      const double w = strain > before ? (measured_strain - before) / (strain - before) : 1;
      s.value = c.sign * (value[i - 1] + w * (value[i] - value[i - 1]));
      s.note = "initial height " + std::to_string(*height * 1e3) + " mm";
      return s;
    }
    reached = std::max(reached, strain);
  }
  s.note = "measured strain " + percent(measured_strain) + " not reached (largest " +
           percent(reached) + ")";
  return s;
}

} // namespace blunt
