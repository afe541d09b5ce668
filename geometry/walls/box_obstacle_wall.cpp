#include "geometry/walls/box_obstacle_wall.hpp"

#include "geometry/walls/box_faces.hpp"

namespace ispg {

BoxObstacleWall::BoxObstacleWall(std::string name, const Vec3& lower, const Vec3& upper)
    : Wall(std::move(name)), lower_(lower), upper_(upper) {
  check_box_corners(this->name(), lower_, upper_);
}

WallPointQuery BoxObstacleWall::query(const Vec3& x) const {
  const Vec3 clamped = x.cwiseMax(lower_).cwiseMin(upper_);
  if (clamped != x) {
    const Vec3 from_box = x - clamped;
    const double gap = from_box.norm();
    // gap == 0 only when the difference underflows; the point is then on the surface.
    if (gap > 0.0) return {gap, clamped, from_box / gap};
  }
  // On the surface or inside: leave through the nearest face.
  const BoxFace face = nearest_box_face(lower_, upper_, x);
  Vec3 closest = x;
  closest[face.axis] = face.upper_side ? upper_[face.axis] : lower_[face.axis];
  return {-face.inner_distance, closest, face.outward_normal()};
}

}  // namespace ispg
