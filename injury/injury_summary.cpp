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

} // namespace

std::string injury_summary_line(const InjuryOutcome& outcome) {
  const OrganOutcome& o = outcome.organ;
  const bool released = outcome.first_release_time >= 0;
  const real peak = released ? outcome.peak_strain_before_release : o.peak_strain;
  std::string line = o.organ;
  if (o.injured)
    line += " injured at " + ms(o.injury_time) + ", MPS " + fixed("%.2f", peak);
  else
    line += " not injured (peak MPS " + fixed("%.2f", peak) +
            (released ? std::string() : " at " + ms(o.peak_strain_time)) + ", threshold " +
            fixed("%.2f", o.threshold) + ")";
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
