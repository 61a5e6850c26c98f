#include "model/mesh/surface_transform.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace blunt {

EnclosedSolid enclosed_solid(const TriangleSurface& s) {
  // Tetrahedra on the mean vertex rather than the origin: an organ far from the origin (the
  // BodyParts3D frame puts the liver about 1 m up) would otherwise cancel large volumes.
  Vec3 origin = Vec3::Zero();
  for (const Vec3& v : s.vertices)
    origin += v;
  origin /= static_cast<real>(std::max<std::size_t>(s.vertices.size(), 1));
  EnclosedSolid solid;
  Vec3 moment = Vec3::Zero();
  for (const auto& t : s.triangles) {
    const Vec3 a = s.vertices[t[0]] - origin, b = s.vertices[t[1]] - origin,
               c = s.vertices[t[2]] - origin;
    const real v = a.dot(b.cross(c)) / 6;
    solid.volume += v;
    moment += v * (a + b + c) / 4;
  }
  solid.centroid = origin + (solid.volume != 0 ? Vec3(moment / solid.volume) : Vec3::Zero());
  return solid;
}

Mat3 xyz_rotation(const Vec3& angles) {
  using Eigen::AngleAxisd;
  return (AngleAxisd(angles.z(), Vec3::UnitZ()) * AngleAxisd(angles.y(), Vec3::UnitY()) *
          AngleAxisd(angles.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

void rotate_about_centroid(TriangleSurface& surface, const Vec3& angles) {
  const Vec3 c = enclosed_solid(surface).centroid;
  const Mat3 R = xyz_rotation(angles);
  for (Vec3& v : surface.vertices)
    v = c + R * (v - c);
}

Mat3 principal_rotation(const TriangleSurface& s) {
  const EnclosedSolid solid = enclosed_solid(s);
  Mat3 moment = Mat3::Zero(); // about the centroid
  for (const auto& t : s.triangles) {
    const Vec3 a = s.vertices[t[0]] - solid.centroid, b = s.vertices[t[1]] - solid.centroid,
               c = s.vertices[t[2]] - solid.centroid;
    const real v = a.dot(b.cross(c)) / 6;
    const Vec3 sum = a + b + c;
    moment += v / 20 *
              (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(moment); // eigenvalues in increasing order
  Mat3 R;
  for (int row = 0; row < 3; ++row) {
    Vec3 axis = eigen.eigenvectors().col(2 - row); // x: the largest moment
    Eigen::Index largest = 0;
    axis.cwiseAbs().maxCoeff(&largest);
    if (axis[largest] < 0) axis = -axis;
    R.row(row) = axis.transpose();
  }
  if (R.determinant() < 0) R.row(2) = -R.row(2);
  return R;
}

void orient_principal(TriangleSurface& surface) {
  const Vec3 c = enclosed_solid(surface).centroid;
  const Mat3 R = principal_rotation(surface);
  for (Vec3& v : surface.vertices)
    v = c + R * (v - c);
}

void stretch_about_centroid(TriangleSurface& surface, const Vec3& factors) {
  const Vec3 c = enclosed_solid(surface).centroid;
  for (Vec3& v : surface.vertices)
    v = c + (v - c).cwiseProduct(factors);
}

BoundingBox bounding_box(const std::vector<Vec3>& points) {
  BoundingBox box;
  if (points.empty()) return box;
  box.min = box.max = points.front();
  for (const Vec3& p : points) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

real scale_to_volume(TetMesh& mesh, real target_volume) {
  real volume = 0;
  Vec3 moment = Vec3::Zero();
  const Vec3 origin = mesh.nodes.empty() ? Vec3::Zero() : mesh.nodes.front();
  for (const auto& n : mesh.tets) {
    const Vec3 a = mesh.nodes[n[0]] - origin, b = mesh.nodes[n[1]] - origin,
               c = mesh.nodes[n[2]] - origin, d = mesh.nodes[n[3]] - origin;
    const real v = (b - a).cross(c - a).dot(d - a) / 6;
    volume += v;
    moment += v * (a + b + c + d) / 4;
  }
  const Vec3 centroid = origin + moment / volume;
  const real factor = std::cbrt(target_volume / volume);
  for (Vec3& p : mesh.nodes)
    p = centroid + factor * (p - centroid);
  return factor;
}

void place_bottom_center(TetMesh& mesh, const Vec3& point) {
  const Vec3 shift = point - bounding_box(mesh.nodes).bottom_center();
  for (Vec3& p : mesh.nodes)
    p += shift;
}

} // namespace blunt
