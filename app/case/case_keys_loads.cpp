// Declarations of what acts on nodes and what is recorded: [[fix]], [[initial_velocity]],
// [[prescribed_velocity]] (with their node selections), [gravity] and [[history]].
#include "app/case/case_keys.hpp"
#include "model/core/param_builders.hpp"

namespace blunt {
namespace {

using namespace key_builders;

constexpr std::string_view axes[] = {"x", "y", "z"};
constexpr std::string_view one_selection = "one selection of part, box, node_set";

constexpr ParamSpec name_spec = text("name", "unnamed", "name for reaction-force histories");
constexpr ParamSpec part_spec = reference("part", "part", one_selection, "every node of this part");
constexpr ParamSpec box_spec =
    table("box", "box", one_selection, "the nodes inside { min = [x, y, z], max = [x, y, z] }");
constexpr ParamSpec node_set_spec =
    text("node_set", one_selection, "a physical group of nodes of the part's mesh");
constexpr ParamSpec dofs_spec =
    texts("dofs", axes, "[\"x\", \"y\", \"z\"]", "the components acted on");
constexpr ParamSpec velocity_spec =
    vector("velocity", dim::velocity, any, std::nullopt, "velocity components x, y, z");

constexpr ParamSpec fix_specs[] = {name_spec, part_spec, box_spec, node_set_spec, dofs_spec};

constexpr ParamSpec added_mass_specs[] = {
    text("name", "unnamed", "name in report.json"),
    part_spec,
    box_spec,
    node_set_spec,
    number("mass", dim::mass, positive, no_default,
           "added to the selected deformable nodes in proportion to their own mass"),
};

constexpr ParamSpec box_specs[] = {
    vector("min", dim::length, any, std::nullopt, "lowest corner"),
    vector("max", dim::length, any, std::nullopt, "highest corner (not below min)"),
};

constexpr ParamSpec initial_velocity_specs[] = {name_spec,     part_spec,     box_spec,
                                                node_set_spec, velocity_spec, dofs_spec};

constexpr ParamSpec prescribed_velocity_specs[] = {
    name_spec,
    part_spec,
    box_spec,
    node_set_spec,
    velocity_spec,
    dofs_spec,
    number("rise_time", dim::time, non_negative, 0.0,
           "linear ramp from rest to the velocity over this time (0: a step)"),
};

constexpr ParamSpec gravity_specs[] = {
    vector("acceleration", dim::acceleration, any, std::nullopt, "gravitational acceleration"),
};

constexpr std::string_view one_record = "one record of node, part, boundary";

constexpr ParamSpec history_specs[] = {
    text("name", {}, "column prefix in histories.csv"),
    vector("node", dim::length, any, std::nullopt, "record the node nearest to this point",
           one_record),
    reference("part", "part", one_record, "record the part's energies and mean velocity"),
    reference("boundary", "boundary", one_record,
              "record the reaction force of a named [[fix]] or [[prescribed_velocity]]"),
};

} // namespace

std::span<const ParamSpec> fix_keys() {
  return fix_specs;
}
std::span<const ParamSpec> added_mass_keys() {
  return added_mass_specs;
}
std::span<const ParamSpec> box_keys() {
  return box_specs;
}
std::span<const ParamSpec> initial_velocity_keys() {
  return initial_velocity_specs;
}
std::span<const ParamSpec> prescribed_velocity_keys() {
  return prescribed_velocity_specs;
}
std::span<const ParamSpec> gravity_keys() {
  return gravity_specs;
}
std::span<const ParamSpec> history_keys() {
  return history_specs;
}

} // namespace blunt
