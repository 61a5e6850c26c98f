#include "model/build/step_budget.hpp"

#include "model/core/error.hpp"
#include "model/core/number_text.hpp"

#include <cmath>

namespace blunt {

void check_step_budget(const Case& c, const ModelSummary& s) {
  if (!(s.initial_dt > 0)) return; // no deformable element: the run takes the end time at once
  const double steps = c.run.end_time / s.initial_dt;
  if (steps <= static_cast<double>(c.run.max_steps)) return;
  const PartSummary* fastest = nullptr;
  for (const PartSummary& p : s.parts)
    if (p.stable_dt > 0 && (!fastest || p.stable_dt < fastest->stable_dt)) fastest = &p;
  std::string problem = "the run would take about " + number_text("%.3g", steps) +
                        " steps (end_time " + number_text("%.4g", c.run.end_time) +
                        " s over a first step of " + number_text("%.3g", s.initial_dt) + " s";
  if (fastest)
    problem += ", set by part '" + fastest->name + "', whose elements step at " +
               number_text("%.3g", fastest->stable_dt) + " s";
  problem += "); the limit is " + std::to_string(c.run.max_steps) + " steps ([run] max_steps)";
  const std::string fix =
      "check the material of " + (fastest ? "part '" + fastest->name + "'" : "the parts") +
      " (a step this short comes from a modulus far too high or a density far too low for its "
      "element size) and end_time; or set [run] mass_scaling_dt; or, if the run is meant to be "
      "this long, raise max_steps in [run]";
  InputLocation where = c.run.max_steps_where;
  if (where.file.empty()) where = {c.file, 0, "run.max_steps"};
  where.key = "run.max_steps";
  throw InputError(where, problem, fix);
}

} // namespace blunt
