// Paints and meshes the torso at one resolution preset and prints the voxels and tetrahedra per
// label with the wall time of each stage (docs/torso.md, "Mesh presets").
// Sample run: build/bench/torso/blunt_torso_mesh_timing ../shared/data/anatomy coarse
#include "model/anatomy/image_mesher.hpp"
#include "model/anatomy/torso_image.hpp"
#include "model/anatomy/torso_labels.hpp"
#include "model/anatomy/torso_resolution.hpp"
#include "model/elements/tet_quality.hpp"

#include <chrono>
#include <cstdio>
#include <map>

int main(int argc, char** argv) {
  using namespace blunt;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DATA_DIR coarse|default|paper\n", argv[0]);
    return 2;
  }
  const auto res = torso_resolution(argv[2]);
  if (!res) return 2;
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const TorsoImage ti = paint_torso(argv[1], TorsoGeometry{}, res->voxel);
  const auto t1 = clock::now();
  std::map<int, long> voxels;
  for (Label l : ti.image.labels)
    ++voxels[l];
  std::printf("image %d x %d x %d, voxel %.2f mm, painted in %.1f s\n", ti.image.dims[0],
              ti.image.dims[1], ti.image.dims[2], res->voxel * 1e3,
              std::chrono::duration<double>(t1 - t0).count());
  for (const auto& b : ti.bridges)
    std::printf("bridge rib %d: (%.1f %.1f %.1f) -> (%.1f %.1f %.1f) r %.1f mm\n", b.rib,
                b.from.x() * 1e3, b.from.y() * 1e3, b.from.z() * 1e3, b.to.x() * 1e3,
                b.to.y() * 1e3, b.to.z() * 1e3, b.radius * 1e3);
  const LabeledTets mesh = mesh_label_image(ti.image, res->sizes);
  const auto t2 = clock::now();
  std::map<int, long> tets;
  std::map<int, double> qmin, qsum;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const Label l = mesh.labels[t];
    const auto& n = mesh.tets[t];
    const double q =
        tet4::radius_ratio(mesh.nodes[n[0]], mesh.nodes[n[1]], mesh.nodes[n[2]], mesh.nodes[n[3]]);
    qmin[l] = tets[l] ? std::min(qmin[l], q) : q;
    qsum[l] += q;
    ++tets[l];
  }
  std::printf("meshed in %.1f s: %zu nodes, %zu tets\n",
              std::chrono::duration<double>(t2 - t1).count(), mesh.nodes.size(), mesh.tets.size());
  const real v = std::pow(res->voxel, 3);
  for (const auto& [l, n] : voxels)
    std::printf("  %-18s %9ld voxels %8.1f cm3 %7ld tets  quality min %.3f mean %.3f\n",
                torso_label::name(Label(l)).c_str(), n, n * v * 1e6, tets[l], qmin[l],
                tets[l] ? qsum[l] / tets[l] : 0.0);
  return 0;
}
