// Gmsh .msh import through the Gmsh C++ API (any format Gmsh reads: MSH 1, 2.2, 4.1; ASCII or
// binary). Only linear tetrahedra become elements; lower-dimensional physical groups become node
// sets, so a case file can name "the bottom face" without blunt knowing anything about surfaces.
// A physical group without a name is called after its dimension and tag: "volume_3",
// "surface_12", "curve_4", "point_1" (MSH 1 and many MSH 2 files name none).
#include "model/io/msh_reader.hpp"

#include "model/core/error.hpp"
#include "model/io/gmsh_session.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gmsh.h>
#include <sstream>
#include <unordered_map>

namespace blunt {
namespace {

constexpr int kTet4 = 4; // Gmsh element type of the 4-node tetrahedron
// A tetrahedron whose volume is below this fraction of (longest edge)^3 is flat to rounding
// error (a regular tetrahedron has 0.118); the solver would divide by its volume.
constexpr real kDegenerateRelativeVolume = 1e-12;
const char* const kKey = "mesh.file";

[[noreturn]] void fail(const std::string& path, const std::string& what, const std::string& fix) {
  throw InputError({path, 0, kKey}, what, fix);
}

void check_arguments(const std::string& path, real scale) {
  if (!(std::isfinite(scale) && scale > 0))
    throw InputError({path, 0, "mesh.scale"},
                     "mesh scale must be a positive number, got " + std::to_string(scale),
                     "give the factor that turns the file's coordinates into metres, e.g. 0.001 "
                     "for a mesh in millimetres");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) // Gmsh 4.8 silently ignores a missing file
    fail(path, "mesh file not found", "check the path and the file name");
}

// Gmsh 4.8 reports errors by throwing std::string (not std::exception): initialize sets
// General.AbortOnError = 2, and General.Terminal = 0 only stops it printing them too.
void open_file(const std::string& path) {
  try {
    gmsh::open(path);
  } catch (const std::string& gmsh_error) {
    fail(path, "Gmsh cannot read the file: " + gmsh_error,
         "check that it is a Gmsh mesh file (.msh, format 2.2 or 4.1) and not truncated");
  }
}

// Any 3D element other than a linear tetrahedron would be silently lost, so refuse it.
void check_volume_element_types(const std::string& path) {
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, 3);
  for (int type : types) {
    if (type == kTet4) continue;
    std::string name;
    int dim = 0, order = 0, num_nodes = 0, num_primary = 0;
    std::vector<double> local_coords;
    gmsh::model::mesh::getElementProperties(type, name, dim, order, num_nodes, local_coords,
                                            num_primary);
    if (name.starts_with("Tetrahedron"))
      fail(path,
           "holds order-" + std::to_string(order) + " tetrahedra (" + name +
               "); only linear 4-node tetrahedra are supported",
           "re-mesh with first-order elements (Gmsh: Mesh.ElementOrder = 1, or gmsh -3 -order 1)");
    fail(path, "holds " + name + " elements; only linear 4-node tetrahedra are supported",
         "re-mesh the volume with tetrahedra only");
  }
}

struct TetTable {
  std::vector<std::size_t> tags;  // Gmsh element tags
  std::vector<std::size_t> nodes; // 4 Gmsh node tags per element
};

TetTable read_tets(const std::string& path) {
  TetTable t;
  gmsh::model::mesh::getElementsByType(kTet4, t.tags, t.nodes);
  if (t.tags.empty())
    fail(path, "holds no tetrahedra (a surface mesh or an empty file?)",
         "mesh the volume (gmsh -3) and save the 3D elements; blunt needs a tetrahedral mesh");
  return t;
}

std::vector<Vec3> node_positions(const std::string& path,
                                 const std::unordered_map<std::size_t, index_t>& id, real scale) {
  std::vector<std::size_t> tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(tags, coords, parametric, -1, -1, false, false);
  std::vector<Vec3> nodes(id.size());
  std::vector<bool> seen(id.size(), false);
  for (std::size_t i = 0; i < tags.size(); ++i) {
    auto it = id.find(tags[i]);
    if (it == id.end()) continue;
    nodes[it->second] = scale * Vec3(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]);
    seen[it->second] = true;
  }
  if (std::find(seen.begin(), seen.end(), false) != seen.end())
    fail(path, "a tetrahedron refers to a node that is not in the file",
         "re-export the mesh from Gmsh");
  return nodes;
}

std::string group_name(int dim, int tag) {
  std::string name;
  gmsh::model::getPhysicalName(dim, tag, name);
  if (!name.empty()) return name;
  static constexpr const char* kDimWord[] = {"point", "curve", "surface", "volume"};
  return std::string(kDimWord[dim]) + "_" + std::to_string(tag); // unnamed physical group
}

