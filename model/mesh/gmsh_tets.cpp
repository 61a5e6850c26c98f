#include "model/mesh/gmsh_tets.hpp"

#include "model/core/error.hpp"
#include "model/io/gmsh_session.hpp"
#include "model/mesh/cap_slivers.hpp"

#include <algorithm>
#include <gmsh.h>
#include <string_view>
#include <unordered_map>

namespace blunt {
namespace {

constexpr int kTet4 = 4; // Gmsh element type of the 4-node tetrahedron
// Mesh.Algorithm3D values (Gmsh 4.8: 1 Delaunay, 3 initial mesh only, 4 Frontal, 7 MMG3D,
// 9 R-tree, 10 HXT).
constexpr int kDelaunay3D = 1;
constexpr int kHxt3D = 10;
// As in read_msh: a tetrahedron below this fraction of (longest edge)^3 is flat to rounding.
constexpr real kDegenerateRelativeVolume = 1e-12;

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw InputError({source, 0, ""}, what,
                   "try a larger element size or repair the geometry (MeshLab/Blender: remove "
                   "self-intersections, remesh long thin triangles)");
}

// Makes every tetrahedron positive; a flat one is an error.
void orient_tets(const std::string& source, TetMesh& mesh) {
  std::size_t flat = 0;
  for (auto& n : mesh.tets) {
    const Vec3& a = mesh.nodes[n[0]];
    const Vec3 ab = mesh.nodes[n[1]] - a, ac = mesh.nodes[n[2]] - a, ad = mesh.nodes[n[3]] - a;
    real volume = ab.cross(ac).dot(ad) / 6;
    if (volume < 0) {
      std::swap(n[1], n[2]);
      volume = -volume;
    }
    const real edge = std::max(
        {ab.norm(), ac.norm(), ad.norm(), (ac - ab).norm(), (ad - ab).norm(), (ad - ac).norm()});
    if (volume <= kDegenerateRelativeVolume * edge * edge * edge) ++flat;
  }
  if (flat > 0)
    fail(source, "Gmsh made " + std::to_string(flat) + " flat tetrahedra (zero volume)");
}

} // namespace

void set_tet_mesh_options(real element_size, TetAlgorithm algorithm) {
  gmsh::option::setNumber("Mesh.MeshSizeMin", element_size);
  gmsh::option::setNumber("Mesh.MeshSizeMax", element_size);
  gmsh::option::setNumber("Mesh.Algorithm3D",
                          algorithm == TetAlgorithm::Hxt ? kHxt3D : kDelaunay3D);
  gmsh::option::setNumber("General.NumThreads", 1); // HXT would otherwise use every core
}

void generate_tet_mesh() {
  constexpr double kThrowOnError = 2, kLogOnly = 0; // General.AbortOnError values
  gmsh::logger::start();
  gmsh::option::setNumber("General.AbortOnError", kLogOnly);
  std::vector<std::string> log;
  try {
    gmsh::model::mesh::generate(3);
  } catch (...) { // not expected with errors logged, but leave Gmsh as the session expects
    gmsh::option::setNumber("General.AbortOnError", kThrowOnError);
    gmsh::logger::stop();
    throw;
  }
  gmsh::option::setNumber("General.AbortOnError", kThrowOnError);
  gmsh::logger::get(log);
  gmsh::logger::stop();
  constexpr std::string_view kErrorPrefix = "Error: ";
  for (const std::string& line : log)
    if (line.starts_with(kErrorPrefix)) throw line.substr(kErrorPrefix.size());
}

TetMesh extract_tets(const std::string& source) {
  std::vector<std::size_t> element_tags, element_nodes;
  gmsh::model::mesh::getElementsByType(kTet4, element_tags, element_nodes);
  if (element_tags.empty()) fail(source, "Gmsh made no tetrahedra");
  const std::unordered_map<std::size_t, index_t> id = dense_node_ids(element_nodes);

  std::vector<std::size_t> tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(tags, coords, parametric, -1, -1, /*includeBoundary=*/false,
                              /*returnParametricCoord=*/false);
  TetMesh mesh;
  mesh.nodes.resize(id.size());
  std::vector<bool> seen(id.size(), false);
  for (std::size_t i = 0; i < tags.size(); ++i) {
    auto it = id.find(tags[i]);
    if (it == id.end()) continue;
    mesh.nodes[it->second] = Vec3(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]);
    seen[it->second] = true;
  }
  if (std::find(seen.begin(), seen.end(), false) != seen.end())
    fail(source, "Gmsh returned a tetrahedron whose node it does not list");
  mesh.tets.resize(element_tags.size());
  for (std::size_t e = 0; e < element_tags.size(); ++e)
    for (int k = 0; k < 4; ++k)
      mesh.tets[e][k] = id.at(element_nodes[4 * e + k]);
  orient_tets(source, mesh);
  remove_cap_slivers(mesh);
  return mesh;
}

std::string gmsh_error_text(const std::string& thrown) {
  std::string last = thrown;
  if (last.empty()) {
    try {
      gmsh::logger::getLastError(last);
    } catch (...) {
    }
  }
  return last.empty() ? std::string("no message") : last;
}

real mesh_volume_of(const TetMesh& mesh) {
  real total = 0;
  for (const auto& n : mesh.tets) {
    const Vec3& a = mesh.nodes[n[0]];
    total += (mesh.nodes[n[1]] - a).cross(mesh.nodes[n[2]] - a).dot(mesh.nodes[n[3]] - a) / 6;
  }
  return total;
}

} // namespace blunt
