#pragma once
// Membership tests for the two support shapes, inline because they sit in the
// shape-function hot loop.
#include <cmath>

#include "framework/core/types.hpp"

namespace ispg {

/// |r_i| < a_i on every axis.
inline bool inside_box_support(const Vec3& r, const Vec3& a) {
  return std::abs(r.x()) < a.x() && std::abs(r.y()) < a.y() && std::abs(r.z()) < a.z();
}

/// |r ./ a| < 1.
inline bool inside_spherical_support(const Vec3& r, const Vec3& a) {
  return r.cwiseQuotient(a).squaredNorm() < 1.0;
}

}  // namespace ispg
