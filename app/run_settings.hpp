// Declarations of the [run] settings of a case file, as ParamSpecs: the same declaration drives
// validation and the input echo in report.json, as for material parameters.
#pragma once

#include "model/materials/param_spec.hpp"

#include <span>
#include <string_view>

namespace blunt {

// end_time, frame_interval, history_interval, dt_safety, mass_scaling_dt, max_elements (threads is
// an integer and read apart).
std::span<const ParamSpec> run_param_specs();
// The keys of run.bulk_viscosity: quadratic, linear.
std::span<const ParamSpec> bulk_viscosity_specs();

// The spec called `name` in `specs`; throws std::logic_error when there is none (a bug, not an
// input error).
const ParamSpec& find_spec(std::span<const ParamSpec> specs, std::string_view name);

} // namespace blunt
