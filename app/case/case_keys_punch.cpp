// Declarations of [punch]: direction, speed, impactor and aim of a blow
// (model/data/punch_case.hpp).
#include "app/case/case_keys.hpp"
#include "model/core/param_builders.hpp"

namespace blunt {
namespace {

using namespace key_builders;

constexpr std::string_view fist_choices[] = {"bare_hand", "untrained", "boxer"};
constexpr std::string_view impactor_choices[] = {"fist", "cylinder", "hub", "bar"};

constexpr ParamSpec punch_specs[] = {
    text("direction", "",
         "frontal, lateral (from the subject's right) or rear, in the torso's BodyParts3D axes; "
         "or a vector [x, y, z] along the fist's velocity"),
    number("speed", dim::velocity, open_closed(0, 100), no_default,
           "speed of the impactor at contact (seed 001: 4 to 8 m/s)"),
    choice("impactor", impactor_choices, "fist",
           "what strikes: seed 001's rigid fist, or a pendulum impactor in free flight with its "
           "rotations locked: a flat-faced cylinder (Viano 1989), a hub with a rounded edge "
           "(Kroell 1974, Lebarbe 2012) or a bar across the blow (Cavanaugh 1986)"),
    choice("fist", fist_choices, "bare_hand",
           "effective fist mass preset: bare_hand 0.489393 kg (seed 001), untrained 1.33 kg "
           "(Neto et al. 2007), boxer 2.9 kg (Walilko et al. 2005)"),
    optional_number("fist_mass", dim::mass, open_closed(0, 100), "the preset's",
                    "effective mass of the fist, instead of the preset"),
    optional_number("mass", dim::mass, open_closed(0, 1000), "required unless fist",
                    "mass of a cylinder, hub or bar impactor (Viano 1989 and Lebarbe 2012: "
                    "23.4 kg)"),
    optional_number("diameter", dim::length, positive, "cylinder 150 mm, hub 152.4 mm, bar 25 mm",
                    "diameter of the impactor's face (the bar's own diameter)"),
    optional_number("length", dim::length, positive, "cylinder 60 mm, hub 50 mm, bar 380 mm",
                    "depth of a cylinder or hub along the blow; length of a bar across it "
                    "(horizontal, normal to the direction)"),
    optional_number("edge_radius", dim::length, non_negative, "hub 12.7 mm, else 0",
                    "rounding of the face's edge (cylinder and hub)"),
    vector("aim", dim::length, any, std::nullopt,
           "a point inside the body the blow points at (torso default: the right hypochondrium, "
           "in the liver's right lobe); the fist starts on the skin where the line through it "
           "along the direction enters the body",
           "the torso's right hypochondrium; required without a torso"),
    reference("skin", "part", "soft_tissue", "the part the impactor strikes"),
    number("gap", dim::length, non_negative, 0.001,
           "between the impactor's face (the knuckles) and the skin at t = 0"),
    number("friction", dim::none, closed(0, 10), 0.3,
           "Coulomb friction between impactor and skin (seed 001 gives none; 0.3 as for skin on "
           "skin-like surfaces)"),
    optional_number("element_size", dim::length, positive, "10 mm; bar: a quarter of its diameter",
                    "edge length of the impactor's tetrahedra"),
};

} // namespace

std::span<const ParamSpec> punch_keys() {
  return punch_specs;
}

} // namespace blunt
