#include "render/fields.hpp"

#include "injury/principal_strain.hpp"

#include <stdexcept>

namespace blunt {

const std::vector<FieldInfo>& known_fields() {
  static const std::vector<FieldInfo> fields = {
      {"max_principal_strain", "max principal strain", "-", 1, false},
      {"plastic_strain", "effective plastic strain", "-", 1, false},
      {"pressure", "pressure", "kPa", 1e-3, false},
      {"von_mises", "von Mises stress", "kPa", 1e-3, false},
      {"alive", "alive", "-", 1, false},
      {"displacement", "displacement", "mm", 1e3, true},
  };
  return fields;
}

const FieldInfo& field_info(const std::string& name) {
  std::string known;
  for (const FieldInfo& f : known_fields()) {
    if (f.name == name) return f;
    known += (known.empty() ? "" : ", ") + f.name;
  }
  throw std::invalid_argument("unknown field '" + name + "' (known: " + known + ")");
}

void add_max_principal_strain(const FrameTopology& topology, Frame& frame, StrainMeasure measure) {
  frame.element_fields["max_principal_strain"] =
      max_principal_strain_per_tet(topology, frame, measure);
}

std::vector<real> field_values(const FrameTopology& topology, const Frame& frame,
                               const FieldInfo& field) {
  if (field.name == "displacement") {
    std::vector<real> d(frame.positions.size());
    for (std::size_t i = 0; i < d.size(); ++i)
      d[i] = (frame.positions[i] - topology.reference_positions[i]).norm();
    return d;
  }
  const auto it = frame.element_fields.find(field.name);
  if (it == frame.element_fields.end() && field.name == "max_principal_strain")
    return max_principal_strain_per_tet(topology, frame, StrainMeasure::log);
  if (it == frame.element_fields.end())
    throw std::invalid_argument("the frame at t = " + std::to_string(frame.time) +
                                " s has no field '" + field.name + "'");
  return it->second;
}

} // namespace blunt
