#include "injury/principal_strain.hpp"

#include <stdexcept>
#include <string>

namespace blunt {
namespace {

// Edge vectors from node 0 as columns: F maps the reference edges onto the current ones.
Mat3 edge_matrix(const std::vector<Vec3>& x, const std::array<index_t, 4>& tet) {
  Mat3 m;
  for (int k = 0; k < 3; ++k)
    m.col(k) = x[tet[k + 1]] - x[tet[0]];
  return m;
}

} // namespace

std::vector<real> max_principal_strain_per_tet(const FrameTopology& topology, const Frame& frame,
                                               StrainMeasure measure) {
  if (frame.positions.size() != topology.reference_positions.size())
    throw std::invalid_argument("the frame at t = " + std::to_string(frame.time) +
                                " s and its mesh differ in node count");
  std::vector<real> strain(topology.tets.size());
  for (std::size_t e = 0; e < topology.tets.size(); ++e) {
    const auto& tet = topology.tets[e];
    // Reference tets were checked for positive volume when the model was built.
    const Mat3 F = edge_matrix(frame.positions, tet) *
                   edge_matrix(topology.reference_positions, tet).inverse();
    strain[e] = max_principal_strain(F, measure);
  }
  return strain;
}

} // namespace blunt
