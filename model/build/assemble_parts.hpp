// The meshing stages of build_model: read what the parts' geometry needs (mesh files,
// surfaces), mesh every part, and move parts (settled positions, place = { above, gap }). The
// result is an Assembly: the model's nodes and each part's tetrahedra, before any reference
// geometry is computed.
#pragma once

#include "model/build/part_geometry.hpp"
#include "model/data/case.hpp"
#include "model/data/model.hpp"
#include "model/io/msh_reader.hpp"
#include "model/io/surface_reader.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace blunt {

using PartIndex = std::map<std::string, int, std::less<>>; // part name -> index in Case::parts

struct FileMesh {
  ImportedMesh mesh;
  std::vector<index_t> global_node; // file node -> model node, -1 until a part uses it
};

// What is read before anything is meshed, so the element budget can be checked first.
struct PartInputs {
  std::map<std::string, FileMesh> files;                // .msh files by path
  std::vector<std::optional<TriangleSurface>> surfaces; // per part: loaded (surface parts only)
};

struct Assembly {
  std::vector<Vec3> nodes;
  std::vector<std::vector<std::array<index_t, 4>>> part_tets; // per part
  std::map<std::string, std::vector<index_t>, std::less<>> node_sets;
  std::vector<std::vector<index_t>> part_nodes; // ascending, per part
  std::vector<SurfaceMeshing> surfaces;         // per part; filled for surface parts
};

// Reads every mesh file and surface the parts name (each file once) and checks the shapes'
// dimensions. `m` holds the parts and materials (for the densities).
PartInputs read_part_inputs(const Case& c, const Model& m);

// Meshes every part in order (blocks, surfaces, shapes; mesh-file parts take their group's
// tetrahedra, sharing the nodes of one file), then collects the files' node sets.
Assembly mesh_parts(const Case& c, const Model& m, PartInputs& inputs);

// Moves each settled part's nodes to its settled positions.
void apply_settled_positions(const Case& c, const SettledGeometry& settled, Assembly& a);

// place = { above = ..., gap = ... }, in part order (a part may be placed above a placed one).
void place_parts(const Case& c, const PartIndex& part_index, Assembly& a);

// The ascending, distinct nodes of `tets`.
std::vector<index_t> nodes_of(const std::vector<std::array<index_t, 4>>& tets);

} // namespace blunt
