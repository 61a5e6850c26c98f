#include "model/build/element_budget.hpp"

#include "model/data/state.hpp"
#include "model/mesh/mesh_estimate.hpp"
#include "model/mesh/surface_transform.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace blunt {
namespace {

// Nodes per tetrahedron of a tetrahedral mesh: 1/6 for a fine block (six tetrahedra per cell,
// one node per cell), about 1/5 for Gmsh's Delaunay meshes of blunt's shapes at fine sizes
// (more on coarse ones, where the surface holds most nodes; those are small anyway).
constexpr double kNodesPerTet = 0.2;

std::string text(double value, int digits = 3) {
  std::ostringstream s;
  s.precision(digits);
  s << value;
  return s.str();
}

std::string memory_text(double bytes) {
  if (bytes >= 1e9) return text(bytes / 1e9) + " GB";
  return text(bytes / 1e6) + " MB";
}

// The key beside the geometry entry that sets the part's resolution: the element size of a shape
// or surface, the divisions of a block, the file of a mesh.
InputLocation resolution_key(const PartCase& pc) {
  const auto beside = [](InputLocation where, const std::string& key) {
    const std::size_t dot = where.key.rfind('.');
    where.key = (dot == std::string::npos ? where.key : where.key.substr(0, dot)) + "." + key;
    return where;
  };
  if (pc.shape) return beside(pc.shape->where, "element_size");
  if (pc.surface) return beside(pc.surface->where, "element_size");
  InputLocation where = pc.where;
  where.key += pc.block ? ".block.divisions" : ".mesh.file";
  return where;
}

double file_part_tets(const PartCase& pc, const FileMesh& fm) {
  if (pc.mesh->group.empty()) return static_cast<double>(fm.mesh.tets.size());
  const auto g = std::find(fm.mesh.groups.begin(), fm.mesh.groups.end(), pc.mesh->group);
  const int group = static_cast<int>(g - fm.mesh.groups.begin()); // a missing group counts 0
  return static_cast<double>(std::count(fm.mesh.tet_group.begin(), fm.mesh.tet_group.end(), group));
}

std::string how_counted(const PartCase& pc, const PartElementEstimate& e) {
  if (pc.block) return "6 per cell of its divisions";
  if (pc.mesh) return "in " + pc.mesh->file;
  const real h = pc.shape ? pc.shape->element_size : pc.surface->element_size;
  return "estimated from its volume, " + text(e.volume) + " m^3, at element size " + text(h) + " m";
}

} // namespace

double bytes_per_tet(const Material& mat) {
  using Tet = std::array<index_t, 4>;
  // Per node: x0, v0, the topology's reference position, mass, physical_mass_fraction,
  // node_rigid_body, part_nodes, node_corner_offsets and local_to_global (Model); x, v, v_full,
  // f_int, f_int_prev, reaction, f_contact, f_contact_prev, mass, node_work, two damping works,
  // nodal_J and nodal_volume0 (SolverState).
  const double node = 3.0 * sizeof(Vec3) + 2.0 * sizeof(real) + sizeof(int) +
                      3.0 * sizeof(index_t) + 8.0 * sizeof(Vec3) + 6.0 * sizeof(real);
  if (!mat.law) return sizeof(Tet) + sizeof(int) + kNodesPerTet * node; // rigid: topology only
  // Model: TetBlock nodes and local_nodes, topology tets and tet_part, grad_N0, volume0,
  // density_scale, 4 corners in node_corners and in local_node_elems.
  const double model = 3.0 * sizeof(Tet) + sizeof(int) + sizeof(tet4::ShapeGradients) +
                       2.0 * sizeof(real) + 8.0 * sizeof(index_t);
  // SolverState per element: the law's state, 4 corner forces, the Cauchy stress, J,
  // dissipated, bulk_viscous_work, bulk_q, eroded_energy, plastic_strain, current_volume, and
  // the alive and failed_now flags.
  const double law_state = std::visit(
      [](const auto& law) -> double { return sizeof(typename std::decay_t<decltype(law)>::State); },
      *mat.law);
  const double state =
      law_state + 4.0 * sizeof(Vec3) + sizeof(std::array<real, 6>) + 7.0 * sizeof(real) + 2.0;
  // Frame (one at a time, while outputs are written): the deformation gradient, the Cauchy
  // stress and six scalar fields per element; positions and velocities per node.
  const double frame = sizeof(Mat3) + sizeof(std::array<real, 6>) + 6.0 * sizeof(real) +
                       kNodesPerTet * 2.0 * sizeof(Vec3);
  // About 620 bytes for an elastic part; a 600k-tet elastic block measured 605 bytes per
  // tetrahedron of peak resident memory over a 75k-tet one (GNU time, blunt run, 1 thread).
  return model + state + frame + kNodesPerTet * node;
}

std::vector<PartElementEstimate> estimate_part_elements(const Case& c, const Model& m,
                                                        const PartInputs& inputs) {
  std::vector<PartElementEstimate> out(c.parts.size());
  for (size_t p = 0; p < c.parts.size(); ++p) {
    const PartCase& pc = c.parts[p];
    PartElementEstimate& e = out[p];
    if (pc.block) {
      e.elements = block_tets(*pc.block);
      e.exact = true;
    } else if (pc.mesh) {
      e.elements = file_part_tets(pc, inputs.files.at(pc.mesh->file));
      e.exact = true;
    } else if (pc.shape) {
      e.volume = shape_volume(*pc.shape);
      e.elements = estimated_gmsh_tets(e.volume, pc.shape->element_size);
    } else {
      e.volume = std::abs(enclosed_solid(*inputs.surfaces[p]).volume);
      e.elements = estimated_gmsh_tets(e.volume, pc.surface->element_size);
    }
    e.bytes = e.elements * bytes_per_tet(m.materials[m.parts[p].material]);
  }
  return out;
}

void check_element_budget(const Case& c, const std::vector<PartElementEstimate>& estimates) {
  double total = 0, bytes = 0;
  size_t largest = 0;
  for (size_t p = 0; p < estimates.size(); ++p) {
    total += estimates[p].elements;
    bytes += estimates[p].bytes;
    if (estimates[p].elements > estimates[largest].elements) largest = p;
  }
  const double limit = static_cast<double>(c.run.max_elements);
  if (total <= limit) return; // a NaN total is refused too
  const PartCase& pc = c.parts[largest];
  const PartElementEstimate& e = estimates[largest];
  // Tetrahedra grow as 1/h^3: this factor on the element size brings the model to the limit.
  const double coarsen = std::cbrt(total / limit);
  const std::string problem = "part '" + pc.name + "' would have " + (e.exact ? "" : "about ") +
                              text(e.elements) + " tetrahedra (" + how_counted(pc, e) +
                              "), the model " + text(total) + " in all, needing about " +
                              memory_text(bytes) + " of memory; the limit is " + text(limit, 10) +
                              " tetrahedra ([run] max_elements)";
  const std::string fix =
      (pc.block ? std::string("use fewer divisions (about ") + text(coarsen, 2) +
                      " times fewer along each axis)"
                : std::string("use an element size about ") + text(coarsen, 2) + " times larger") +
      ", or, if the machine has the memory and the time, raise max_elements in [run]";
  throw InputError(resolution_key(pc), problem, fix);
}

} // namespace blunt
