// The command-line options of `blunt render`, declared next to nothing else so that cli.cpp
// only names the subcommand.
#include "app/figures/render_command.hpp"

#include <CLI/CLI.hpp>

namespace blunt {

void add_render_options(CLI::App& c, RenderOptions& o) {
  c.add_option("result", o.result_dir, "a folder written by `blunt run` (with frames/)")
      ->required();
  c.add_option("--time", o.time,
               "time of the frame (\"4 ms\" or seconds; default: the frame of the field's peak)");
  c.add_option("--field", o.field,
               "max_principal_strain (default), plastic_strain, pressure, von_mises, alive, "
               "displacement");
  c.add_option("--parts", o.parts, "parts shown opaque, '*' wildcards (default: every part)")
      ->delimiter(',');
  c.add_option("--translucent", o.translucent, "parts shown translucent, '*' wildcards")
      ->delimiter(',');
  c.add_option("--alpha", o.alpha, "opacity of translucent parts (default 0.3)");
  c.add_option("--camera", o.camera,
               "anterior (default), posterior, right_lateral, left_lateral, superior, "
               "along_punch, free");
  c.add_option("--azimuth", o.azimuth_deg, "free camera: degrees about +z, 0 anterior, 90 left");
  c.add_option("--elevation", o.elevation_deg, "free camera: degrees above the horizontal");
  c.add_option("--distance", o.distance, "eye to target (\"0.8 m\"; default: fit the parts)");
  c.add_option("--size", o.size, "image WIDTHxHEIGHT in pixels (default 1600x1000, max 16384)");
  c.add_option("--colormap", o.colormap, "viridis (default) or rainbow");
  c.add_option("--range", o.range, "colour scale LOW,HIGH in SI (default: from the frames)");
  c.add_option("--threshold", o.threshold,
               "value marked on the colour bar, SI (default: the run's strain threshold)");
  c.add_flag("--section", o.section,
             "cut through the peak element, normal to the impact direction");
  c.add_option("--montage", o.montage, "N evenly spaced frames on one colour scale")
      ->check(CLI::Range(1, 1000));
  c.add_option("--times", o.times, "montage of these times (\"1 ms,2 ms\")")->delimiter(',');
  c.add_flag("--animation", o.animation, "MP4 of every frame (OpenCV mp4v)");
  c.add_option("--fps", o.fps, "animation frames per second (default 10)");
  c.add_option(
       "--label", o.labels,
       "name the shown parts matching this pattern by what its '*' stands for "
       "(\"rib_*_cortical\": R6), at their point farthest from the view's centre; repeatable")
      ->delimiter(',');
  c.add_flag("!--no-marks", o.marks,
             "no ring where a shown part first eroded (default: marked, with its time)");
  c.add_flag("--figures", o.figures,
             "write the run's default figures and report.html (what `blunt run` writes)");
  c.add_option("-o,--output", o.output,
               "file to write (default: RESULT/figures/<field>_<camera>....png or .mp4)");
}

} // namespace blunt
