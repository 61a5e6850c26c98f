// [run] and [gravity].
#include "app/case_sections.hpp"
#include "app/run_settings.hpp"

namespace blunt {
namespace {

const ParamSpec& run_spec(std::string_view name) {
  return find_spec(run_param_specs(), name);
}

} // namespace

RunCase read_run_section(TableReader& t) {
  RunCase run;
  run.end_time = t.param(run_spec("end_time"));
  run.frame_interval = t.param(run_spec("frame_interval"));
  run.history_interval = t.param(run_spec("history_interval"));
  run.dt_safety = t.param(run_spec("dt_safety"));
  run.mass_scaling_dt = t.param(run_spec("mass_scaling_dt"));
  run.max_elements = static_cast<long>(t.param(run_spec("max_elements")));
  if (std::optional<TableReader> bv = t.table("bulk_viscosity")) {
    run.bulk_viscosity_quadratic = bv->param(find_spec(bulk_viscosity_specs(), "quadratic"));
    run.bulk_viscosity_linear = bv->param(find_spec(bulk_viscosity_specs(), "linear"));
    bv->check_unknown_keys();
  }
  if (std::optional<std::string> part = t.string("end_on_rebound")) {
    run.end_on_rebound = *part;
    run.end_on_rebound_where = t.where("end_on_rebound");
  }
  if (std::optional<long long> threads = t.integer("threads")) {
    if (*threads < 0 || *threads > 4096)
      t.fail("threads", "threads must be between 0 and 4096, got " + std::to_string(*threads),
             "use threads = 0 for the OpenMP default, or the number of cores to use");
    run.threads = static_cast<int>(*threads);
  }
  t.check_unknown_keys();
  return run;
}

Vec3 read_gravity(TableReader& t) {
  std::optional<Vec3> g = t.vector("acceleration", dim::acceleration);
  if (!g)
    t.fail_missing("acceleration", "missing required key 'acceleration'",
                   "add acceleration = [0, 0, \"-9.81 m/s^2\"] to [gravity]");
  t.check_unknown_keys();
  return *g;
}

} // namespace blunt
