#pragma once
// Axis-aligned boxes: particle bounding boxes and partition regions.
#include <algorithm>
#include <limits>

#include "framework/core/types.hpp"

namespace ispg {

struct BoundingBox {
  /// An empty box (lower > upper) that any expand() makes valid.
  Vec3 lower = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 upper = Vec3::Constant(-std::numeric_limits<double>::infinity());

  /// The unbounded box, the region of a single partition part.
  static BoundingBox everything() {
    const double inf = std::numeric_limits<double>::infinity();
    return {Vec3::Constant(-inf), Vec3::Constant(inf)};
  }
  bool empty() const { return (lower.array() > upper.array()).any(); }
  void expand(const Vec3& x) {
    lower = lower.cwiseMin(x);
    upper = upper.cwiseMax(x);
  }
  /// Closed-box membership: lower <= x <= upper.
  bool contains_closed(const Vec3& x) const {
    return (x.array() >= lower.array()).all() && (x.array() <= upper.array()).all();
  }
  /// Half-open membership lower <= x < upper, the partition regions' convention (a
  /// point on a cut belongs to the part above it).
  bool contains_half_open(const Vec3& x) const {
    return (x.array() >= lower.array()).all() && (x.array() < upper.array()).all();
  }
  /// Squared Euclidean distance from x to the closed box (0 inside); +inf when empty.
  double squared_distance(const Vec3& x) const {
    if (empty()) return std::numeric_limits<double>::infinity();
    double d2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double gap = std::max({lower[d] - x[d], 0.0, x[d] - upper[d]});
      d2 += gap * gap;
    }
    return d2;
  }
};

}  // namespace ispg
