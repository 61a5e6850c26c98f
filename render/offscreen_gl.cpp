#include "render/offscreen_gl.hpp"

#include <GL/osmesa.h>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace blunt {
namespace {

using Mat4 = Eigen::Matrix<double, 4, 4>;

Mat4 view_matrix(const Camera& c) {
  const Vec3 f = c.forward();
  const Vec3 s = f.cross(c.up).normalized();
  const Vec3 u = s.cross(f);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(c.eye);
  m(1, 3) = -u.dot(c.eye);
  m(2, 3) = f.dot(c.eye);
  return m;
}

Mat4 projection_matrix(const Camera& c, double aspect, double near, double far) {
  const double t = 1.0 / std::tan(c.fovy / 2);
  Mat4 p = Mat4::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (far + near) / (near - far);
  p(2, 3) = 2 * far * near / (near - far);
  p(3, 2) = -1;
  return p;
}

void draw_arrays(const std::vector<float>& xyz, const std::vector<unsigned char>& rgba) {
  glVertexPointer(3, GL_FLOAT, 0, xyz.data());
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(xyz.size() / 3));
}

} // namespace

struct OffscreenRenderer::Context {
  OSMesaContext handle = nullptr;
};

OffscreenRenderer::OffscreenRenderer(int width, int height)
    : width_(width), height_(height), context_(std::make_unique<Context>()) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw std::invalid_argument("image size must be 1 to 16384 pixels a side");
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  context_->handle = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context_->handle) throw std::runtime_error("OSMesa could not create a context");
}

OffscreenRenderer::~OffscreenRenderer() {
  if (context_->handle) OSMesaDestroyContext(context_->handle);
}

cv::Mat OffscreenRenderer::draw(const Camera& camera, double scene_radius,
                                const std::vector<TriangleBatch>& batches, Rgb background,
                                const std::optional<ClipPlane>& clip) {
  if (!OSMesaMakeCurrent(context_->handle, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa could not bind a " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " buffer");
  const double aspect = double(width_) / height_;
  const double distance = (camera.eye - camera.target).norm();
  const double far = distance + 2 * scene_radius;
  const double near = std::max(distance - 2 * scene_radius, far * 1e-4);
  const Mat4 view = view_matrix(camera);
  const Mat4 projection = projection_matrix(camera, aspect, near, far);

  glViewport(0, 0, width_, height_);
  glClearColor(background.r / 255.f, background.g / 255.f, background.b / 255.f, 1.f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_DITHER); // dithering would make a uniform colour speckle
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(projection.data()); // Eigen is column-major, as OpenGL expects
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());
  if (clip) {
    const GLdouble plane[4] = {clip->normal.x(), clip->normal.y(), clip->normal.z(),
                               -clip->normal.dot(clip->point)};
    glClipPlane(GL_CLIP_PLANE0, plane); // taken in the world frame: the modelview is the view
    glEnable(GL_CLIP_PLANE0);
  } else {
    glDisable(GL_CLIP_PLANE0);
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);

  std::vector<float> xyz;
  std::vector<unsigned char> rgba;
  auto append = [&](const TriangleBatch& b, std::size_t corner) {
    for (int k = 0; k < 3; ++k)
      xyz.push_back(static_cast<float>(b.corners[corner][k]));
    rgba.insert(rgba.end(), b.colours[corner].begin(), b.colours[corner].end());
  };

  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  for (const TriangleBatch& b : batches) {
    if (b.translucent) continue;
    xyz.clear();
    rgba.clear();
    for (std::size_t i = 0; i < b.corners.size(); ++i)
      append(b, i);
    draw_arrays(xyz, rgba);
  }

  // Translucent triangles of every batch, farthest centroid first (ties in input order).
  struct Item {
    double depth;
    std::size_t batch, triangle;
  };
  std::vector<Item> items;
  const Vec3 forward = camera.forward();
  for (std::size_t bi = 0; bi < batches.size(); ++bi) {
    if (!batches[bi].translucent) continue;
    const auto& c = batches[bi].corners;
    for (std::size_t t = 0; t + 2 < c.size(); t += 3)
      items.push_back({forward.dot(c[t] + c[t + 1] + c[t + 2]), bi, t});
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.depth > b.depth; });
  if (!items.empty()) {
    xyz.clear();
    rgba.clear();
    for (const Item& it : items)
      for (int k = 0; k < 3; ++k)
        append(batches[it.batch], it.triangle + k);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    glDepthMask(GL_FALSE);
    draw_arrays(xyz, rgba);
    glDepthMask(GL_TRUE);
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glFinish();
  depth_.assign(static_cast<std::size_t>(width_) * height_, 1.f);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, depth_.data());
  near_ = near;
  far_ = far;

  cv::Mat image(height_, width_, CV_8UC3);
  for (int row = 0; row < height_; ++row) { // OpenGL's first row is the bottom one
    const unsigned char* src =
        buffer_.data() + static_cast<std::size_t>(height_ - 1 - row) * width_ * 4;
    unsigned char* dst = image.ptr<unsigned char>(row);
    for (int col = 0; col < width_; ++col) {
      dst[3 * col + 0] = src[4 * col + 2];
      dst[3 * col + 1] = src[4 * col + 1];
      dst[3 * col + 2] = src[4 * col + 0];
    }
  }
  return image;
}

std::optional<double> OffscreenRenderer::surface_depth(int col, int row) const {
  if (depth_.empty() || col < 0 || row < 0 || col >= width_ || row >= height_) return std::nullopt;
  const float d = depth_[static_cast<std::size_t>(height_ - 1 - row) * width_ + col];
  if (!(d < 1.f)) return std::nullopt; // the cleared value: nothing opaque
  // Window depth back to eye distance through the perspective projection above:
  // z_ndc = 2 d - 1 = ((f + n) z_e + 2 f n) / ((n - f) z_e) with the distance -z_e.
  const double z_ndc = 2.0 * d - 1.0;
  return 2.0 * far_ * near_ / ((far_ + near_) - z_ndc * (far_ - near_));
}

cv::Point2d project_to_pixel(const Camera& camera, int width, int height, const Vec3& x) {
  const Mat4 view = view_matrix(camera);
  const Mat4 projection = projection_matrix(camera, double(width) / height, 0.01, 100.0);
  const Eigen::Vector4d clip = projection * view * Eigen::Vector4d(x.x(), x.y(), x.z(), 1.0);
  const double ndc_x = clip.x() / clip.w(), ndc_y = clip.y() / clip.w();
  return {(ndc_x + 1) / 2 * width, (1 - ndc_y) / 2 * height};
}

} // namespace blunt
