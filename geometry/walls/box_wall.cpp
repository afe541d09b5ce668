#include "geometry/walls/box_wall.hpp"

#include "geometry/walls/box_faces.hpp"

namespace ispg {

BoxWall::BoxWall(std::string name, const Vec3& lower, const Vec3& upper)
    : Wall(std::move(name)), lower_(lower), upper_(upper) {
  check_box_corners(this->name(), lower_, upper_);
}

WallPointQuery BoxWall::query(const Vec3& x) const {
  const Vec3 clamped = x.cwiseMax(lower_).cwiseMin(upper_);
  if (clamped != x) {
    // Outside: the nearest point of the box is the clamped point (on a face, an edge or a
    // corner); the way back into the fluid is towards it.
    const Vec3 to_box = clamped - x;
    const double gap = to_box.norm();
    // gap == 0 only when the difference underflows; the point is then on the surface.
    if (gap > 0.0) return {-gap, clamped, to_box / gap};
  }
  const BoxFace face = nearest_box_face(lower_, upper_, x);
  Vec3 closest = x;
  closest[face.axis] = face.upper_side ? upper_[face.axis] : lower_[face.axis];
  return {face.inner_distance, closest, -face.outward_normal()};
}

void BoxWall::near_planes(const Vec3& x, double reach, std::vector<WallPlane>& planes) const {
  for (int axis = 0; axis < 3; ++axis) {
    if (x[axis] - lower_[axis] < reach) {
      Vec3 point = x;
      point[axis] = lower_[axis];
      planes.push_back({point, Vec3::Unit(axis)});
    }
    if (upper_[axis] - x[axis] < reach) {
      Vec3 point = x;
      point[axis] = upper_[axis];
      planes.push_back({point, -Vec3::Unit(axis)});
    }
  }
}

}  // namespace ispg
