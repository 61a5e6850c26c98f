// What a strain map shows: which parts (opaque, translucent, hidden), which field on which
// colour scale, seen from where, optionally cut by a plane. Plain data, built by the callers
// (`blunt render`, the figures of a run) and turned into pixels by render/strain_map.hpp.
#pragma once

#include "render/camera.hpp"
#include "render/color_scale.hpp"
#include "render/fields.hpp"

#include <optional>
#include <string>
#include <vector>

namespace blunt {

enum class PartStyle { opaque, translucent, hidden };

// A section: the plane through `point` with unit `normal`; the eye looks along +normal and
// sees the cut face, with what lies beyond the plane (the half the normal points to).
struct SectionPlane {
  Vec3 point, normal;
};

// A mark drawn over the view at a world point: a ring with its text beside it (an eroded
// element, a fracture), or the text alone (a part's name). Texts that would overlap one drawn
// before are left out; rings are always drawn.
struct SceneMarker {
  Vec3 where = Vec3::Zero(); // m
  std::string text;
  bool ring = true;
  // How far the marked thing (an element about its centroid, the elements at a node) reaches
  // from `where`, m: an opaque surface nearer the eye than that, at the mark's pixel, hides it.
  double reach = 0;
};

struct SceneRequest {
  std::string field = "max_principal_strain";
  std::vector<PartStyle> styles; // per part index; empty: every part opaque
  double alpha = 0.3;            // opacity of translucent parts
  CameraRequest camera;
  std::optional<SectionPlane> section;
  // Framing: the sphere the camera fits; empty: that of the shown parts in this frame. Fixed
  // by montages and animations so that the view does not move from frame to frame.
  std::optional<std::pair<Vec3, double>> bounds;
  std::vector<SceneMarker> markers; // drawn by strain_map_figure, in this order
};

// The largest value of a field over the living elements (nodes) of the shown parts.
struct FieldPeak {
  bool found = false;
  double value = 0;  // SI
  index_t index = 0; // tet (or node) id
  int part = -1;
  Vec3 where = Vec3::Zero(); // tet centroid or node position, m
};

} // namespace blunt
