#pragma once
// Geometry shared by the two axis-aligned box walls (the container and the obstacle):
// checking the corners and finding the face nearest to a point.
#include <string>

#include "framework/core/types.hpp"

namespace ispg {

/// One face of an axis-aligned box [lower, upper].
struct BoxFace {
  int axis;         ///< 0, 1, 2 for x, y, z
  bool upper_side;  ///< the face at upper[axis] (else at lower[axis])
  /// Distance from the point to the face's plane, positive when the point is on the box's
  /// inner side of that plane: x[axis] - lower[axis] or upper[axis] - x[axis].
  double inner_distance;
  /// Unit normal of the face pointing out of the box.
  Vec3 outward_normal() const {
    Vec3 n = Vec3::Zero();
    n[axis] = upper_side ? 1.0 : -1.0;
    return n;
  }
};

/// The face whose plane is nearest to x from inside, i.e. the smallest inner_distance.
/// Ties (a point on the diagonal towards an edge or corner) go to the lowest axis and, on
/// one axis, to the lower face, so the choice is deterministic.
BoxFace nearest_box_face(const Vec3& lower, const Vec3& upper, const Vec3& x);

/// Throws ispg::InputError naming the wall and the keys 'min' and 'max' unless
/// lower < upper on every axis and every coordinate is finite.
void check_box_corners(const std::string& wall_name, const Vec3& lower, const Vec3& upper);

}  // namespace ispg
