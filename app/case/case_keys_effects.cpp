// Declarations of the candidate effects that are sections of their own: [[perfusion]] (a closed
// fluid volume in a part) and [[capsule]] (a membrane over a part's surface); damage softening
// is a material table (model/materials/damage.hpp). Physics, signatures: docs/effects.md.
#include "app/case/case_keys.hpp"
#include "model/core/param_builders.hpp"

namespace blunt {
namespace {

using namespace key_builders;

constexpr ParamSpec perfusion_specs[] = {
    text("name", {}, "name of the volume; its histories.csv columns are <name>.pressure, .volume"),
    reference("part", "part", {}, "the deformable part whose boundary faces enclose the fluid"),
    number("pressure", dim::pressure, non_negative, 0.0,
           "fluid pressure p0 at the reference volume, applied from t = 0 (Sparks 2007: the "
           "perfusion pressure)"),
    number("bulk_modulus", dim::pressure, non_negative, no_default,
           "K of p = p0 + K (V0 - V) / V0: the reference volume over the fluid's compliance "
           "(0 with pressure 0: no effect)"),
};

constexpr ParamSpec capsule_specs[] = {
    text("name", {}, "name of the capsule; its histories.csv columns are <name>.energy, .eroded"),
    reference("part", "part", {}, "the deformable part whose boundary faces the capsule covers"),
    number(
        "thickness", dim::length, closed(0, 0.01), no_default,
        "reference thickness of the membrane (seed 000: 0.02 mm liver, 0.05 mm kidney; 0: none)"),
    number("E", dim::pressure, positive, no_default,
           "small-strain Young's modulus of the incompressible neo-Hookean membrane, E = 3 mu "
           "(seed 000: 160 MPa Glisson's, 50 MPa renal)"),
    number("density", dim::density, positive, 1100.0,
           "mass density of the membrane (seed 000: 1.1 g/cm^3)"),
    optional_number("failure_strain", dim::none, positive, "no failure",
                    "erode a triangle when its largest principal engineering strain reaches this "
                    "(seed 000: 0.3 Glisson's, 0.35 renal)"),
};

} // namespace

std::span<const ParamSpec> perfusion_keys() {
  return perfusion_specs;
}
std::span<const ParamSpec> capsule_keys() {
  return capsule_specs;
}

} // namespace blunt
