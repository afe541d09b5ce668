#pragma once
// A spherical cap of volume 1 (the tutorial's cube) on the plane z = 0 at contact angle
// theta, as the nodes of a cubic lattice of spacing h inside its sphere, the lattice's
// layers h/2 off the wall (cell placement) and shifted by (shift_x, shift_y) spacings along
// it: the static shape the wall tests read their estimators on.
#include <cmath>
#include <vector>

#include "framework/core/constants.hpp"
#include "geometry/surface/surface_curvature.hpp"

namespace ispg {

struct LatticeCap {
  double radius = 0;  ///< of the sphere, centred at z = -radius cos theta on the axis
  /// The surface points are the nodes with a lattice neighbour outside the sphere (the one
  /// below the wall does not count: that is the wall), hinted by the sphere's normal; the
  /// volume points are all nodes.
  SurfacePoints points;
  std::vector<double> height;  ///< of each surface point above the wall
};

inline LatticeCap lattice_cap(double theta, double h, double shift_x = 0, double shift_y = 0) {
  const double c = std::cos(theta);
  const double R = std::cbrt(3 / (kPi * (2 - 3 * c + c * c * c)));
  const Vec3 centre(0, 0, -R * c);
  const auto inside = [&](const Vec3& x) { return x.z() > 0 && (x - centre).norm() < R; };
  LatticeCap cap;
  cap.radius = R;
  const int n = static_cast<int>(std::ceil(R / h)) + 1;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = 0; k <= 2 * n; ++k) {
        const Vec3 x((i + shift_x) * h, (j + shift_y) * h, (k + 0.5) * h);
        if (!inside(x)) continue;
        cap.points.volume_position.push_back(x);
        cap.points.volume.push_back(h * h * h);
        bool outer = false;
        for (int axis = 0; axis < 3; ++axis)
          for (int s = -1; s <= 1; s += 2) {
            Vec3 y = x;
            y[axis] += s * h;
            if (!inside(y) && y.z() > 0) outer = true;
          }
        if (outer) {
          cap.points.position.push_back(x);
          cap.points.outward_hint.push_back((x - centre).normalized());
          cap.height.push_back(x.z());
        }
      }
  cap.points.num_evaluated = static_cast<int>(cap.points.position.size());
  return cap;
}

}  // namespace ispg
