#include "render/fields.hpp"

#include "injury/strain_measure.hpp"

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

namespace {

Mat3 edge_matrix(const std::vector<Vec3>& x, const std::array<index_t, 4>& tet) {
  Mat3 m;
  for (int k = 0; k < 3; ++k)
    m.col(k) = x[tet[k + 1]] - x[tet[0]];
  return m;
}

std::vector<real> strain_per_tet(const FrameTopology& topology, const Frame& frame,
                                 StrainMeasure measure) {
  if (frame.positions.size() != topology.reference_positions.size())
    throw std::invalid_argument("the frame at t = " + std::to_string(frame.time) +
                                " s and its mesh differ in node count");
  std::vector<real> strain(topology.tets.size());
  for (std::size_t e = 0; e < topology.tets.size(); ++e) {
    const auto& tet = topology.tets[e];
    const Mat3 F = edge_matrix(frame.positions, tet) *
                   edge_matrix(topology.reference_positions, tet).inverse();
    strain[e] = max_principal_strain(F, measure);
  }
  return strain;
}

} // namespace

void add_max_principal_strain(const FrameTopology& topology, Frame& frame, StrainMeasure measure) {
  frame.element_fields["max_principal_strain"] = strain_per_tet(topology, frame, measure);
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
    return strain_per_tet(topology, frame, StrainMeasure::log);
  if (it == frame.element_fields.end())
    throw std::invalid_argument("the frame at t = " + std::to_string(frame.time) +
                                " s has no field '" + field.name + "'");
  return it->second;
}

} // namespace blunt
