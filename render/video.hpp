// MP4 files through OpenCV's VideoWriter (fourcc mp4v), reached through libblunt_video.so
// (render/video_module/blunt_video.cpp), which is loaded on first use: blunt starts without
// FFmpeg and GStreamer unless it makes or reads a video.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace blunt {

struct VideoModule; // the loaded libblunt_video.so (render/video.cpp)

class Mp4Writer {
public:
  // Throws std::runtime_error when the module cannot be loaded (the message says where it was
  // looked for) or OpenCV cannot open a writer for `path`.
  Mp4Writer(const std::string& path, int width, int height, double fps);
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // Appends a width x height 8-bit BGR frame.
  void write(const cv::Mat& bgr);
  // Finishes the file (also done by the destructor).
  void close();

private:
  const VideoModule* module_;
  void* writer_ = nullptr;
  int width_, height_;
};

struct VideoProbe {
  int frames = 0, width = 0, height = 0;
};

// Decodes every frame of the video at `path`. Throws std::runtime_error when it cannot.
VideoProbe probe_video(const std::string& path);

} // namespace blunt
