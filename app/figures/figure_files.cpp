#include "app/figures/figure_files.hpp"

#include <algorithm>
#include <array>
#include <fstream>

namespace blunt {

namespace fs = std::filesystem;

namespace {

// The last `n` bytes of the file (fewer when it is shorter).
std::string tail_of(const fs::path& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return {};
  const auto size = static_cast<std::size_t>(in.tellg());
  const std::size_t take = std::min(size, n);
  std::string bytes(take, '\0');
  in.seekg(static_cast<std::streamoff>(size - take));
  in.read(bytes.data(), static_cast<std::streamsize>(take));
  return bytes;
}

bool ends_with(const std::string& name, const std::string& suffix) {
  return name.size() >= suffix.size() &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool temporary(const std::string& name) {
  return ends_with(name, ".tmp") || ends_with(name, ".gnuplot") || ends_with(name, ".partial.mp4");
}

} // namespace

bool figure_file_complete(const fs::path& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec || size == 0) return false;
  const std::string ext = path.extension().string();
  if (ext == ".png") {
    // The IEND chunk: length 0, type "IEND", CRC AE 42 60 82 (PNG specification, 11.2.5).
    static constexpr std::array<unsigned char, 12> iend{0,   0,   0,    0,    'I',  'E',
                                                        'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    const std::string last = tail_of(path, iend.size());
    return last.size() == iend.size() &&
           std::equal(iend.begin(), iend.end(), last.begin(),
                      [](unsigned char a, char b) { return a == static_cast<unsigned char>(b); });
  }
  if (ext == ".svg") return tail_of(path, 256).find("</svg>") != std::string::npos;
  if (ext == ".html") return tail_of(path, 256).find("</html>") != std::string::npos;
  return true;
}

std::vector<std::string> remove_incomplete_figures(const fs::path& result_dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_directory(result_dir / "figures", ec))
    for (const fs::directory_entry& e : fs::directory_iterator(result_dir / "figures", ec))
      if (e.is_regular_file()) files.push_back(e.path());
  for (const char* name : {"report.html", "report.html.tmp"})
    if (fs::exists(result_dir / name, ec)) files.push_back(result_dir / name);
  std::sort(files.begin(), files.end());
  std::vector<std::string> warnings;
  for (const fs::path& f : files) {
    const std::string name = f.filename().string();
    const bool stray = temporary(name);
    if (!stray && figure_file_complete(f)) continue;
    fs::remove(f, ec);
    const std::string shown = f.parent_path().filename() == "figures" ? "figures/" + name : name;
    warnings.push_back(stray ? "figures: removed " + shown + ", left by a write that failed"
                             : "figures: " + shown +
                                   " was incomplete (a write failed: disk full?) and was removed");
  }
  return warnings;
}

} // namespace blunt
