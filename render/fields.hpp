// The quantities a strain map can show, read from a Frame: the per-element fields the solver
// writes, and the per-node displacement magnitude. Each comes with the label, unit and factor it
// is shown in (stresses in kPa, displacement in mm, strains as they are).
#pragma once

#include "model/data/frame.hpp"
#include "model/data/injury_case.hpp"

#include <string>
#include <vector>

namespace blunt {

struct FieldInfo {
  std::string name;  // as in the frame ("max_principal_strain", ...)
  std::string label; // for titles and colour bars
  std::string unit;  // of the shown values ("-", "kPa", "mm")
  double factor = 1; // shown value = SI value * factor
  bool per_node = false;
};

// max_principal_strain (default), plastic_strain, pressure, von_mises, alive, displacement.
const std::vector<FieldInfo>& known_fields();
// Throws std::invalid_argument naming the known fields.
const FieldInfo& field_info(const std::string& name);

// The field's SI values, one per tet (per node for a per-node field). The frames blunt writes
// carry no strain (it follows from the positions): max_principal_strain missing from the frame
// is computed here in the log measure (add_max_principal_strain gives the others). Throws
// std::invalid_argument when the frame does not hold another field (a run written without it).
std::vector<real> field_values(const FrameTopology& topology, const Frame& frame,
                               const FieldInfo& field);

// Sets frame.element_fields["max_principal_strain"] from the deformation gradient of each tet
// (F = current edges times the inverse of the reference edges, uniform in a linear tet), in
// `measure` (injury/strain_measure.hpp: the measure the run's injury threshold is stated in).
void add_max_principal_strain(const FrameTopology& topology, Frame& frame, StrainMeasure measure);

} // namespace blunt
