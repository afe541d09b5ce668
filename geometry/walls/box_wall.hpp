#pragma once
// A box container: the fluid is INSIDE the axis-aligned box [min, max].
//
// Choice at edges and corners. For a point inside (or on the surface) the signed distance
// is the distance to the nearest face, min_d(x_d - min_d, max_d - x_d), which is the exact
// Euclidean distance to the box surface from inside. The closest point is the projection
// onto that face's plane and n_w is that face's inward normal: near an edge or corner the
// NEAREST face wins (ties go to the lowest axis, then the lower face; see box_faces.hpp).
// Near a corner the distance to each face is therefore handled one face at a time, which is
// what keeps WallSet::project_out moving points only along face normals (it fixes the
// faces in successive passes). For a point outside the box the distance is minus the
// Euclidean distance to the box, the closest point is x clamped to the box (an edge or
// corner point in the edge and corner regions) and n_w = (closest - x)/|closest - x|,
// pointing back into the fluid.
#include "geometry/walls/wall.hpp"

namespace ispg {

class BoxWall final : public Wall {
 public:
  /// Throws ispg::InputError naming the wall and keys unless lower < upper on every axis.
  BoxWall(std::string name, const Vec3& lower, const Vec3& upper);

  WallPointQuery query(const Vec3& x) const override;
  /// Every face whose plane is nearer than reach (all three at a corner).
  void near_planes(const Vec3& x, double reach, std::vector<WallPlane>& planes) const override;
  BoundingBox bounding_box() const override { return {lower_, upper_}; }

  const Vec3& lower() const { return lower_; }
  const Vec3& upper() const { return upper_; }

 private:
  Vec3 lower_;
  Vec3 upper_;
};

}  // namespace ispg
