#include "calibrate/work_bound.hpp"

#include <cstdio>

namespace blunt::calibrate {

WorkBoundCheck check_work_bound(const ImpactMeasurement& m) {
  WorkBoundCheck c;
  c.energy = 0.5 * m.impactor_mass * m.speed * m.speed;
  c.work_bound = m.peak_force * m.peak_strain * m.height;
  c.ratio = c.work_bound > 0 ? c.energy / c.work_bound : 0;
  c.consistent = c.energy <= c.work_bound;
  if (c.consistent) return c;
  c.energy_not_absorbed = c.energy - c.work_bound;
  c.height_needed =
      m.peak_strain > 0 && m.peak_force > 0 ? c.energy / (m.peak_force * m.peak_strain) : 0;
  c.force_needed = m.peak_strain > 0 && m.height > 0 ? c.energy / (m.peak_strain * m.height) : 0;
  char text[400];
  std::snprintf(text, sizeof text,
                "impactor energy %.0f J exceeds the work bound force x travel %.0f N x %.1f %% x "
                "%.0f mm = %.0f J (ratio %.2f)",
                c.energy, m.peak_force, 100 * m.peak_strain, 1e3 * m.height, c.work_bound, c.ratio);
  c.reason = text;
  return c;
}

} // namespace blunt::calibrate
