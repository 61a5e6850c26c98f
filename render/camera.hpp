// Where the eye stands for a strain map. Named views in the BodyParts3D frame of the torso (+x
// the subject's left, +y posterior, +z superior, model/data/punch_case.hpp): anterior looks
// along +y from in front, right lateral along +x from the subject's right, superior down -z
// with anterior at the top of the image; along_punch looks along the fist's direction of travel
// from behind it; free from an azimuth (0: anterior, 90 deg: left lateral, about +z) and an
// elevation (above the horizontal plane). Perspective, 30 deg vertical field of view.
#pragma once

#include "model/core/types.hpp"

#include <string>
#include <vector>

namespace blunt {

enum class CameraView {
  anterior,
  posterior,
  right_lateral,
  left_lateral,
  superior,
  along_punch,
  free
};

struct CameraRequest {
  CameraView view = CameraView::anterior;
  double azimuth = 0;   // rad, free view only
  double elevation = 0; // rad, free view only
  double distance = 0;  // m from the target; 0: the distance at which the shown parts fit
  Vec3 punch_direction = Vec3::UnitX(); // along_punch only (unit)
};

struct Camera {
  Vec3 eye, target, up;
  double fovy = 30.0 * 3.14159265358979323846 / 180.0; // rad
  Vec3 forward() const { return (target - eye).normalized(); }
};

// Looks at `centre` from the requested side, at the requested distance or at the one at which a
// sphere of `radius` about `centre` fills the view of aspect width / height (with a 5 % margin).
Camera place_camera(const CameraRequest& request, const Vec3& centre, double radius, double aspect);

// "anterior", "posterior", "right_lateral", "left_lateral", "superior", "along_punch", "free".
const std::vector<std::string>& camera_view_names();
// Throws std::invalid_argument naming the known views.
CameraView camera_view_from_name(const std::string& name);
std::string camera_view_name(CameraView view);

} // namespace blunt
