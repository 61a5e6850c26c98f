// Not a Google Benchmark: the frames of a finished run written again by the compressed writer
// (the default: zlib, compact types, with and without the stress tensor) beside blunt's earlier
// writer (base64, Float64), in one run, with the bytes, the write time and what reading back
// gives (displacement exact, the Float32 fields to their precision):
//   build/bench/blunt_frame_sizes out/default [every]
// `every` (default 1) takes every n-th frame.
#include "model/io/vtu_reader.hpp"
#include "model/io/vtu_writer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace blunt;

namespace {

struct Variant {
  const char* name;
  VtuOptions options;
  double bytes = 0, seconds = 0;
  double displacement_error = 0, field_error = 0; // largest |read back - written|, relative
};

double largest_relative_difference(const std::vector<real>& a, const std::vector<real>& b) {
  double scale = 0, diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::abs(a[i]));
    diff = std::max(diff, std::abs(a[i] - b[i]));
  }
  return scale > 0 ? diff / scale : diff;
}

void compare(const VtuFrame& written, const VtuFrame& read, Variant& v) {
  for (std::size_t i = 0; i < written.frame.positions.size(); ++i) {
    const Vec3 u0 = written.frame.positions[i] - written.topology.reference_positions[i];
    const Vec3 u1 = read.frame.positions[i] - read.topology.reference_positions[i];
    v.displacement_error = std::max(v.displacement_error, (u0 - u1).norm());
  }
  for (const auto& [name, values] : written.frame.element_fields)
    v.field_error = std::max(
        v.field_error, largest_relative_difference(values, read.frame.element_fields.at(name)));
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s RESULT_DIR [every]\n", argv[0]);
    return 2;
  }
  const fs::path dir = argv[1];
  const int every = argc > 2 ? std::max(1, std::atoi(argv[2])) : 1;
  std::vector<PvdEntry> frames;
  try {
    frames = read_pvd((dir / "frames" / "frames.pvd").string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  Variant variants[] = {
      {"base64, Float64 (earlier writer)", {VtuEncoding::base64, true}},
      {"zlib, compact types, with stress tensor", {VtuEncoding::zlib, true}},
      {"zlib, compact types, no stress tensor (default)", {VtuEncoding::zlib, false}},
  };
  const fs::path scratch =
      fs::temp_directory_path() / ("blunt_frame_sizes_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  int used = 0;
  long elements = 0;
  for (std::size_t k = 0; k < frames.size(); k += every) {
    const VtuFrame f = read_vtu((dir / "frames" / frames[k].file).string());
    elements = static_cast<long>(f.topology.tets.size());
    for (Variant& v : variants) {
      const fs::path file = scratch / "frame.vtu";
      const auto start = std::chrono::steady_clock::now();
      write_vtu(file.string(), f.topology, f.frame, v.options);
      v.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      v.bytes += static_cast<double>(fs::file_size(file));
      compare(f, read_vtu(file.string()), v);
    }
    ++used;
  }
  fs::remove_all(scratch);
  std::printf("%d of %zu frames of %s (%ld tetrahedra)\n", used, frames.size(), dir.c_str(),
              elements);
  std::printf("| writer | MB per frame | of the earlier size | write ms per frame | displacement "
              "read back, largest error (m) | fields read back, largest relative error |\n"
              "|---|---:|---:|---:|---:|---:|\n");
  for (const Variant& v : variants)
    std::printf("| %s | %.2f | %.3f | %.1f | %.2g | %.2g |\n", v.name, v.bytes / used / 1e6,
                v.bytes / variants[0].bytes, 1e3 * v.seconds / used, v.displacement_error,
                v.field_error);
  return 0;
}
