#include "render/video.hpp"

#include <climits>
#include <cstddef>
#include <dlfcn.h>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>
#include <vector>

namespace blunt {

struct VideoModule {
  void* handle = nullptr;
  void* (*open)(const char*, int, int, double) = nullptr;
  int (*write)(void*, const unsigned char*, int, int, std::size_t) = nullptr;
  void (*close)(void*) = nullptr;
  int (*probe)(const char*, int*, int*, int*) = nullptr;
};

namespace {

// The module: where the build put it (BLUNT_VIDEO_MODULE), else beside the executable or in
// ../lib from it (an installed blunt).
VideoModule* video_module() {
  // Loaded once per process and never unloaded; the handle is immutable after the first call.
  static VideoModule* const module = []() -> VideoModule* {
    std::vector<std::string> candidates{BLUNT_VIDEO_MODULE};
    char exe[PATH_MAX] = {};
    const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
      const std::filesystem::path dir = std::filesystem::path(std::string(exe, n)).parent_path();
      candidates.push_back((dir / "libblunt_video.so").string());
      candidates.push_back((dir / ".." / "lib" / "libblunt_video.so").string());
    }
    for (const std::string& c : candidates)
      if (void* h = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL)) {
        auto* m = new VideoModule{h};
        m->open = reinterpret_cast<decltype(m->open)>(dlsym(h, "blunt_video_open"));
        m->write = reinterpret_cast<decltype(m->write)>(dlsym(h, "blunt_video_write"));
        m->close = reinterpret_cast<decltype(m->close)>(dlsym(h, "blunt_video_close"));
        m->probe = reinterpret_cast<decltype(m->probe)>(dlsym(h, "blunt_video_probe"));
        if (m->open && m->write && m->close && m->probe) return m;
        delete m;
      }
    return nullptr;
  }();
  if (!module)
    throw std::runtime_error(std::string("cannot load libblunt_video.so (OpenCV's video writer, "
                                         "built with blunt) from ") +
                             BLUNT_VIDEO_MODULE + " or beside the blunt executable: " +
                             (dlerror() ? dlerror() : "not found"));
  return module;
}

} // namespace

Mp4Writer::Mp4Writer(const std::string& path, int width, int height, double fps)
    : module_(video_module()), width_(width), height_(height) {
  writer_ = module_->open(path.c_str(), width, height, fps);
  if (!writer_) throw std::runtime_error("OpenCV could not open an mp4v writer for '" + path + "'");
}

Mp4Writer::~Mp4Writer() {
  close();
}

void Mp4Writer::write(const cv::Mat& bgr) {
  if (bgr.cols != width_ || bgr.rows != height_ || bgr.type() != CV_8UC3)
    throw std::invalid_argument("Mp4Writer: frame size or type differs from the video's");
  module_->write(writer_, bgr.data, bgr.cols, bgr.rows, bgr.step);
}

void Mp4Writer::close() {
  if (writer_) module_->close(writer_);
  writer_ = nullptr;
}

VideoProbe probe_video(const std::string& path) {
  VideoProbe p;
  if (video_module()->probe(path.c_str(), &p.frames, &p.width, &p.height) != 0)
    throw std::runtime_error("OpenCV cannot open the video '" + path + "'");
  return p;
}

} // namespace blunt
