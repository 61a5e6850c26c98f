// Declarations of [torso] (model/data/case.hpp TorsoCase, docs/torso.md).
#include "app/case_keys.hpp"
#include "model/materials/param_builders.hpp"

namespace blunt {
namespace {

using namespace key_builders;

constexpr std::string_view resolution_choices[] = {"coarse", "default", "paper"};
constexpr std::string_view liver_contact_choices[] = {"penalty", "kinematic", "tied"};

constexpr ParamSpec torso_specs[] = {
    choice("resolution", resolution_choices, "coarse",
           "mesh preset: coarse (tests, under 60k tetrahedra), default, paper (near seed 001's "
           "1.7 million elements)"),
    text("data", "$BLUNT_ANATOMY_DATA",
         "folder holding bp3d4/ (BodyParts3D 4.0) and FMA7197_Liver-welded.obj, relative to the "
         "case file"),
    text("cache", "$BLUNT_CACHE, else $XDG_CACHE_HOME/blunt, else ~/.cache/blunt",
         "folder of generated meshes, keyed by the SHA-256 of their inputs, relative to the case "
         "file"),
    choice("liver_contact", liver_contact_choices, "kinematic",
           "method of the liver's frictionless pairs with its neighbours (docs/torso.md, "
           "\"The liver's contacts\"): penalty (element stiffness), kinematic (impulses, no "
           "stiffness, sliding), tied (bonded, no sliding)"),
};

} // namespace

std::span<const ParamSpec> torso_keys() {
  return torso_specs;
}

} // namespace blunt
