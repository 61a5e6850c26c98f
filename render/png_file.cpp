#include "render/png_file.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <png.h>
#include <stdexcept>

namespace blunt {

std::vector<unsigned char> encode_png(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3 || bgr.empty())
    throw std::invalid_argument("encode_png: expected a non-empty 8-bit BGR image");
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(bgr.cols);
  image.height = static_cast<png_uint_32>(bgr.rows);
  image.format = PNG_FORMAT_BGR;
  const auto stride = static_cast<png_int_32>(bgr.step);
  png_alloc_size_t size = 0;
  // First the size, then the bytes (libpng's simplified API: no time stamp, fixed settings).
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, bgr.data, stride, nullptr))
    throw std::runtime_error(std::string("libpng could not encode a PNG: ") + image.message);
  std::vector<unsigned char> bytes(size);
  if (!png_image_write_to_memory(&image, bytes.data(), &size, 0, bgr.data, stride, nullptr))
    throw std::runtime_error(std::string("libpng could not encode a PNG: ") + image.message);
  bytes.resize(size);
  return bytes;
}

cv::Mat read_png(const std::string& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
    throw std::runtime_error("cannot read the PNG '" + path + "': " + image.message);
  image.format = PNG_FORMAT_BGR;
  cv::Mat bgr(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3);
  png_color white{255, 255, 255}; // what a transparent pixel is composed over
  if (!png_image_finish_read(&image, &white, bgr.data, static_cast<png_int_32>(bgr.step),
                             nullptr)) {
    png_image_free(&image);
    throw std::runtime_error("cannot decode the PNG '" + path + "': " + image.message);
  }
  return bgr;
}

void write_file_atomically(const std::string& path, const std::vector<unsigned char>& bytes) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open '" + tmp + "' for writing");
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("error while writing '" + tmp + "' (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
  }
}

void write_png(const std::string& path, const cv::Mat& bgr) {
  write_file_atomically(path, encode_png(bgr));
}

} // namespace blunt
