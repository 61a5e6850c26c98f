// Gmsh's recipe for a discrete (STL-like) surface, as in its tutorial t13: add the triangles as
// a discrete surface, classify them into patches at a feature angle, create a parametrization
// of each patch, bound a volume by the patches, then mesh in 3D.
#include "model/mesh/volume_mesher.hpp"

#include "model/core/error.hpp"
#include "model/io/gmsh_session.hpp"
#include "model/mesh/surface_check.hpp"

#include <algorithm>
#include <cmath>
#include <gmsh.h>
#include <numbers>
#include <sstream>
#include <unordered_map>

namespace blunt {
namespace {

constexpr int kTri3 = 2; // Gmsh element type of the 3-node triangle
constexpr int kTet4 = 4; // and of the 4-node tetrahedron
// Neighbouring triangles meeting at more than this angle start a new patch (a sharp ridge is
// kept as a curve); 40 degrees keeps a smooth organ in few patches and a cube's faces apart.
constexpr double kFeatureAngle = 40 * std::numbers::pi / 180;
// Mesh.Algorithm3D values (Gmsh 4.8: 1 Delaunay, 3 initial mesh only, 4 Frontal, 7 MMG3D,
// 9 R-tree, 10 HXT).
constexpr int kDelaunay3D = 1;
constexpr int kHxt3D = 10;
// As in read_msh: a tetrahedron below this fraction of (longest edge)^3 is flat to rounding.
constexpr real kDegenerateRelativeVolume = 1e-12;
// The tetrahedra must fill the surface's volume to this fraction; more error means the element
// size is too coarse for the surface's features or Gmsh meshed something else.
constexpr real kVolumeTolerance = 0.1;
constexpr const char* kFix = "try a larger element size or repair the surface (MeshLab/Blender: "
                             "remove self-intersections, remesh long thin triangles)";

[[noreturn]] void fail(const std::string& source, const std::string& what,
                       const std::string& fix = kFix) {
  throw InputError({source, 0, ""}, what, fix);
}

// Vertices that some triangle uses, as Gmsh node tags 1, 2, ... in vertex order.
std::vector<std::size_t> node_tags(const TriangleSurface& s) {
  std::vector<std::size_t> tag(s.vertices.size(), 0);
  for (const auto& t : s.triangles)
    for (index_t v : t)
      tag[v] = 1;
  std::size_t next = 0;
  for (auto& t : tag)
    if (t) t = ++next;
  return tag;
}

void add_surface(const TriangleSurface& s) {
  const std::vector<std::size_t> tag = node_tags(s);
  std::vector<std::size_t> nodes;
  std::vector<double> coords;
  for (std::size_t v = 0; v < s.vertices.size(); ++v) {
    if (!tag[v]) continue;
    nodes.push_back(tag[v]);
    coords.insert(coords.end(), {s.vertices[v].x(), s.vertices[v].y(), s.vertices[v].z()});
  }
  std::vector<std::size_t> triangle_nodes;
  triangle_nodes.reserve(3 * s.triangles.size());
  for (const auto& t : s.triangles)
    for (index_t v : t)
      triangle_nodes.push_back(tag[v]);
  const int surface = gmsh::model::addDiscreteEntity(2);
  gmsh::model::mesh::addNodes(2, surface, nodes, coords);
  gmsh::model::mesh::addElementsByType(surface, kTri3, {}, triangle_nodes);
}

void build_volume(real element_size, TetAlgorithm algorithm) {
  gmsh::model::mesh::classifySurfaces(kFeatureAngle, /*boundary=*/true,
                                      /*forReparametrization=*/true,
                                      /*curveAngle=*/std::numbers::pi);
  gmsh::model::mesh::createGeometry();
  gmsh::vectorpair patches;
  gmsh::model::getEntities(patches, 2);
  std::vector<int> patch_tags;
  for (const auto& [dim, tag] : patches)
    patch_tags.push_back(tag);
  const int loop = gmsh::model::geo::addSurfaceLoop(patch_tags);
  gmsh::model::geo::addVolume({loop});
  gmsh::model::geo::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMin", element_size);
  gmsh::option::setNumber("Mesh.MeshSizeMax", element_size);
  gmsh::option::setNumber("Mesh.Algorithm3D",
                          algorithm == TetAlgorithm::Hxt ? kHxt3D : kDelaunay3D);
  gmsh::option::setNumber("General.NumThreads", 1); // HXT would otherwise use every core
}

struct TetTable {
  std::vector<std::size_t> tags, nodes; // Gmsh element tags; 4 Gmsh node tags per element
};

TetMesh extract_tets(const std::string& source) {
  TetTable t;
  gmsh::model::mesh::getElementsByType(kTet4, t.tags, t.nodes);
  if (t.tags.empty()) fail(source, "Gmsh made no tetrahedra from the surface");
  const std::unordered_map<std::size_t, index_t> id = dense_node_ids(t.nodes);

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
  mesh.tets.resize(t.tags.size());
  for (std::size_t e = 0; e < t.tags.size(); ++e)
    for (int k = 0; k < 4; ++k)
      mesh.tets[e][k] = id.at(t.nodes[4 * e + k]);
  return mesh;
}

// Makes every tetrahedron positive (Gmsh's own orientation convention is not relied upon) and
// returns the total volume; a flat one is an error.
real orient_tets(const std::string& source, TetMesh& mesh) {
  real total = 0;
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
    total += volume;
  }
  if (flat > 0)
    fail(source, "Gmsh made " + std::to_string(flat) + " flat tetrahedra (zero volume)");
  return total;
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

TetMesh run_gmsh(const TriangleSurface& surface, real element_size, TetAlgorithm algorithm,
                 const std::string& source) {
  GmshSession session; // serializes with every other Gmsh user in blunt
  try {
    gmsh::model::add("blunt_surface");
    add_surface(surface);
    build_volume(element_size, algorithm);
    gmsh::model::mesh::generate(3);
    return extract_tets(source);
  } catch (const std::string& gmsh_error) {
    fail(source, "Gmsh cannot mesh the surface: " + gmsh_error_text(gmsh_error));
  }
}

struct Solid {
  real volume = 0;
  Vec3 centroid = Vec3::Zero();
};

// Volume and centroid of the solid a closed, consistently oriented surface encloses (negative
// volume when its normals point inward), from tetrahedra on a point near the surface.
Solid enclosed_solid(const TriangleSurface& s) {
  Vec3 origin = Vec3::Zero();
  for (const Vec3& v : s.vertices)
    origin += v;
  origin /= static_cast<real>(std::max<std::size_t>(s.vertices.size(), 1));
  Solid solid;
  Vec3 moment = Vec3::Zero();
  for (const auto& t : s.triangles) {
    const Vec3 a = s.vertices[t[0]] - origin, b = s.vertices[t[1]] - origin,
               c = s.vertices[t[2]] - origin;
    const real v = a.dot(b.cross(c)) / 6;
    solid.volume += v;
    moment += v * (a + b + c) / 4;
  }
  solid.centroid = origin + (solid.volume != 0 ? Vec3(moment / solid.volume) : Vec3::Zero());
  return solid;
}

} // namespace

TetMesh mesh_volume(const TriangleSurface& surface, real element_size,
                    const std::string& source_name, TetAlgorithm algorithm) {
  if (!(std::isfinite(element_size) && element_size > 0))
    fail(source_name, "element size must be a positive number, got " + std::to_string(element_size),
         "give the edge length of the tetrahedra in metres, e.g. 0.005");
  require_closed_manifold(surface, source_name);
  const SurfaceReport report = check_surface(surface);
  if (report.components != 1)
    fail(source_name,
         "the surface has " + std::to_string(report.components) +
             " separate pieces; blunt meshes one closed piece at a time",
         "split the file into one surface per part (MeshLab: Filters > Mesh Layer > Split in "
         "Connected Components) and import each part");
  TriangleSurface outward = surface;
  orient_outward(outward);
  TetMesh mesh = run_gmsh(outward, element_size, algorithm, source_name);
  const real volume = orient_tets(source_name, mesh);
  const real expected = std::abs(report.signed_volume);
  if (std::abs(volume - expected) > kVolumeTolerance * expected) {
    std::ostringstream what;
    what.precision(4);
    what << "the tetrahedra fill " << volume << " m^3, but the surface encloses " << expected
         << " m^3 (element size " << element_size << " m)";
    fail(source_name, what.str(),
         "use a smaller element size than the organ's thinnest part, or repair the surface");
  }
  return mesh;
}

real scale_to_mass(TriangleSurface& surface, real density, real target_mass,
                   const std::string& source_name) {
  if (!(std::isfinite(density) && density > 0))
    fail(source_name, "density must be a positive number, got " + std::to_string(density),
         "give the density in kg/m^3, e.g. 1040 for liver");
  if (!(std::isfinite(target_mass) && target_mass > 0))
    fail(source_name, "target mass must be a positive number, got " + std::to_string(target_mass),
         "give the organ's mass in kg");
  require_closed_manifold(surface, source_name);
  const Solid solid = enclosed_solid(surface);
  const real factor = std::cbrt(target_mass / (density * std::abs(solid.volume)));
  for (Vec3& v : surface.vertices)
    v = solid.centroid + factor * (v - solid.centroid);
  return factor;
}

} // namespace blunt
