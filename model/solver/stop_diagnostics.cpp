#include "model/solver/stop_diagnostics.hpp"

#include "model/elements/tet4.hpp"
#include "model/solver/rigid_bodies.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace blunt {

std::string describe_inversion(const Model& m, const SolverState& s, index_t global_e) {
  for (size_t b = 0; b < m.blocks.size(); ++b) {
    const TetBlock& block = m.blocks[b];
    if (global_e >= block.size()) {
      global_e -= block.size();
      continue;
    }
    const auto& c = block.nodes[global_e];
    const Mat3 F =
        tet4::nodal_gradient({s.x[c[0]], s.x[c[1]], s.x[c[2]], s.x[c[3]]}, block.grad_N0[global_e]);
    std::ostringstream msg;
    msg << "element " << global_e << " of part '" << m.parts[block.part].name
        << "' inverted at t = " << s.time << " s (J = " << F.determinant()
        << "); reduce dt_safety, refine the mesh there, or use formulation = \"tet4_anp\"";
    return msg.str();
  }
  return "an element inverted";
}

CrushedElement most_crushed_element(const Model& m, const SolverState& s) {
  CrushedElement out;
  real worst = std::numeric_limits<real>::infinity();
  index_t topo = 0;
  const std::vector<Vec3>& x0 = m.topology.reference_positions;
  for (size_t b = 0; b < m.blocks.size(); ++b) {
    const TetBlock& block = m.blocks[b];
    for (index_t e = 0; e < block.size(); ++e, ++topo) {
      if (!s.blocks[b].alive[e]) continue;
      const auto& c = block.nodes[e];
      const std::array<Vec3, 4> x{s.x[c[0]], s.x[c[1]], s.x[c[2]], s.x[c[3]]};
      const std::array<Vec3, 4> r{x0[c[0]], x0[c[1]], x0[c[2]], x0[c[3]]};
      const real h = tet4::min_altitude(x, std::abs(tet4::signed_volume(x[0], x[1], x[2], x[3])));
      const real h0 = tet4::min_altitude(r, std::abs(tet4::signed_volume(r[0], r[1], r[2], r[3])));
      if (!(h0 > 0) || !(h / h0 < worst)) continue;
      worst = h / h0;
      out.element = topo;
      out.part = m.parts[block.part].name;
      out.position = 0.25 * (x[0] + x[1] + x[2] + x[3]);
      out.altitude = h, out.initial_altitude = h0;
    }
  }
  return out;
}

std::string describe_collapse(const Model& m, const SolverState& s, real first_dt, real dt) {
  const CrushedElement c = most_crushed_element(m, s);
  std::ostringstream msg;
  msg << "the time step collapsed from " << first_dt << " s to " << dt << " s at t = " << s.time
      << " s: element " << (c.element >= 0 ? c.element : 0) << " of part '"
      << (c.element >= 0 ? c.part : "?") << "' at (" << c.position.x() << ", " << c.position.y()
      << ", " << c.position.z() << ") m is crushed to an altitude of " << c.altitude << " m from "
      << c.initial_altitude
      << " m; refine the mesh there, use formulation = \"tet4_anp\", reduce the loading rate, "
         "or erode such elements with [run] step_collapse = \"erode\"";
  return msg.str();
}

std::vector<real> part_energies(const Model& m, const SolverState& s) {
  std::vector<real> energy(m.parts.size(), 0);
  for (size_t p = 0; p < m.parts.size(); ++p) {
    const int body = m.parts[p].rigid_body;
    if (body >= 0) {
      energy[p] = rigid_kinetic_energy(m.rigid_bodies[body], s.rigid[body]);
      continue;
    }
    for (const index_t n : m.part_nodes[p])
      energy[p] += 0.5 * s.mass[n] * s.v_full[n].squaredNorm() + s.node_work[n];
  }
  return energy;
}

std::string describe_energy_growth(const Model& m, const SolverState& s, real error,
                                   const std::vector<real>& before, real t_before) {
  const std::vector<real> now = part_energies(m, s);
  size_t worst = 0;
  real growth = -std::numeric_limits<real>::infinity();
  for (size_t p = 0; p < now.size() && p < before.size(); ++p)
    if (now[p] - before[p] > growth) growth = now[p] - before[p], worst = p;
  std::ostringstream msg;
  msg << "energy balance error " << 100 * error << " % at t = " << s.time
      << " s: the run went unstable";
  if (!now.empty() && std::isfinite(growth))
    msg << "; part '" << m.parts[worst].name << "' gained the most energy since t = " << t_before
        << " s (" << growth << " J, kinetic plus internal work)";
  msg << "; reduce dt_safety, lower the penalty_scale of its contacts, or refine its mesh";
  return msg.str();
}

} // namespace blunt
