// Rendering times on the default torso (cases/default.toml, built once, its reference frame
// with a made-up strain field that varies over the body): one 1920x1080 strain-map figure of
// every part, a 10-frame montage and a 100-frame MP4 animation at 1920x1080. The renderer is
// Mesa's llvmpipe; LP_NUM_THREADS=1 keeps its rasteriser on one core, as docs/render.md reports.
//   LP_NUM_THREADS=1 BLUNT_CACHE=build/torso-cache build/bench/blunt_bench
//   --benchmark_filter=Render
#include "app/case/case_file.hpp"
#include "model/build/build_model.hpp"
#include "render/montage.hpp"
#include "render/png_file.hpp"
#include "render/strain_map.hpp"

#include <benchmark/benchmark.h>
#include <filesystem>
#include <memory>

namespace blunt {
namespace {

struct TorsoFrame {
  FrameTopology topology;
  Frame frame;
};

const TorsoFrame& torso() {
  static const std::unique_ptr<TorsoFrame> t = [] {
    auto out = std::make_unique<TorsoFrame>();
    const Case c = read_case_file(std::string(BLUNT_SOURCE_DIR) + "/cases/default.toml");
    const std::shared_ptr<const Model> model = build_model(c, nullptr);
    out->topology = model->topology;
    out->frame.positions = out->topology.reference_positions;
    auto& strain = out->frame.element_fields["max_principal_strain"];
    strain.resize(out->topology.tets.size());
    for (std::size_t e = 0; e < strain.size(); ++e) {
      const Vec3 x = out->topology.reference_positions[out->topology.tets[e][0]];
      strain[e] = 0.2 + 0.2 * std::sin(40 * x.x()) * std::cos(30 * x.z());
    }
    out->frame.element_fields["alive"].assign(out->topology.tets.size(), 1.0);
    return out;
  }();
  return *t;
}

const ColorScale kScale{0.0, 0.5, 0.3, ColormapKind::viridis};

void BM_RenderTorsoFrame1080p(benchmark::State& st) {
  const TorsoFrame& t = torso();
  for (auto _ : st) {
    const cv::Mat image =
        strain_map_figure(t.topology, t.frame, SceneRequest{}, kScale, 1920, 1080, "bench");
    benchmark::DoNotOptimize(encode_png(image));
  }
  st.counters["tets"] = double(t.topology.tets.size());
}
BENCHMARK(BM_RenderTorsoFrame1080p)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_RenderTorsoMontage10(benchmark::State& st) {
  const TorsoFrame& t = torso();
  std::vector<Frame> frames(10, t.frame);
  std::vector<const Frame*> pointers;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i].time = 1e-3 * double(i);
    pointers.push_back(&frames[i]);
  }
  for (auto _ : st) {
    const cv::Mat image =
        montage_figure(t.topology, pointers, SceneRequest{}, kScale, 1920, 1080, "bench");
    benchmark::DoNotOptimize(encode_png(image));
  }
}
BENCHMARK(BM_RenderTorsoMontage10)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_RenderTorsoAnimation100(benchmark::State& st) {
  const TorsoFrame& t = torso();
  const std::string path =
      (std::filesystem::temp_directory_path() / "blunt_bench_animation.mp4").string();
  SceneRequest request;
  request.bounds = shown_bounds(t.topology, t.frame, {});
  for (auto _ : st)
    write_animation(
        path, t.topology, 100,
        [&](std::size_t i) {
          Frame f = t.frame;
          f.time = 1e-4 * double(i);
          return f;
        },
        request, kScale, 1920, 1080, 25, [](const Frame&) { return std::string("bench"); });
  std::filesystem::remove(path);
}
BENCHMARK(BM_RenderTorsoAnimation100)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace
} // namespace blunt
