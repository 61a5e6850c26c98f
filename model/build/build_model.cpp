// Case -> Model: meshes every part, precomputes shape gradients, volumes, lumped masses, mass
// scaling, rigid-body properties, node selections and the node-corner gather lists. Every check
// that can fail on user input happens here, before the first step.
#include "model/build/build_model.hpp"

#include "model/build/build_contacts.hpp"
#include "model/build/node_selection.hpp"
#include "model/build/part_geometry.hpp"
#include "model/elements/tet4.hpp"
#include "model/io/msh_reader.hpp"
#include "model/mesh/block_generator.hpp"
#include "model/mesh/surface_transform.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

namespace blunt {

namespace {

const char* formulation_name(Formulation f) {
  return f == Formulation::tet4 ? "tet4" : "tet4_anp";
}

struct FileMesh {
  ImportedMesh mesh;
  std::vector<index_t> global_node; // file node -> model node, -1 until a part uses it
};

struct Assembly {
  std::vector<Vec3> nodes;
  std::vector<std::vector<std::array<index_t, 4>>> part_tets; // per part
  std::map<std::string, std::vector<index_t>, std::less<>> node_sets;
  std::vector<std::vector<index_t>> part_nodes; // ascending, per part
  std::vector<SurfaceMeshing> surfaces;         // per part; filled for surface parts
};

// A mesh of the part's own (no node shared with another part).
void append_mesh(const TetMesh& mesh, size_t part, Assembly& a) {
  const auto offset = static_cast<index_t>(a.nodes.size());
  a.nodes.insert(a.nodes.end(), mesh.nodes.begin(), mesh.nodes.end());
  for (auto t : mesh.tets) {
    for (auto& n : t)
      n += offset;
    a.part_tets[part].push_back(t);
  }
}

const char* geometry_name(const PartCase& pc) {
  if (pc.block) return "block";
  if (pc.mesh) return "mesh";
  if (pc.surface) return "surface";
  if (pc.shape) return shape_kind_name(*pc.shape);
  return "none";
}

void mesh_part(const PartCase& pc, size_t part, real density,
               std::map<std::string, FileMesh>& files, Assembly& a) {
  auto& tets = a.part_tets[part];
  if (pc.block) {
    append_mesh(generate_block(pc.block->origin, pc.block->size, pc.block->divisions), part, a);
    return;
  }
  if (pc.surface) {
    append_mesh(mesh_surface_part(pc, density, a.surfaces[part]), part, a);
    return;
  }
  if (pc.shape) {
    append_mesh(mesh_shape_part(pc), part, a);
    return;
  }
  if (!pc.mesh)
    throw InputError(pc.where, "part '" + pc.name + "' has no geometry",
                     "give it one of block, mesh, surface or shape = { ... }");
  auto it = files.find(pc.mesh->file);
  if (it == files.end()) {
    FileMesh fm;
    try {
      fm.mesh = read_msh(pc.mesh->file, pc.mesh->scale);
    } catch (const InputError& e) {
      // Name both places: the case-file entry that asked for the mesh, and the mesh file.
      InputLocation where = pc.where;
      where.key = pc.where.key.empty() ? "mesh.file" : pc.where.key + ".mesh.file";
      const std::string mesh_place =
          e.where().file + (e.where().line > 0 ? ":" + std::to_string(e.where().line) : "");
      throw InputError(where, mesh_place + ": " + e.problem(), e.fix());
    }
    fm.global_node.assign(fm.mesh.nodes.size(), -1);
    it = files.emplace(pc.mesh->file, std::move(fm)).first;
  }
  FileMesh& fm = it->second;
  int group = -1;
  if (!pc.mesh->group.empty()) {
    const auto g = std::find(fm.mesh.groups.begin(), fm.mesh.groups.end(), pc.mesh->group);
    if (g == fm.mesh.groups.end()) {
      std::string names;
      for (const auto& n : fm.mesh.groups)
        if (!n.empty()) names += (names.empty() ? "" : ", ") + n;
      throw InputError(pc.where,
                       "mesh file '" + pc.mesh->file + "' has no volume group '" + pc.mesh->group +
                           "'",
                       "use one of: " + names);
    }
    group = static_cast<int>(g - fm.mesh.groups.begin());
  }
  const auto global = [&](index_t file_node) {
    index_t& g = fm.global_node[file_node];
    if (g < 0) {
      g = static_cast<index_t>(a.nodes.size());
      a.nodes.push_back(fm.mesh.nodes[file_node]);
    }
    return g;
  };
  for (size_t t = 0; t < fm.mesh.tets.size(); ++t) {
    if (group >= 0 && fm.mesh.tet_group[t] != group) continue;
    const auto& ft = fm.mesh.tets[t];
    tets.push_back({global(ft[0]), global(ft[1]), global(ft[2]), global(ft[3])});
  }
  if (tets.empty())
    throw InputError(pc.where,
                     "part '" + pc.name + "' selects no tetrahedra in '" + pc.mesh->file + "'",
                     "check the group name");
}

// Node sets of mesh files, renumbered to model nodes (only nodes some part uses).
void collect_node_sets(const std::map<std::string, FileMesh>& files, Assembly& a) {
  for (const auto& [file, fm] : files)
    for (const auto& [name, nodes] : fm.mesh.node_sets) {
      auto& out = a.node_sets[name];
      for (const index_t n : nodes)
        if (fm.global_node[n] >= 0) out.push_back(fm.global_node[n]);
      std::sort(out.begin(), out.end());
      out.erase(std::unique(out.begin(), out.end()), out.end());
    }
}

// Stable step of one element in its reference state, before the safety factor.
real reference_element_dt(const std::array<Vec3, 4>& X, real volume, real wave_speed) {
  return tet4::min_altitude(X, volume) / wave_speed;
}

real law_wave_speed(const Material& m) {
  return std::visit([](const auto& law) { return law.reference_wave_speed(); }, *m.law);
}

void build_gather_lists(Model& m) {
  const size_t n = m.x0.size();
  std::vector<index_t> count(n + 1, 0);
  for (const TetBlock& b : m.blocks)
    for (const auto& t : b.nodes)
      for (const index_t i : t)
        ++count[i + 1];
  std::partial_sum(count.begin(), count.end(), count.begin());
  m.node_corner_offsets = count;
  m.node_corners.assign(static_cast<size_t>(count[n]), 0);
  std::vector<index_t> fill(count.begin(), count.end() - 1);
  // Corners visited in ascending global corner order, so each node's list is ascending.
  for (const TetBlock& b : m.blocks)
    for (index_t e = 0; e < b.size(); ++e)
      for (int k = 0; k < 4; ++k)
        m.node_corners[fill[b.nodes[e][k]]++] = b.first_corner + 4 * e + k;
}

void build_local_numbering(TetBlock& b, size_t model_nodes) {
  std::vector<index_t> local(model_nodes, -1);
  for (const auto& t : b.nodes)
    for (const index_t n : t)
      if (local[n] < 0) local[n] = 0;
  b.local_to_global.clear();
  for (size_t n = 0; n < model_nodes; ++n)
    if (local[n] >= 0) {
      local[n] = static_cast<index_t>(b.local_to_global.size());
      b.local_to_global.push_back(static_cast<index_t>(n));
    }
  b.local_nodes.resize(b.nodes.size());
  std::vector<index_t> count(b.local_to_global.size() + 1, 0);
  for (size_t e = 0; e < b.nodes.size(); ++e)
    for (int k = 0; k < 4; ++k) {
      b.local_nodes[e][k] = local[b.nodes[e][k]];
      ++count[b.local_nodes[e][k] + 1];
    }
  std::partial_sum(count.begin(), count.end(), count.begin());
  b.local_node_elem_offsets = count;
  b.local_node_elems.assign(static_cast<size_t>(count.back()), 0);
  std::vector<index_t> fill(count.begin(), count.end() - 1);
  for (size_t e = 0; e < b.nodes.size(); ++e)
    for (int k = 0; k < 4; ++k)
      b.local_node_elems[fill[b.local_nodes[e][k]]++] = static_cast<index_t>(e);
}

void build_rigid_body(const PartCase& pc, int part, Model& m, const std::vector<index_t>& nodes) {
  RigidBody body;
  body.name = pc.name;
  body.part = part;
  body.nodes = nodes;
  real mass = 0;
  Vec3 first = Vec3::Zero();
  for (const index_t n : nodes) {
    mass += m.mass[n];
    first += m.mass[n] * m.x0[n];
  }
  if (!(mass > 0))
    throw InputError(pc.where, "rigid part '" + pc.name + "' has no mass",
                     "give it a density or rigid = { mass = ... }");
  Vec3 center = first / mass;
  Mat3 inertia = Mat3::Zero();
  for (const index_t n : nodes) {
    const Vec3 r = m.x0[n] - center;
    inertia += m.mass[n] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  const RigidCase& rc = pc.rigid;
  if (rc.mass) {
    inertia *= *rc.mass / mass;
    mass = *rc.mass;
  }
  if (rc.center) center = *rc.center;
  if (rc.inertia) inertia = rc.inertia->asDiagonal();
  // A body that is thin or a point has a singular lumped inertia: keep it invertible.
  const real floor = 1e-12 * std::max(inertia.trace(), mass * 1e-6);
  inertia.diagonal().array() += floor;
  body.mass = mass;
  body.center0 = center;
  body.inertia0 = inertia;
  body.velocity0 = rc.velocity;
  body.angular_velocity0 = rc.angular_velocity;
  body.free_translation = rc.free_translation;
  body.free_rotation = rc.free_rotation;
  const int index = static_cast<int>(m.rigid_bodies.size());
  for (const index_t n : nodes) {
    if (m.node_rigid_body[n] >= 0)
      throw InputError(pc.where, "part '" + pc.name + "' shares nodes with another rigid part",
                       "merge the two rigid parts into one");
    m.node_rigid_body[n] = index;
    const Vec3 r = m.x0[n] - center;
    m.v0[n] = rc.velocity + rc.angular_velocity.cross(r);
  }
  m.rigid_bodies.push_back(std::move(body));
}

std::vector<index_t> nodes_of(const std::vector<std::array<index_t, 4>>& tets) {
  std::vector<index_t> nodes;
  for (const auto& t : tets)
    nodes.insert(nodes.end(), t.begin(), t.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

void apply_settled_positions(const Case& c, const SettledGeometry& settled, Assembly& a) {
  for (size_t p = 0; p < c.parts.size(); ++p) {
    const auto it = settled.positions.find(c.parts[p].name);
    if (it == settled.positions.end()) continue;
    const std::vector<index_t> nodes = nodes_of(a.part_tets[p]);
    if (nodes.size() != it->second.size())
      throw InputError(c.parts[p].where,
                       "part '" + c.parts[p].name + "' has " + std::to_string(nodes.size()) +
                           " nodes but settled with " + std::to_string(it->second.size()),
                       "a settling part must not share nodes with parts outside the stage");
    for (size_t k = 0; k < nodes.size(); ++k)
      a.nodes[nodes[k]] = it->second[k];
  }
}

// place = { above = ..., gap = ... }, in part order (a part may be placed above a placed one).
void place_parts(const Case& c, const std::map<std::string, int, std::less<>>& part_index,
                 Assembly& a) {
  for (size_t p = 0; p < c.parts.size(); ++p) {
    if (!c.parts[p].place) continue;
    const PlacementCase& pl = *c.parts[p].place;
    const int below = part_index.at(pl.above);
    if (below == static_cast<int>(p))
      throw InputError(pl.where, "part '" + c.parts[p].name + "' cannot be placed above itself",
                       "name another part");
    real top = -std::numeric_limits<real>::infinity();
    for (const index_t n : nodes_of(a.part_tets[below]))
      top = std::max(top, a.nodes[n].z());
    const std::vector<index_t> nodes = nodes_of(a.part_tets[p]);
    for (size_t q = 0; q < c.parts.size(); ++q) {
      if (q == p) continue;
      const std::vector<index_t> other = nodes_of(a.part_tets[q]);
      std::vector<index_t> shared;
      std::set_intersection(nodes.begin(), nodes.end(), other.begin(), other.end(),
                            std::back_inserter(shared));
      if (!shared.empty())
        throw InputError(pl.where,
                         "part '" + c.parts[p].name + "' shares nodes with part '" +
                             c.parts[q].name + "' and cannot be moved on its own",
                         "place only parts meshed on their own (block, surface or shape)");
    }
    real bottom = std::numeric_limits<real>::infinity();
    for (const index_t n : nodes)
      bottom = std::min(bottom, a.nodes[n].z());
    const real dz = top + pl.gap - bottom;
    for (const index_t n : nodes)
      a.nodes[n].z() += dz;
  }
}

} // namespace

std::shared_ptr<const Model> build_model(const Case& c) {
  if (!c.settle) return build_model(c, nullptr);
  Observer quiet;
  const SettledGeometry settled = settle_parts(c, quiet);
  return build_model(c, &settled);
}

std::shared_ptr<const Model> build_model(const Case& c, const SettledGeometry* settled) {
  auto model = std::make_shared<Model>();
  Model& m = *model;
  m.case_file = c.file;
  m.run = c.run;
  m.gravity = c.gravity;

  std::map<std::string, int, std::less<>> material_index;
  for (const MaterialCase& mc : c.materials) {
    Material mat;
    mat.name = mc.name;
    mat.law_name = mc.law;
    mat.density = mc.density;
    mat.failure = mc.failure;
    if (mc.law != "rigid") {
      try {
        mat.law = make_law(mc.law, mc.density, mc.params, mc.prony);
      } catch (const std::invalid_argument& e) {
        throw InputError(mc.where, e.what(), "correct the material's parameters");
      }
    }
    material_index[mc.name] = static_cast<int>(m.materials.size());
    m.materials.push_back(std::move(mat));
  }

  Assembly a;
  a.part_tets.resize(c.parts.size());
  a.surfaces.resize(c.parts.size());
  std::map<std::string, FileMesh> files;
  std::map<std::string, int, std::less<>> part_index;
  for (size_t p = 0; p < c.parts.size(); ++p) {
    const PartCase& pc = c.parts[p];
    const auto mi = material_index.find(pc.material);
    if (mi == material_index.end())
      throw InputError(pc.where,
                       "part '" + pc.name + "' names material '" + pc.material +
                           "', which is not defined",
                       "add a [[material]] with that name or correct the part's material");
    Part part;
    part.name = pc.name;
    part.material = mi->second;
    part.formulation = pc.formulation;
    part_index[pc.name] = static_cast<int>(p);
    m.parts.push_back(part);
    mesh_part(pc, p, m.materials[mi->second].density, files, a);
  }
  collect_node_sets(files, a);
  if (settled) apply_settled_positions(c, *settled, a);
  place_parts(c, part_index, a);

  const size_t node_count = a.nodes.size();
  m.x0 = a.nodes;
  // Contact first: resolving overlaps may move nodes before any reference geometry is taken.
  build_contacts(c, part_index, a.part_tets, m, settled != nullptr);
  m.v0.assign(node_count, Vec3::Zero());
  m.mass.assign(node_count, 0);
  m.node_rigid_body.assign(node_count, -1);
  a.part_nodes.resize(c.parts.size());

  // Shape gradients, volumes and lumped masses for every tet of every part.
  m.summary.parts.resize(c.parts.size());
  std::vector<std::vector<tet4::ShapeGradients>> part_grads(c.parts.size());
  std::vector<std::vector<real>> part_volumes(c.parts.size());
  for (size_t p = 0; p < c.parts.size(); ++p) {
    const Material& mat = m.materials[m.parts[p].material];
    PartSummary& ps = m.summary.parts[p];
    ps.name = c.parts[p].name;
    ps.law = mat.law_name;
    ps.formulation = mat.law_name == "rigid" ? "rigid" : formulation_name(c.parts[p].formulation);
    for (const auto& t : a.part_tets[p]) {
      const std::array<Vec3, 4> X{m.x0[t[0]], m.x0[t[1]], m.x0[t[2]], m.x0[t[3]]};
      const real v = tet4::signed_volume(X[0], X[1], X[2], X[3]);
      if (!(v > 0))
        throw InputError(c.parts[p].where,
                         "part '" + ps.name +
                             "' has an inverted or degenerate tetrahedron (volume " +
                             std::to_string(v) + " m^3)",
                         "re-mesh the part or re-orient the element");
      part_grads[p].push_back(tet4::shape_gradients(X));
      part_volumes[p].push_back(v);
      ps.volume += v;
      for (const index_t n : t)
        m.mass[n] += 0.25 * mat.density * v;
      a.part_nodes[p].insert(a.part_nodes[p].end(), t.begin(), t.end());
    }
    ps.elements = static_cast<long>(a.part_tets[p].size());
    ps.mass = mat.density * ps.volume;
    auto& pn = a.part_nodes[p];
    std::sort(pn.begin(), pn.end());
    pn.erase(std::unique(pn.begin(), pn.end()), pn.end());
    ps.geometry = geometry_name(c.parts[p]);
    std::vector<Vec3> points;
    for (const index_t n : pn)
      points.push_back(m.x0[n]);
    const BoundingBox box = bounding_box(points);
    ps.box_min = box.min;
    ps.box_max = box.max;
    ps.surface_volume = a.surfaces[p].surface_volume;
    ps.meshed_volume = a.surfaces[p].meshed_volume;
  }

  m.part_nodes = a.part_nodes;

  // Deformable parts become blocks (topology tets first, in block order); rigid parts follow.
  index_t corner = 0, topo_tet = 0;
  m.topology.reference_positions = m.x0;
  for (const PartCase& pc : c.parts)
    m.topology.part_names.push_back(pc.name);
  std::vector<real> added_node_mass(c.run.mass_scaling_dt > 0 ? node_count : 0, 0);
  const real safety = c.run.dt_safety;
  real initial_dt = std::numeric_limits<real>::infinity();
  for (size_t p = 0; p < c.parts.size(); ++p) {
    const Material& mat = m.materials[m.parts[p].material];
    if (mat.law_name == "rigid") continue;
    TetBlock b;
    b.part = static_cast<int>(p);
    b.material = m.parts[p].material;
    b.formulation = m.parts[p].formulation;
    b.nodes = a.part_tets[p];
    b.grad_N0 = std::move(part_grads[p]);
    b.volume0 = std::move(part_volumes[p]);
    if (c.run.mass_scaling_dt > 0) b.density_scale.assign(b.nodes.size(), 1);
    b.first_corner = corner;
    corner += 4 * b.size();
    const real c0 = law_wave_speed(mat);
    for (index_t e = 0; e < b.size(); ++e) {
      const auto& t = b.nodes[e];
      const real dt_e =
          reference_element_dt({m.x0[t[0]], m.x0[t[1]], m.x0[t[2]], m.x0[t[3]]}, b.volume0[e], c0);
      real dt_scaled = dt_e;
      if (c.run.mass_scaling_dt > 0 && safety * dt_e < c.run.mass_scaling_dt) {
        // dt grows with sqrt(density): scale the density so that safety * dt_e = target.
        const real scale = std::pow(c.run.mass_scaling_dt / (safety * dt_e), 2);
        b.density_scale[e] = scale;
        const real added = (scale - 1) * mat.density * b.volume0[e];
        m.summary.parts[p].added_mass += added;
        for (const index_t n : t) {
          m.mass[n] += 0.25 * added;
          added_node_mass[n] += 0.25 * added;
        }
        dt_scaled = dt_e * std::sqrt(scale);
      }
      initial_dt = std::min(initial_dt, safety * dt_scaled);
    }
    build_local_numbering(b, node_count);
    m.block_tet_offset.push_back(topo_tet);
    for (const auto& t : b.nodes) {
      m.topology.tets.push_back(t);
      m.topology.tet_part.push_back(static_cast<int>(p));
    }
    topo_tet += b.size();
    m.blocks.push_back(std::move(b));
  }
  m.corner_count = corner;
  if (!added_node_mass.empty()) {
    m.physical_mass_fraction.assign(node_count, 1);
    for (size_t n = 0; n < node_count; ++n)
      if (m.mass[n] > 0) m.physical_mass_fraction[n] = 1 - added_node_mass[n] / m.mass[n];
  }
  build_gather_lists(m);

  for (size_t p = 0; p < c.parts.size(); ++p) {
    if (m.materials[m.parts[p].material].law_name != "rigid") continue;
    m.parts[p].rigid_body = static_cast<int>(m.rigid_bodies.size());
    build_rigid_body(c.parts[p], static_cast<int>(p), m, a.part_nodes[p]);
    std::vector<index_t> ids;
    for (const auto& t : a.part_tets[p]) {
      ids.push_back(topo_tet++);
      m.topology.tets.push_back(t);
      m.topology.tet_part.push_back(static_cast<int>(p));
    }
    m.rigid_tets.emplace_back(static_cast<int>(p), std::move(ids));
  }

  if (!c.run.end_on_rebound.empty()) {
    const auto it = part_index.find(c.run.end_on_rebound);
    const int body = it == part_index.end() ? -1 : m.parts[it->second].rigid_body;
    if (body < 0 || m.rigid_bodies[body].velocity0.squaredNorm() == 0)
      throw InputError(c.run.end_on_rebound_where,
                       "end_on_rebound names '" + c.run.end_on_rebound +
                           "', which is no rigid part with an initial velocity",
                       "name the impactor: a part of a rigid material with rigid = { velocity = "
                       "... }");
    m.rebound_body = body;
  }

  const NodeSelector selector{c, m, part_index, a.part_nodes, a.node_sets};
  for (const VelocityCase& vc : c.initial_velocities)
    for (const index_t n : selector.select(vc.nodes))
      for (int d = 0; d < 3; ++d)
        if (vc.dofs[d] && m.node_rigid_body[n] < 0) m.v0[n][d] = vc.velocity[d];
  const auto add_constraint = [&](const NodeSelection& sel, const std::string& name,
                                  const std::array<bool, 3>& dofs, const Vec3& velocity,
                                  real rise_time) {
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
  };
  for (const FixCase& f : c.fixes)
    add_constraint(f.nodes, f.name, f.dofs, Vec3::Zero(), 0);
  for (const VelocityCase& p : c.prescribed_velocities)
    add_constraint(p.nodes, p.name, p.dofs, p.velocity, p.rise_time);

  for (const HistoryCase& h : c.histories) {
    HistoryChannel ch;
    ch.name = h.name;
    switch (h.kind) {
    case HistoryCase::Kind::node: {
      ch.kind = HistoryChannel::Kind::node;
      real best = std::numeric_limits<real>::infinity();
      for (size_t n = 0; n < node_count; ++n)
        if (const real d = (m.x0[n] - h.point).squaredNorm(); d < best) {
          best = d;
          ch.node = static_cast<index_t>(n);
        }
      break;
    }
    case HistoryCase::Kind::part: {
      ch.kind = HistoryChannel::Kind::part;
      const auto it = part_index.find(h.target);
      if (it == part_index.end())
        throw InputError(
            h.where, "history '" + h.name + "' names part '" + h.target + "', which does not exist",
            "use the name of a [[part]]");
      ch.part = it->second;
      break;
    }
    case HistoryCase::Kind::boundary: {
      ch.kind = HistoryChannel::Kind::boundary;
      for (size_t k = 0; k < m.constraints.size(); ++k)
        if (m.constraints[k].name == h.target) ch.constraint = static_cast<int>(k);
      if (ch.constraint < 0)
        throw InputError(h.where,
                         "history '" + h.name + "' names boundary '" + h.target +
                             "', which is no [[fix]] or [[prescribed_velocity]]",
                         "use the name of a fix or prescribed velocity");
      break;
    }
    }
    m.histories.push_back(ch);
  }

  m.summary.nodes = static_cast<long>(node_count);
  m.summary.elements = static_cast<long>(m.topology.tets.size());
  m.summary.initial_dt = std::isfinite(initial_dt) ? initial_dt : 0;
  return model;
}

ModelSummary summarize(const Model& m) {
  return m.summary;
}

} // namespace blunt
