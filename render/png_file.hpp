// PNG files through libpng's simplified API, the same bytes for the same image (fixed settings,
// no time stamp), written to "<path>.tmp" and renamed, so a failure leaves no partial image.
// libpng rather than OpenCV's imgcodecs, which would load GDAL and some 120 other libraries at
// every start of blunt.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace blunt {

std::vector<unsigned char> encode_png(const cv::Mat& bgr);
// An 8-bit BGR image of the PNG at `path` (any PNG: converted). Throws std::runtime_error.
cv::Mat read_png(const std::string& path);
// Throws std::runtime_error when the file cannot be written.
void write_png(const std::string& path, const cv::Mat& bgr);
// Writes `bytes` to path through "<path>.tmp" and a rename.
void write_file_atomically(const std::string& path, const std::vector<unsigned char>& bytes);

} // namespace blunt
