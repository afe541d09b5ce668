#pragma once
// How far a drop is from a sphere, and how much volume its surface encloses: the measure
// of module sphere_shape_reference (whose header says why a level set, and why 4 spacings),
// here apart from any simulation so it can be checked on bodies whose answer is known
// (tests/unit/test_sphere_shape_measure.cpp).
//
// The surface is the level set C = 1/2 of the colour C(x) = sum_J V_J W(x - x_J; a), W the
// Wendland C2 kernel with support a; r(d) is its radius about the centroid along each of a
// Fibonacci sphere of directions. The level set lies delta = (M2 / W2) a^2 / r inside a
// sphere of radius r (cap_shape_measure.hpp), so each radius is lengthened by that for the
// mean radius and the volume. The directions cover equal areas, so the volume of a body
// star-shaped about its centroid is 4 pi / 3 times the mean of r^3. The volume is read on
// the level set at half the colour's plateau (its mean at the particles within R / 2 of the
// centroid), so that it follows particles that spread out or crowd together
// (sphere_shape_measure.cpp says what the plain level set missed).
#include <memory>
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

class Kernel;
class LevelSetRays;

struct SphereShape {
  double radius_spread = 0;  ///< (max r - min r) / R, R the radius of a sphere of the particles' volume
  double mean_radius = 0;    ///< (mean r, corrected) / R
  double volume_error = 0;   ///< volume inside the corrected half-plateau level set over the particles' volume, minus 1
};

class SphereShapeMeasure {
 public:
  /// colour_support in spacings.
  SphereShapeMeasure(double colour_support, int directions);
  ~SphereShapeMeasure();

  /// The shape of the particles x (volumes v, largest spacing h), whose centroid and total
  /// volume are given. Keeps the rays' brackets for the next call (a drop moves little
  /// between measurements).
  SphereShape measure(const std::vector<Vec3>& x, const std::vector<double>& v, int count, double h,
                      const Vec3& centroid, double volume) const;

 private:
  double colour_support_;
  int directions_;
  std::unique_ptr<Kernel> kernel_;
  double moment_ratio_;  ///< M2 / W2 of the kernel's central plane, support 1
  mutable std::unique_ptr<LevelSetRays> rays_;
  mutable std::unique_ptr<LevelSetRays> volume_rays_;  ///< on the colour over its plateau
};

}  // namespace ispg
