// The check a run's figures pass before its result is published: a write that failed (a full
// disk) must not leave a truncated PNG, an empty SVG or a stray temporary file that a reader
// would take for a figure.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace blunt {

// Whether the file at `path` is whole for its kind: a PNG that ends with its IEND chunk, an SVG
// or HTML page that ends with its closing tag, anything else not empty.
bool figure_file_complete(const std::filesystem::path& path);

// Removes from `result_dir`/figures and `result_dir`/report.html every file that is not
// complete, and the temporaries a failed write leaves (*.tmp, *.gnuplot, *.partial.mp4); one
// warning per file removed, naming it.
std::vector<std::string> remove_incomplete_figures(const std::filesystem::path& result_dir);

} // namespace blunt
