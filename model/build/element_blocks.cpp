#include "model/build/element_blocks.hpp"

#include "model/elements/tet4.hpp"
#include "model/elements/tet_quality.hpp"
#include "model/mesh/surface_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace blunt {
namespace {

const char* formulation_name(Formulation f) {
  return f == Formulation::tet4 ? "tet4" : "tet4_anp";
}

const char* geometry_name(const PartCase& pc) {
  if (pc.block) return "block";
  if (pc.mesh) return "mesh";
  if (pc.surface) return "surface";
  if (pc.shape) return shape_kind_name(*pc.shape);
  return "none";
}

// Stable step of one element in its reference state, before the safety factor.
real reference_element_dt(const std::array<Vec3, 4>& X, real volume, real wave_speed) {
  return tet4::min_altitude(X, volume) / wave_speed;
}

real law_wave_speed(const Material& m) {
  return std::visit([](const auto& law) { return law.reference_wave_speed(); }, *m.law);
}

} // namespace

void build_gather_lists(Model& m) {
  const size_t n = m.x0.size();
  std::vector<index_t> count(n + 1, 0);
  for (const TetBlock& b : m.blocks)
    for (const auto& t : b.nodes)
      for (const index_t i : t)
        ++count[i + 1];
  for (const PressurisedVolume& v : m.volumes)
    for (const auto& f : v.faces)
      for (const index_t i : f)
        ++count[v.nodes[i] + 1];
  for (const MembraneSet& ms : m.membranes)
    for (const auto& f : ms.tris)
      for (const index_t i : f)
        ++count[ms.nodes[i] + 1];
  std::partial_sum(count.begin(), count.end(), count.begin());
  m.node_corner_offsets = count;
  m.node_corners.assign(static_cast<size_t>(count[n]), 0);
  std::vector<index_t> fill(count.begin(), count.end() - 1);
  // Corners visited in ascending global corner order, so each node's list is ascending.
  for (const TetBlock& b : m.blocks)
    for (index_t e = 0; e < b.size(); ++e)
      for (int k = 0; k < 4; ++k)
        m.node_corners[fill[b.nodes[e][k]]++] = b.first_corner + 4 * e + k;
  // Then the surface effects' corners, whose indices follow the tetrahedra's in this order.
  for (const PressurisedVolume& v : m.volumes)
    for (size_t f = 0; f < v.faces.size(); ++f)
      for (int k = 0; k < 3; ++k)
        m.node_corners[fill[v.nodes[v.faces[f][k]]]++] =
            v.first_corner + 3 * static_cast<index_t>(f) + k;
  for (const MembraneSet& ms : m.membranes)
    for (size_t f = 0; f < ms.tris.size(); ++f)
      for (int k = 0; k < 3; ++k)
        m.node_corners[fill[ms.nodes[ms.tris[f][k]]]++] =
            ms.first_corner + 3 * static_cast<index_t>(f) + k;
}

namespace {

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

// Scales the density of every element whose stable step is below the target so that
// safety * dt = target; adds the mass to the nodes and the part's summary. Returns the block's
// smallest step after scaling (with the safety factor).
real scale_block_masses(const RunCase& run, const Material& mat, TetBlock& b, Model& m,
                        std::vector<real>& added_node_mass) {
  const real safety = run.dt_safety;
  const real c0 = law_wave_speed(mat);
  real smallest = std::numeric_limits<real>::infinity();
  for (index_t e = 0; e < b.size(); ++e) {
    const auto& t = b.nodes[e];
    const real dt_e =
        reference_element_dt({m.x0[t[0]], m.x0[t[1]], m.x0[t[2]], m.x0[t[3]]}, b.volume0[e], c0);
    real dt_scaled = dt_e;
    if (run.mass_scaling_dt > 0 && safety * dt_e < run.mass_scaling_dt) {
      // dt grows with sqrt(density): scale the density so that safety * dt_e = target.
      const real scale = std::pow(run.mass_scaling_dt / (safety * dt_e), 2);
      b.density_scale[e] = scale;
      const real added = (scale - 1) * mat.density * b.volume0[e];
      m.summary.parts[b.part].added_mass += added;
      for (const index_t n : t) {
        m.mass[n] += 0.25 * added;
        added_node_mass[n] += 0.25 * added;
      }
      dt_scaled = dt_e * std::sqrt(scale);
    }
    smallest = std::min(smallest, safety * dt_scaled);
    PartSummary& ps = m.summary.parts[b.part];
    ps.stable_dt = e == 0 ? safety * dt_e : std::min(ps.stable_dt, safety * dt_e);
  }
  return smallest;
}

} // namespace

