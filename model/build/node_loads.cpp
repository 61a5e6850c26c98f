#include "model/build/node_loads.hpp"

namespace blunt {
namespace {

void add_constraint(const NodeSelector& selector, const NodeSelection& sel, const std::string& name,
                    const std::array<bool, 3>& dofs, const Vec3& velocity, real rise_time,
                    Model& m) {
  NodeConstraint nc;
  nc.name = name;
  nc.nodes = selector.select(sel);
  for (const index_t n : nc.nodes)
    if (m.node_rigid_body[n] >= 0)
      throw InputError(sel.where, "'" + name + "' constrains nodes of a rigid part",
                       "restrict the rigid body with free_translation / free_rotation instead");
  nc.dofs = dofs;
  nc.velocity = velocity;
  nc.rise_time = rise_time;
  const Vec3 v_start = nc.velocity_at(0);
  for (const index_t n : nc.nodes)
    for (int d = 0; d < 3; ++d)
      if (dofs[d]) m.v0[n][d] = v_start[d];
  m.constraints.push_back(std::move(nc));
}

} // namespace

void apply_initial_velocities(const Case& c, const NodeSelector& selector, Model& m) {
  for (const VelocityCase& vc : c.initial_velocities)
    for (const index_t n : selector.select(vc.nodes))
      for (int d = 0; d < 3; ++d)
        if (vc.dofs[d] && m.node_rigid_body[n] < 0) m.v0[n][d] = vc.velocity[d];
}

void add_constraints(const Case& c, const NodeSelector& selector, Model& m) {
  for (const FixCase& f : c.fixes)
    add_constraint(selector, f.nodes, f.name, f.dofs, Vec3::Zero(), 0, m);
  for (const VelocityCase& p : c.prescribed_velocities)
    add_constraint(selector, p.nodes, p.name, p.dofs, p.velocity, p.rise_time, m);
}

} // namespace blunt
