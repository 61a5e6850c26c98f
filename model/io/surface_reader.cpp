// Surface import through assimp. Each call owns its Assimp::Importer, which keeps all of its
// state: concurrent calls need no lock (unlike Gmsh).
#include "model/io/surface_reader.hpp"

#include "model/core/error.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cmath>
#include <filesystem>

namespace blunt {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what, const std::string& fix) {
  throw InputError({path, 0, ""}, what, fix);
}

void check_arguments(const std::string& path, real scale) {
  if (!(std::isfinite(scale) && scale > 0))
    fail(path, "surface scale must be a positive number, got " + std::to_string(scale),
         "give the factor that turns the file's coordinates into metres, e.g. 0.001 for a "
         "surface in millimetres");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    fail(path, "surface file not found", "check the path and the file name");
}

// Appends the triangles of every mesh below `node`, with `parent` the transform above it.
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, real scale,
             TriangleSurface& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const auto offset = static_cast<index_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.push_back(scale * Vec3(p.x, p.y, p.z));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue; // a point or a line: no area
      out.triangles.push_back({offset + static_cast<index_t>(face.mIndices[0]),
                               offset + static_cast<index_t>(face.mIndices[1]),
                               offset + static_cast<index_t>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    collect(scene, *node.mChildren[c], transform, scale, out);
}

} // namespace

TriangleSurface read_surface(const std::string& path, real scale) {
  check_arguments(path, scale);
  Assimp::Importer importer;
  // Only positions matter. Without this, JoinIdenticalVertices keeps two vertices at one
  // position apart when their normals differ, which leaves every STL edge open.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS |
                                  aiComponent_BONEWEIGHTS);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices | aiProcess_Triangulate);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
    fail(path, std::string("assimp cannot read the surface: ") + importer.GetErrorString(),
         "check that it is a surface file assimp reads (STL, OBJ, PLY, ...) with a matching "
         "extension and that it is not truncated");
  TriangleSurface surface;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), scale, surface);
  if (surface.triangles.empty())
    fail(path, "holds no triangles (only points or lines, or an empty scene)",
         "export the organ as a closed triangle surface");
  return surface;
}

} // namespace blunt
