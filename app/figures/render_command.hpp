// `blunt render RESULT_DIR`: strain maps, sections, montages and animations re-drawn from the
// frames a run saved, without running again. Sample runs:
//   blunt render out/default                                  # peak frame, anterior, PNG
//   blunt render out/default --time "4 ms" --parts liver --camera along_punch
//   blunt render out/default --parts liver --translucent "rib*" --size 1920x1080
//   blunt render out/default --section                        # cut through the peak element
//   blunt render out/default --montage 6                      # six times, one colour scale
//   blunt render out/default --animation --fps 20             # MP4 of every frame
//   blunt render out/default --figures                        # the run's figures + report.html
// Bad input (no frames, unknown field, part or camera, a time outside the run, a size of 0 or
// over 16384) exits 2 before any pixel is drawn, so no partial image is left.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace blunt {

struct RenderOptions {
  std::string result_dir;
  std::string time; // "" : the frame of the field's peak; seconds or "4 ms"
  std::string field = "max_principal_strain";
  std::vector<std::string> parts;       // shown opaque ("*" wildcards); none: every part
  std::vector<std::string> translucent; // shown translucent
  double alpha = 0.3;
  std::string camera = "anterior";
  double azimuth_deg = 0, elevation_deg = 0;
  std::string distance; // "" : fit; metres or "0.8 m"
  std::string size = "1600x1000";
  std::string colormap = "viridis";
  std::string range;     // "lo,hi" in the field's SI unit; "" : from the frames
  std::string threshold; // SI; "" : the run's [injury] strain threshold for strain fields
  bool section = false;
  int montage = 0;                // > 0: that many evenly spaced frames in one image
  std::vector<std::string> times; // montage times (instead of --montage N)
  bool animation = false;
  double fps = 10;
  std::string output; // file; "" : RESULT_DIR/figures/<name>.png or .mp4
  // Labels: the shown parts matching each pattern named at their point farthest from the view's
  // centre, by the
  // text the pattern's '*' stands for ("rib_*_cortical": R6). Single images only.
  std::vector<std::string> labels;
  bool marks = true; // a ring where each shown part first eroded (a fracture), single images
  bool figures =
      false; // the default figures of a run and report.html (app/figures/run_figures.hpp)
};

// Returns an exit_code; prints the file written on `out`.
int render_command(const RenderOptions& options, std::ostream& out, std::ostream& err);

struct ResultDir;
// The work of render_command on an opened folder: returns the file written. Throws
// RenderInputError for bad options (nothing written) and std::exception for other failures.
std::string render_to_file(const ResultDir& result, const RenderOptions& options);

} // namespace blunt

namespace CLI {
class App;
}

namespace blunt {
// Declares the options of `blunt render` on its subcommand (app/commands/cli.cpp).
void add_render_options(CLI::App& command, RenderOptions& options);
} // namespace blunt
