#pragma once
// An infinite plane; the fluid is on the side its normal points to.
#include "geometry/walls/wall.hpp"

namespace ispg {

class PlaneWall final : public Wall {
 public:
  /// `normal` need not be unit length but must be nonzero (throws ispg::InputError naming
  /// the wall otherwise); it is normalised and points into the fluid.
  PlaneWall(std::string name, const Vec3& point, const Vec3& normal);

  /// signed_distance = (x - p) . n, closest point = x - signed_distance n, n_w = n.
  WallPointQuery query(const Vec3& x) const override;
  /// Unbounded except along an axis the normal is parallel to (the plane is then flat in
  /// that coordinate).
  BoundingBox bounding_box() const override;
  Mat3 invariant_translations() const override { return Mat3::Identity() - normal_ * normal_.transpose(); }
  Mat3 invariant_rotation_axes() const override { return normal_ * normal_.transpose(); }

  const Vec3& point() const { return point_; }
  const Vec3& unit_normal() const { return normal_; }

 private:
  Vec3 point_;
  Vec3 normal_;
};

}  // namespace ispg
