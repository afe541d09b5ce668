#pragma once
// A box obstacle: the fluid is OUTSIDE the axis-aligned box [min, max].
//
// Outside the box the signed distance is the exact Euclidean distance to the box (to a
// face, an edge or a corner), the closest point is x clamped to the box and
// n_w = (x - closest)/|x - closest|. On the surface the distance is 0 and n_w is the
// outward normal of the face the point lies on (at an edge or corner: the face chosen by
// nearest_box_face's tie rule). Inside the box the distance is minus the distance to the
// nearest face, the closest point is the projection onto that face and n_w is its outward
// normal, so moving along n_w leaves the box by the shortest way.
#include "geometry/walls/wall.hpp"

namespace ispg {

class BoxObstacleWall final : public Wall {
 public:
  /// Throws ispg::InputError naming the wall and keys unless lower < upper on every axis.
  BoxObstacleWall(std::string name, const Vec3& lower, const Vec3& upper);

  WallPointQuery query(const Vec3& x) const override;
  BoundingBox bounding_box() const override { return {lower_, upper_}; }

  const Vec3& lower() const { return lower_; }
  const Vec3& upper() const { return upper_; }

 private:
  Vec3 lower_;
  Vec3 upper_;
};

}  // namespace ispg
