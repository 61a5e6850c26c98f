#include "injury/injury_outcome.hpp"

#include <algorithm>
#include <cstdio>

namespace blunt {
namespace {

std::string fixed(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::string ms(real seconds) {
  return fixed("%.1f ms", seconds * 1e3);
}

// With averaging: "averaged over 10 mm, element peak 0.41" (the unaveraged element strain's peak
// over the same frames as the quoted averaged one); "" without.
std::string averaging_words(const InjuryOutcome& outcome, bool released) {
  const OrganOutcome& o = outcome.organ;
  if (!(o.averaging_radius > 0)) return "";
  real element_peak = o.element_wise.peak_strain;
  if (released) {
    element_peak = 0;
    for (const InjurySample& s : outcome.series)
      if (s.time < outcome.first_release_time)
        element_peak = std::max(element_peak, s.organ_peak_element_strain);
  }
  return fixed("averaged over %g mm", o.averaging_radius * 1e3) +
         (o.averaging_weight == AveragingWeight::bell ? " (bell)" : "") + ", element peak " +
         fixed("%.2f", element_peak);
}

} // namespace

std::string injury_summary_line(const InjuryOutcome& outcome) {
  const OrganOutcome& o = outcome.organ;
  const bool released = outcome.first_release_time >= 0;
  const real peak = released ? outcome.peak_strain_before_release : o.peak_strain;
  const std::string averaging = averaging_words(outcome, released);
  std::string line = o.organ;
  if (o.injured)
    line += " injured at " + ms(o.injury_time) + ", MPS " + fixed("%.2f", peak) +
            (averaging.empty() ? "" : " (" + averaging + ")");
  else
    line += " not injured (peak MPS " + fixed("%.2f", peak) +
            (released ? std::string() : " at " + ms(o.peak_strain_time)) + ", threshold " +
            fixed("%.2f", o.threshold) + (averaging.empty() ? "" : "; " + averaging) + ")";
  if (outcome.fractures_assessed) {
    if (outcome.fractures.empty()) {
      line += "; no fracture";
    } else {
      const FractureEvent& first = outcome.fractures.front();
      line += "; fracture of " + first.part + " at " + ms(first.time);
      if (outcome.fractures.size() > 1)
        line += " and " + std::to_string(outcome.fractures.size() - 1) + " more parts";
    }
  }
  if (released)
    line += "; contact released nodes from " + ms(outcome.first_release_time) +
            (o.injured && o.injury_time >= outcome.first_release_time
                 ? ", before the injury: not a result"
                 : ": later results are not a result");
  return line;
}

void note_first_release(InjuryOutcome& outcome, real first_release_time) {
  outcome.first_release_time = first_release_time;
  outcome.peak_strain_before_release = outcome.organ.peak_strain;
  if (first_release_time >= 0) {
    outcome.peak_strain_before_release = 0;
    for (const InjurySample& s : outcome.series)
      if (s.time < first_release_time)
        outcome.peak_strain_before_release =
            std::max(outcome.peak_strain_before_release, s.organ_peak_strain);
  }
  outcome.summary = injury_summary_line(outcome);
}

} // namespace blunt
