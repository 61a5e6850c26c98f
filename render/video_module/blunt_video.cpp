// The MP4 writer and reader behind render/video.hpp, in a module of its own (libblunt_video.so,
// loaded with dlopen only when a video is made or read) because OpenCV's videoio pulls in FFmpeg
// and GStreamer: some 200 shared libraries that every start of blunt would otherwise load.
// A plain C interface, so that nothing C++ crosses the dlopen boundary.
#include <cstddef>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

extern "C" {

// An mp4v (MPEG-4 part 2) writer of width x height BGR frames, or nullptr when OpenCV cannot
// open one.
void* blunt_video_open(const char* path, int width, int height, double fps) {
  auto* writer = new cv::VideoWriter(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps,
                                     cv::Size(width, height));
  if (!writer->isOpened()) {
    delete writer;
    return nullptr;
  }
  return writer;
}

// Appends one frame (8-bit BGR rows `step` bytes apart). Returns 0.
int blunt_video_write(void* writer, const unsigned char* bgr, int width, int height,
                      std::size_t step) {
  const cv::Mat frame(height, width, CV_8UC3, const_cast<unsigned char*>(bgr), step);
  static_cast<cv::VideoWriter*>(writer)->write(frame);
  return 0;
}

void blunt_video_close(void* writer) {
  auto* w = static_cast<cv::VideoWriter*>(writer);
  w->release();
  delete w;
}

// Decodes every frame of a video: their count and size. Returns 0, or -1 when it cannot be
// opened.
int blunt_video_probe(const char* path, int* frames, int* width, int* height) {
  cv::VideoCapture video(path);
  if (!video.isOpened()) return -1;
  *frames = 0;
  *width = *height = 0;
  cv::Mat f;
  while (video.read(f)) {
    ++*frames;
    *width = f.cols;
    *height = f.rows;
  }
  return 0;
}

} // extern "C"