ReferenceGeometry compute_reference_geometry(const Case& c, Assembly& a, Model& m) {
  ReferenceGeometry ref;
  ref.grads.resize(c.parts.size());
  ref.volumes.resize(c.parts.size());
  m.mass.assign(m.x0.size(), 0);
  a.part_nodes.resize(c.parts.size());
  m.summary.parts.resize(c.parts.size());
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
      ref.grads[p].push_back(tet4::shape_gradients(X));
      ref.volumes[p].push_back(v);
      const real q = tet4::radius_ratio(X[0], X[1], X[2], X[3]);
      const real h = tet4::min_altitude(X, v);
      const bool first = ref.volumes[p].size() == 1;
      ps.quality_min = first ? q : std::min(ps.quality_min, q);
      ps.min_length = first ? h : std::min(ps.min_length, h);
      ps.quality_mean += q;
      ps.volume += v;
      for (const index_t n : t)
        m.mass[n] += 0.25 * mat.density * v;
      a.part_nodes[p].insert(a.part_nodes[p].end(), t.begin(), t.end());
    }
    ps.elements = static_cast<long>(a.part_tets[p].size());
    if (ps.elements > 0) ps.quality_mean /= real(ps.elements);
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
    ps.nodes = static_cast<long>(pn.size());
    m.summary.mass += ps.mass;
    m.summary.box_min = p == 0 ? box.min : Vec3(m.summary.box_min.cwiseMin(box.min));
    m.summary.box_max = p == 0 ? box.max : Vec3(m.summary.box_max.cwiseMax(box.max));
    ps.surface_volume = a.surfaces[p].surface_volume;
    ps.meshed_volume = a.surfaces[p].meshed_volume;
  }
  return ref;
}

void build_blocks(const Case& c, const Assembly& a, ReferenceGeometry& ref, Model& m) {
  const size_t node_count = m.x0.size();
  index_t corner = 0;
  m.topology.reference_positions = m.x0;
  for (const PartCase& pc : c.parts)
    m.topology.part_names.push_back(pc.name);
  std::vector<real> added_node_mass(c.run.mass_scaling_dt > 0 ? node_count : 0, 0);
  real initial_dt = std::numeric_limits<real>::infinity();
  for (size_t p = 0; p < c.parts.size(); ++p) {
    const Material& mat = m.materials[m.parts[p].material];
    if (mat.law_name == "rigid") continue;
    TetBlock b;
    b.part = static_cast<int>(p);
    b.material = m.parts[p].material;
    b.formulation = m.parts[p].formulation;
    b.nodes = a.part_tets[p];
    b.grad_N0 = std::move(ref.grads[p]);
    b.volume0 = std::move(ref.volumes[p]);
    if (c.run.mass_scaling_dt > 0) b.density_scale.assign(b.nodes.size(), 1);
    b.first_corner = corner;
    corner += 4 * b.size();
    initial_dt = std::min(initial_dt, scale_block_masses(c.run, mat, b, m, added_node_mass));
    build_local_numbering(b, node_count);
    m.block_tet_offset.push_back(static_cast<index_t>(m.topology.tets.size()));
    for (const auto& t : b.nodes) {
      m.topology.tets.push_back(t);
      m.topology.tet_part.push_back(static_cast<int>(p));
    }
    m.blocks.push_back(std::move(b));
  }
  m.corner_count = corner;
  if (!added_node_mass.empty()) {
    m.physical_mass_fraction.assign(node_count, 1);
    for (size_t n = 0; n < node_count; ++n)
      if (m.mass[n] > 0) m.physical_mass_fraction[n] = 1 - added_node_mass[n] / m.mass[n];
  }
  m.summary.initial_dt = std::isfinite(initial_dt) ? initial_dt : 0;
}

} // namespace blunt
