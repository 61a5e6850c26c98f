#include "app/figures/render_command.hpp"

#include "app/figures/render_setup.hpp"
#include "app/figures/report_html.hpp"
#include "app/figures/run_figures.hpp"
#include "app/output/exit_codes.hpp"
#include "render/montage.hpp"
#include "render/png_file.hpp"

#include <cstdio>
#include <filesystem>
#include <tuple>

namespace blunt {
namespace {

namespace fs = std::filesystem;

std::string default_name(const RenderOptions& o, const RenderSetup& s, double time) {
  std::string name = o.field + "_" + o.camera;
  if (o.section) name += "_section";
  if (o.animation) return name + ".mp4";
  if (s.montage_frames.size() > 1) return name + "_montage.png";
  char t[32];
  std::snprintf(t, sizeof t, "_%.3fms", time * 1e3);
  return name + t + ".png";
}

} // namespace

std::string render_to_file(const ResultDir& result, const RenderOptions& options) {
  const RenderSetup setup = prepare_render(result, options); // every check before drawing
  const VtuFrame& main = setup.frames.at(setup.main_frame);
  const FieldInfo& field = field_info(setup.request.field);
  const fs::path path = options.output.empty()
                            ? result.dir / "figures" / default_name(options, setup, main.frame.time)
                            : fs::path(options.output);
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path());
  const std::string& case_name = result.case_name;
  if (options.animation) {
    write_animation(
        path.string(), main.topology, result.frames.size(),
        [&](std::size_t i) { return result.read_frame(i).frame; }, setup.request, setup.scale,
        setup.width, setup.height, options.fps,
        [&](const Frame& f) {
          return map_title(case_name, main.topology, f, field,
                           field_peak(main.topology, f, field, setup.request.styles));
        });
  } else if (setup.montage_frames.size() > 1) {
    std::vector<const Frame*> frames;
    for (std::size_t i : setup.montage_frames)
      frames.push_back(&setup.frames.at(i).frame);
    write_png(path.string(),
              montage_figure(main.topology, frames, setup.request, setup.scale, setup.width,
                             setup.height, case_name + " | " + field.label + " over time"));
  } else {
    const std::string title =
        map_title(case_name, main.topology, main.frame, field,
                  field_peak(main.topology, main.frame, field, setup.request.styles));
    write_png(path.string(), strain_map_figure(main.topology, main.frame, setup.request,
                                               setup.scale, setup.width, setup.height, title));
  }
  return path.string();
}

int render_command(const RenderOptions& options, std::ostream& out, std::ostream& err) {
  return with_exit_codes<RenderInputError>(err, [&]() -> int {
    const ResultDir result = open_result_dir(options.result_dir);
    if (options.figures) {
      const std::pair<int, int> size = parse_image_size(options.size);
      FigureSettings settings;
      if (options.size != RenderOptions{}.size) std::tie(settings.width, settings.height) = size;
      const RunFigures figures = write_run_figures(result, settings);
      write_report_html(result, figures);
      for (const FigureEntry& f : figures.figures)
        out << (result.dir / f.file).string() << '\n';
      for (const std::string& n : figures.notes)
        err << "note: " << n << '\n';
      out << (result.dir / "report.html").string() << '\n';
      return exit_code::ok;
    }
    out << render_to_file(result, options) << '\n';
    return exit_code::ok;
  });
}

} // namespace blunt
