// Gmsh's recipe for a discrete (STL-like) surface, as in its tutorial t13: add the triangles as
// a discrete surface, classify them into patches at a feature angle, create a parametrization
// of each patch, bound a volume by the patches, then mesh in 3D.
#include "model/mesh/volume_mesher.hpp"

#include "model/core/error.hpp"
#include "model/io/gmsh_session.hpp"
#include "model/mesh/surface_check.hpp"
#include "model/mesh/surface_transform.hpp"

#include <algorithm>
#include <cmath>
#include <gmsh.h>
#include <numbers>
#include <sstream>

namespace blunt {
namespace {

constexpr int kTri3 = 2; // Gmsh element type of the 3-node triangle
// Neighbouring triangles meeting at more than this angle start a new patch (a sharp ridge is
// kept as a curve); 40 degrees keeps a smooth organ in few patches and a cube's faces apart.
constexpr double kFeatureAngle = 40 * std::numbers::pi / 180;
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
  set_tet_mesh_options(element_size, algorithm);
}

TetMesh run_gmsh(const TriangleSurface& surface, real element_size, TetAlgorithm algorithm,
                 const std::string& source) {
  GmshSession session; // serializes with every other Gmsh user in blunt
  try {
    gmsh::model::add("blunt_surface");
    add_surface(surface);
    build_volume(element_size, algorithm);
    generate_tet_mesh();
    return extract_tets(source);
  } catch (const std::string& gmsh_error) {
    fail(source, "Gmsh cannot mesh the surface: " + gmsh_error_text(gmsh_error));
  }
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
  const TetMesh mesh = run_gmsh(outward, element_size, algorithm, source_name);
  const real volume = mesh_volume_of(mesh);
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
  const EnclosedSolid solid = enclosed_solid(surface);
  const real factor = std::cbrt(target_mass / (density * std::abs(solid.volume)));
  for (Vec3& v : surface.vertices)
    v = solid.centroid + factor * (v - solid.centroid);
  return factor;
}

} // namespace blunt
