// Turns `blunt render` options and a result folder into what the renderer needs, checking
// every option first (RenderInputError names the option and the fix), so that bad input
// stops before a pixel is drawn or a file is opened.
#pragma once

#include "app/figures/render_command.hpp"
#include "app/figures/result_dir.hpp"
#include "render/scene.hpp"

#include <map>

namespace blunt {

struct RenderSetup {
  SceneRequest request;
  ColorScale scale;
  int width = 0, height = 0;
  std::size_t main_frame = 0;              // the frame of a single image
  std::vector<std::size_t> montage_frames; // more than one: a montage
  std::map<std::size_t, VtuFrame> frames;  // the frames read (main and montage)
};

RenderSetup prepare_render(const ResultDir& result, const RenderOptions& options);

// Helpers shared with the figures of a run (app/figures/run_figures.cpp).
std::pair<int, int> parse_image_size(const std::string& text); // "WxH", 1 to 16384 a side
double parse_seconds(const std::string& text, const std::string& option); // "4 ms" or 0.004
// Part styles from name patterns ('*' matches any run of characters); throws RenderInputError
// for a pattern that names no part.
std::vector<PartStyle> part_styles(const std::vector<std::string>& names,
                                   const std::vector<std::string>& opaque,
                                   const std::vector<std::string>& translucent);

} // namespace blunt
