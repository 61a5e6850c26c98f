// [run] and [gravity], read through their declarations (app/case/run_settings.cpp,
// app/case/case_keys_loads.cpp).
#include "app/case/case_sections.hpp"
#include "app/case/run_settings.hpp"

namespace blunt {

RunCase read_run_section(TableReader& t) {
  t.bind(run_keys());
  RunCase run;
  run.end_time = t.number("end_time");
  run.frame_interval = t.number("frame_interval");
  run.history_interval = t.number("history_interval");
  const std::string frames = t.choice("frames", "frame output");
  run.frames = frames == "all"      ? RunCase::FrameOutput::all
               : frames == "injury" ? RunCase::FrameOutput::injury
                                    : RunCase::FrameOutput::none;
  run.frame_stress = t.flag("frame_stress");
  run.dt_safety = t.number("dt_safety");
  run.mass_scaling_dt = t.number("mass_scaling_dt");
  run.assembled_step = t.flag("assembled_step");
  if (std::optional<TableReader> bv = t.table("bulk_viscosity")) {
    bv->bind(bulk_viscosity_keys());
    run.bulk_viscosity_quadratic = bv->number("quadratic");
    run.bulk_viscosity_linear = bv->number("linear");
    bv->check_unknown_keys();
  }
  if (std::optional<std::string> part = t.string("end_on_rebound")) {
    run.end_on_rebound = *part;
    run.end_on_rebound_where = t.where("end_on_rebound");
  }
  run.step_collapse = t.choice("step_collapse", "step collapse action") == "erode"
                          ? RunCase::StepCollapse::erode
                          : RunCase::StepCollapse::stop;
  run.step_collapse_ratio = t.number("step_collapse_ratio");
  run.subcycling = t.flag("subcycling");
  run.subcycling_levels = static_cast<int>(t.whole("subcycling_levels"));
  run.threads = static_cast<int>(t.whole("threads"));
  run.max_elements = static_cast<long>(t.whole("max_elements"));
  run.max_steps = static_cast<long>(t.whole("max_steps"));
  run.max_steps_where = t.where("max_steps");
  t.check_unknown_keys();
  return run;
}

Vec3 read_gravity(TableReader& t) {
  t.bind(gravity_keys());
  const Vec3 g = t.vec("acceleration");
  t.check_unknown_keys();
  return g;
}

} // namespace blunt
