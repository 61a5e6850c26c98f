// [run] and [run.bulk_viscosity]: one row per key (name, unit, range, default, description).
// Defaults that RunCase also starts from come from model/data/case.hpp case_defaults.
#include "app/case/run_settings.hpp"

#include "model/core/param_builders.hpp"
#include "model/data/case.hpp"

namespace blunt {
namespace {

using namespace key_builders;
namespace d = case_defaults;

constexpr std::string_view collapse_choices[] = {"stop", "erode"};
constexpr std::string_view frames_choices[] = {"all", "injury", "none"};

constexpr ParamSpec run_specs[] = {
    number("end_time", dim::time, positive, no_default, "simulated time at which the run ends"),
    number("frame_interval", dim::time, non_negative, d::frame_interval,
           "time between frames (0: first and last frame only)"),
    number("history_interval", dim::time, non_negative, d::history_interval,
           "time between history rows (0: every step)"),
    choice("frames", frames_choices, "all",
           "all: a frame file (.vtu) every frame_interval; injury: every frame while the run goes "
           "(the figures are drawn from them), then only the first and last and those at the "
           "injury answer's times (peaks, injury, fractures, the blow's peak force; report.json "
           "outputs.frames_kept); "
           "none: no frame files (a sweep's or calibration's runs that need only their numbers; "
           "the injury criteria still see every frame, the figures are left out)"),
    boolean("frame_stress", d::frame_stress,
            "write the Cauchy stress tensor of every element into the frames (6 values each, "
            "the largest part of a frame; pressure and von Mises stress are always written)"),
    number("dt_safety", dim::none, open_closed(0, 1), d::dt_safety,
           "factor on the stable time step of the smallest element"),
    number("mass_scaling_dt", dim::time, non_negative, d::mass_scaling_dt,
           "target time step for mass scaling (0: off); the added mass is reported"),
    boolean("assembled_step", d::assembled_step,
            "with mass scaling on: compute the assembled model's critical step at t = 0 and keep "
            "the step at most dt_safety times it (docs/time_loop.md, 'The stable step')"),
    table("bulk_viscosity", "run.bulk_viscosity", "the LS-DYNA defaults",
          "bulk viscosity coefficients = { quadratic, linear }"),
    reference("end_on_rebound", "part", "off",
              "a rigid part: the run ends, as completed, once it moves against its initial "
              "velocity (an impactor that has rebounded)"),
    choice("step_collapse", collapse_choices, "stop",
           "when the step falls below step_collapse_ratio times the first step: stop (exit 3, "
           "naming the crushed element, its part, place and time) or erode every element whose "
           "own step falls that low (its stored energy booked as eroded), and every element that "
           "inverts within a step (its energy unbooked, a warning), and go on"),
    number("step_collapse_ratio", dim::none, open_closed(0, 1), d::step_collapse_ratio,
           "the fraction of the first step below which the step has collapsed"),
    boolean("subcycling", d::subcycling,
            "multi-rate stepping: each node at the largest power-of-two multiple of the fastest "
            "step that the stable steps of its elements allow, each element at its fastest "
            "node's rate; rigid and contact nodes at the fastest step (docs/time_loop.md)"),
    integer("subcycling_levels", closed(0, 8), d::subcycling_levels,
            "with subcycling: the slowest bin steps 2^levels times the fastest (0: one rate)"),
    integer("threads", closed(0, 4096), d::threads,
            "OpenMP threads; 0: OMP_NUM_THREADS when it is set, else one per 10,000 elements "
            "up to the cores"),
    // 4 million: twice the 1.7 M tetrahedra of the paper-resolution torso, about 2.5 GB, which a
    // 16 GB workstation holds; a larger model is more often a unit slip than a plan.
    // 10 million: a 60 ms pendulum on the coarse torso takes about 65,000 steps, the paper torso's
    // 10 ms punch 21,270; ten million steps are 10 s of simulated impact at a 1 us step.
    integer("max_steps", closed(1, 2147483647), d::max_steps,
            "most steps the run may take, estimated as end_time over the first step"),
    integer("max_elements", closed(1, 2147483647), d::max_elements,
            "most tetrahedra the model may have, estimated before meshing (about 0.6 kB of "
            "memory each)"),
};

constexpr ParamSpec viscosity_specs[] = {
    number("quadratic", dim::none, non_negative, d::bulk_viscosity_quadratic,
           "quadratic bulk viscosity coefficient (LS-DYNA Q1)"),
    number("linear", dim::none, non_negative, d::bulk_viscosity_linear,
           "linear bulk viscosity coefficient (LS-DYNA Q2)"),
};

} // namespace

std::span<const ParamSpec> run_keys() {
  return run_specs;
}
std::span<const ParamSpec> bulk_viscosity_keys() {
  return viscosity_specs;
}

} // namespace blunt
