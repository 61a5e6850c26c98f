// Declarations of [injury]: the organ assessed by strain and pressure, the fracture parts and the
// pressure reference (model/data/injury_case.hpp; evaluated by injury/injury_observer).
#include "app/case/case_keys.hpp"
#include "model/core/param_builders.hpp"

namespace blunt {
namespace {

using namespace key_builders;

constexpr Dimension volume{3, 0, 0};
constexpr Dimension per_pressure{1, -1, 2}; // 1/Pa

constexpr std::string_view measure_choices[] = {"log", "green", "engineering"};
constexpr std::string_view weight_choices[] = {"sphere", "bell"};

constexpr ParamSpec injury_specs[] = {
    reference("organ", "part", "",
              "the part whose maximum principal strain and pressure are "
              "assessed (the liver in seed 001)"),
    number("strain_threshold", dim::none, open_closed(0, 1), 0.3,
           "injury when the organ's maximum principal strain, averaged over averaging_radius, "
           "reaches this (seed 001: 0.3, Shigeta et al. 2009 after Melvin 1973, an element "
           "value on the seed's fine mesh; for the 10 mm average docs/injury.md fits 0.14)"),
    number("element_strain_threshold", dim::none, open_closed(0, 1), 0.3,
           "the threshold of the criteria on each element's own (unaveraged) strain, reported "
           "beside the averaged ones (report.json injury.organ.element_wise) and marked on the "
           "strain maps, which show element strain (seed 001: 0.3)"),
    choice("strain_measure", measure_choices, "log",
           "log: ln(stretch), as the solver's erosion; green: (C - I) / 2; engineering: "
           "stretch - 1 (the threshold must be in the measure it was published in)"),
    number("averaging_radius", dim::length, closed(0, 1), 0.010,
           "the strain compared with the threshold is each element's averaged over this radius "
           "around its centroid (a nonlocal average over a fixed volume of tissue, which does not "
           "sharpen as the mesh is refined); 10 mm: a 2 cm ball, the depth of a grade II liver "
           "laceration and a few coarse liver elements; 0: each element's own strain"),
    choice("averaging_weight", weight_choices, "sphere",
           "sphere: the mean over the tissue within the radius; bell: weight (1 - r^2/R^2)^2 "
           "(Bazant & Jirasek 2002), smoother, the tissue of a ball of 0.61 R"),
    number("min_injured_volume", volume, non_negative, 0.0,
           "the guarded criterion needs this much of the organ over the threshold, against "
           "single-element spikes (both criteria are reported)"),
    references("fracture_parts", "part", "every part whose material fails by plastic strain",
               "parts whose eroded elements count as fractures (ribs); names may hold * and ?, "
               "e.g. rib_*_cortical"),
    references(
        "nearest_parts", "part", "the fracture parts",
        "parts named as nearest to the injury site (\"nearest rib\"); names may hold * and ?"),
    number("contact_filter", dim::none, closed(0, 10000), 600.0,
           "SAE J211 channel frequency class of the filter on contact forces before their peak is "
           "taken (600 for body forces; 0: raw, the peak of a kinematic contact is one step's "
           "impulse)"),
    number("pressure_p50", dim::pressure, positive, 48e3,
           "peak organ pressure of 50 % risk of AIS >= 3 liver injury (Sparks et al. 2007)"),
    optional_number("pressure_slope", per_pressure, positive, "no risk figure",
                    "slope b of the logistic risk 1 / (1 + exp(-b (p - pressure_p50))); "
                    "Sparks et al. 2007 give the 50 % point, not b in the sources here"),
};

} // namespace

std::span<const ParamSpec> injury_keys() {
  return injury_specs;
}

} // namespace blunt
