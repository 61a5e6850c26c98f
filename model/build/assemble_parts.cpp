#include "model/build/assemble_parts.hpp"

#include "model/mesh/block_generator.hpp"

#include <algorithm>
#include <limits>

namespace blunt {
namespace {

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

FileMesh read_file_mesh(const PartCase& pc) {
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
  return fm;
}

// The index of the part's volume group in the file, or -1 for every tetrahedron of the file.
int group_of(const PartCase& pc, const FileMesh& fm) {
  if (pc.mesh->group.empty()) return -1;
  const auto g = std::find(fm.mesh.groups.begin(), fm.mesh.groups.end(), pc.mesh->group);
  if (g == fm.mesh.groups.end()) {
    std::string names;
    for (const auto& n : fm.mesh.groups)
      if (!n.empty()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(
        pc.where, "mesh file '" + pc.mesh->file + "' has no volume group '" + pc.mesh->group + "'",
        "use one of: " + names);
  }
  return static_cast<int>(g - fm.mesh.groups.begin());
}

// The part's tetrahedra of a mesh file, on model nodes shared by every part of that file (or, with
// own_nodes, on copies of its own; the file's node sets keep the shared ones).
void take_file_tets(const PartCase& pc, size_t part, FileMesh& fm, Assembly& a) {
  auto& tets = a.part_tets[part];
  const int group = group_of(pc, fm);
  // own_nodes: the part's copies of the file's nodes, apart from the other parts' (-1 unmade).
  std::vector<index_t> own(pc.mesh->own_nodes ? fm.mesh.nodes.size() : 0, -1);
  const auto global = [&](index_t file_node) {
    index_t& g = pc.mesh->own_nodes ? own[std::size_t(file_node)] : fm.global_node[file_node];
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

void mesh_part(const PartCase& pc, size_t part, real density, PartInputs& inputs, Assembly& a) {
  if (pc.block)
    append_mesh(generate_block(pc.block->origin, pc.block->size, pc.block->divisions), part, a);
  else if (pc.surface)
    append_mesh(mesh_surface_part(pc, density, *inputs.surfaces[part], a.surfaces[part]), part, a);
  else if (pc.shape)
    append_mesh(mesh_shape_part(pc), part, a);
  else
    take_file_tets(pc, part, inputs.files.at(pc.mesh->file), a);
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

real density_of(const Model& m, size_t part) {
  return m.materials[m.parts[part].material].density;
}

} // namespace

PartInputs read_part_inputs(const Case& c, const Model& m) {
  PartInputs inputs;
  inputs.surfaces.resize(c.parts.size());
  for (size_t p = 0; p < c.parts.size(); ++p) {
    const PartCase& pc = c.parts[p];
    if (pc.surface) {
      inputs.surfaces[p] = load_surface_part(pc, density_of(m, p));
    } else if (pc.shape) {
      check_shape_part(pc);
    } else if (pc.mesh) {
      if (!inputs.files.contains(pc.mesh->file))
        inputs.files.emplace(pc.mesh->file, read_file_mesh(pc));
    } else if (!pc.block) {
      throw InputError(pc.where, "part '" + pc.name + "' has no geometry",
                       "give it one of block, mesh, surface or shape = { ... }");
    }
  }
  return inputs;
}

Assembly mesh_parts(const Case& c, const Model& m, PartInputs& inputs) {
  Assembly a;
  a.part_tets.resize(c.parts.size());
  a.surfaces.resize(c.parts.size());
  for (size_t p = 0; p < c.parts.size(); ++p)
    mesh_part(c.parts[p], p, density_of(m, p), inputs, a);
  collect_node_sets(inputs.files, a);
  return a;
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

namespace {

// Moves part p onto part `below` (already where it will stay).
void place_part(const Case& c, size_t p, int below, Assembly& a) {
  const PlacementCase& pl = *c.parts[p].place;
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
                       "part '" + c.parts[p].name + "' shares nodes with part '" + c.parts[q].name +
                           "' and cannot be moved on its own",
                       "place only parts meshed on their own (block, surface or shape)");
  }
  real bottom = std::numeric_limits<real>::infinity();
  for (const index_t n : nodes)
    bottom = std::min(bottom, a.nodes[n].z());
  const real dz = top + pl.gap - bottom;
  for (const index_t n : nodes)
    a.nodes[n].z() += dz;
}

} // namespace

// In the order the placements depend on each other: a part goes on top of another only once
// that one is where it stays, whichever comes first in the file; in file order otherwise.
void place_parts(const Case& c, const PartIndex& part_index, Assembly& a) {
  std::vector<char> settled(c.parts.size());
  for (size_t p = 0; p < c.parts.size(); ++p) {
    settled[p] = !c.parts[p].place;
    if (c.parts[p].place && part_index.at(c.parts[p].place->above) == static_cast<int>(p))
      throw InputError(c.parts[p].place->where,
                       "part '" + c.parts[p].name + "' cannot be placed above itself",
                       "name another part");
  }
  for (bool moved = true; moved;) {
    moved = false;
    for (size_t p = 0; p < c.parts.size(); ++p) {
      if (settled[p]) continue;
      const int below = part_index.at(c.parts[p].place->above);
      if (!settled[static_cast<size_t>(below)]) continue;
      place_part(c, p, below, a);
      settled[p] = 1;
      moved = true;
    }
  }
  for (size_t p = 0; p < c.parts.size(); ++p)
    if (!settled[p])
      throw InputError(c.parts[p].place->where,
                       "part '" + c.parts[p].name + "' is placed above '" +
                           c.parts[p].place->above +
                           "', and the placements under it come back to it: a ring of parts "
                           "each above the next",
                       "end the chain of placements on a part that is not placed");
}

} // namespace blunt
