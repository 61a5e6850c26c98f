// The [run] and [run.bulk_viscosity] declarations live in app/case/run_settings.cpp, one row per
// key (name, unit, range, default, description); they are reached through app/case/case_keys.hpp
// run_keys() and bulk_viscosity_keys().
#pragma once

#include "app/case/case_keys.hpp"

namespace blunt {

// The same lists under their earlier names (readers written before app/case/case_keys.hpp).
inline std::span<const ParamSpec> run_param_specs() {
  return run_keys();
}
inline std::span<const ParamSpec> bulk_viscosity_specs() {
  return bulk_viscosity_keys();
}

} // namespace blunt
