#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace blunt {

Camera place_camera(const CameraRequest& request, const Vec3& centre, double radius,
                    double aspect) {
  Vec3 from_target = -Vec3::UnitY(); // unit, from the target to the eye
  Vec3 up = Vec3::UnitZ();
  switch (request.view) {
  case CameraView::anterior:
    from_target = -Vec3::UnitY();
    break;
  case CameraView::posterior:
    from_target = Vec3::UnitY();
    break;
  case CameraView::right_lateral:
    from_target = -Vec3::UnitX();
    break;
  case CameraView::left_lateral:
    from_target = Vec3::UnitX();
    break;
  case CameraView::superior:
    from_target = Vec3::UnitZ();
    up = -Vec3::UnitY();
    break;
  case CameraView::along_punch:
    from_target = -request.punch_direction.normalized();
    break;
  case CameraView::free:
    from_target =
        Vec3(std::sin(request.azimuth) * std::cos(request.elevation),
             -std::cos(request.azimuth) * std::cos(request.elevation), std::sin(request.elevation));
    break;
  }
  // An up vector along the line of sight (a punch straight down, an elevation of 90 deg) falls
  // back to anterior-up, as in the superior view.
  if (std::abs(from_target.dot(up)) > 0.999) up = -Vec3::UnitY();
  Camera c;
  c.target = centre;
  c.up = up;
  const double half_fov = std::min(c.fovy, 2 * std::atan(std::tan(c.fovy / 2) * aspect)) / 2;
  const double distance =
      request.distance > 0 ? request.distance : 1.05 * std::max(radius, 1e-9) / std::sin(half_fov);
  c.eye = centre + distance * from_target;
  return c;
}

const std::vector<std::string>& camera_view_names() {
  static const std::vector<std::string> names = {
      "anterior", "posterior", "right_lateral", "left_lateral", "superior", "along_punch", "free"};
  return names;
}

CameraView camera_view_from_name(const std::string& name) {
  const auto& names = camera_view_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string known;
    for (const auto& n : names)
      known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown camera '" + name + "' (known: " + known + ")");
  }
  return static_cast<CameraView>(it - names.begin());
}

std::string camera_view_name(CameraView view) {
  return camera_view_names()[static_cast<std::size_t>(view)];
}

} // namespace blunt