// Part of each tet from the 3D physical groups, in ascending physical tag order; a tet in two
// groups stays in the first. Tets in no group form the group "" (listed last).
void assign_groups(const TetTable& t, ImportedMesh& mesh) {
  std::unordered_map<std::size_t, std::size_t> tet_of_tag;
  tet_of_tag.reserve(t.tags.size());
  for (std::size_t i = 0; i < t.tags.size(); ++i)
    tet_of_tag.emplace(t.tags[i], i);
  mesh.tet_group.assign(t.tags.size(), -1);

  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 3);
  std::sort(groups.begin(), groups.end());
  for (const auto& [dim, tag] : groups) {
    const std::string name = group_name(dim, tag);
    auto found = std::find(mesh.groups.begin(), mesh.groups.end(), name);
    const int group = static_cast<int>(found - mesh.groups.begin());
    if (found == mesh.groups.end()) mesh.groups.push_back(name);
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (int entity : entities) {
      std::vector<std::size_t> element_tags, element_nodes;
      gmsh::model::mesh::getElementsByType(kTet4, element_tags, element_nodes, entity);
      for (std::size_t element : element_tags) {
        int& slot = mesh.tet_group[tet_of_tag.at(element)];
        if (slot < 0) slot = group;
      }
    }
  }
  if (std::find(mesh.tet_group.begin(), mesh.tet_group.end(), -1) == mesh.tet_group.end()) return;
  const int ungrouped = static_cast<int>(mesh.groups.size());
  mesh.groups.push_back("");
  for (int& g : mesh.tet_group)
    if (g < 0) g = ungrouped;
}

// Node sets from physical points, curves and surfaces; nodes on no tetrahedron are left out.
void read_node_sets(const std::unordered_map<std::size_t, index_t>& id, ImportedMesh& mesh) {
  for (int dim = 0; dim <= 2; ++dim) {
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, dim);
    for (const auto& [d, tag] : groups) {
      std::vector<std::size_t> tags;
      std::vector<double> coords;
      gmsh::model::mesh::getNodesForPhysicalGroup(d, tag, tags, coords);
      std::vector<index_t>& set = mesh.node_sets[group_name(d, tag)];
      for (std::size_t node : tags)
        if (auto it = id.find(node); it != id.end()) set.push_back(it->second);
      std::sort(set.begin(), set.end());
      set.erase(std::unique(set.begin(), set.end()), set.end());
    }
  }
}

void check_volumes(const std::string& path, const TetTable& t, const ImportedMesh& mesh) {
  std::size_t bad = 0, first_bad = 0;
  real first_volume = 0;
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    const auto& n = mesh.tets[e];
    const Vec3& a = mesh.nodes[n[0]];
    const Vec3 ab = mesh.nodes[n[1]] - a, ac = mesh.nodes[n[2]] - a, ad = mesh.nodes[n[3]] - a;
    const real volume = ab.cross(ac).dot(ad) / 6;
    const real edge = std::max(
        {ab.norm(), ac.norm(), ad.norm(), (ac - ab).norm(), (ad - ab).norm(), (ad - ac).norm()});
    if (volume > kDegenerateRelativeVolume * edge * edge * edge) continue;
    if (bad++ == 0) {
      first_bad = e;
      first_volume = volume;
    }
  }
  if (bad == 0) return;
  std::ostringstream what;
  what.precision(6);
  what << "tetrahedron " << t.tags[first_bad] << " (nodes";
  for (int k = 0; k < 4; ++k)
    what << ' ' << t.nodes[4 * first_bad + k];
  what << ") is " << (first_volume < 0 ? "inverted" : "degenerate") << ": signed volume "
       << first_volume << " m^3, must be > 0";
  if (bad > 1) what << " (" << bad << " tetrahedra in all are inverted or degenerate)";
  fail(path, what.str(), "re-orient the element (swap two nodes) or re-mesh");
}

ImportedMesh read_open_model(const std::string& path, real scale) {
  check_volume_element_types(path);
  const TetTable t = read_tets(path);
  const auto id = dense_node_ids(t.nodes);
  ImportedMesh mesh;
  mesh.nodes = node_positions(path, id, scale);
  mesh.tets.resize(t.tags.size());
  for (std::size_t e = 0; e < t.tags.size(); ++e)
    for (int k = 0; k < 4; ++k)
      mesh.tets[e][k] = id.at(t.nodes[4 * e + k]);
  assign_groups(t, mesh);
  read_node_sets(id, mesh);
  check_volumes(path, t, mesh);
  return mesh;
}

} // namespace

ImportedMesh read_msh(const std::string& path, real scale) {
  check_arguments(path, scale);
  try {
    GmshSession session; // serializes with every other Gmsh user in blunt
    open_file(path);
    return read_open_model(path, scale);
  } catch (const std::string& gmsh_error) {
    fail(path, "Gmsh failed while reading the mesh: " + gmsh_error, "re-export the mesh from Gmsh");
  }
}

} // namespace blunt
