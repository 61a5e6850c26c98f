#include "app/run_settings.hpp"

#include <array>
#include <limits>
#include <stdexcept>
#include <string>

namespace blunt {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Defaults match RunCase in model/data/case.hpp.
const std::array<ParamSpec, 6> run_specs{{
    {"end_time", dim::time, 0, inf, false, true, std::nullopt,
     "simulated time at which the run ends"},
    {"frame_interval", dim::time, 0, inf, true, true, 0.0,
     "time between frames (0: first and last frame only)"},
    {"history_interval", dim::time, 0, inf, true, true, 0.0,
     "time between history rows (0: every step)"},
    {"dt_safety", dim::none, 0, 1, false, true, 0.9,
     "factor on the stable time step of the smallest element"},
    {"mass_scaling_dt", dim::time, 0, inf, true, true, 0.0,
     "target time step for mass scaling (0: off); the added mass is reported"},
    // 4 million: twice the 1.7 M tetrahedra of the paper-resolution torso, about 2.5 GB, which
    // a 16 GB workstation holds; a larger model is more often a unit slip than a plan.
    {"max_elements", dim::none, 1, 2147483647, true, true, 4e6,
     "most tetrahedra the model may have, estimated before meshing (about 0.6 kB of memory each)"},
}};

const std::array<ParamSpec, 2> viscosity_specs{{
    {"quadratic", dim::none, 0, inf, true, true, 1.5,
     "quadratic bulk viscosity coefficient (LS-DYNA Q1)"},
    {"linear", dim::none, 0, inf, true, true, 0.06,
     "linear bulk viscosity coefficient (LS-DYNA Q2)"},
}};

} // namespace

std::span<const ParamSpec> run_param_specs() {
  return run_specs;
}
std::span<const ParamSpec> bulk_viscosity_specs() {
  return viscosity_specs;
}

const ParamSpec& find_spec(std::span<const ParamSpec> specs, std::string_view name) {
  for (const ParamSpec& s : specs)
    if (s.name == name) return s;
  throw std::logic_error("no parameter declaration named '" + std::string(name) + "'");
}

} // namespace blunt
