#include "physics/verification/sphere_shape_measure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/core/constants.hpp"
#include "framework/kernels/kernel.hpp"
#include "framework/kernels/kernel_factory.hpp"
#include "framework/kernels/kernel_plane_moment.hpp"
#include "physics/verification/level_set_rays.hpp"

namespace ispg {

SphereShapeMeasure::SphereShapeMeasure(double colour_support, int directions)
    : colour_support_(colour_support),
      directions_(directions),
      kernel_(make_kernel("wendland_c2")),
      moment_ratio_(kernel_plane_moment_ratio(*kernel_)) {}

SphereShapeMeasure::~SphereShapeMeasure() = default;

SphereShape SphereShapeMeasure::measure(const std::vector<Vec3>& x, const std::vector<double>& v, int count,
                                        double h, const Vec3& centroid, double volume) const {
  SphereShape shape;
  if (count == 0 || !(volume > 0)) return shape;
  const double R = std::cbrt(3 * volume / (4 * kPi));
  const double a = colour_support_ * h;
  if (!rays_) rays_ = std::make_unique<LevelSetRays>(fibonacci_directions(directions_), 0.5 * h, 3.0 * R + a);
  const BatchedColour colour = particle_colour(x.data(), v.data(), count, *kernel_, a);
  const std::vector<double> root = rays_->crossings(colour, centroid, 1e-12 * R);
  double lo = std::numeric_limits<double>::infinity(), hi = 0, sum = 0;
  for (int i = 0; i < directions_; ++i) {
    const double r = root[i];
    lo = std::min(lo, r);
    hi = std::max(hi, r);
    sum += r;
  }
  // The volume: the same rays on the colour over its mean at the particles within R / 2 of
  // the centroid, so the level set is at half the plateau the particles make. On a body
  // spread out uniformly (positions scaled by s, volumes kept) the plateau is 1 / s^3 and
  // C = 1/2 stands inside the spread body's surface: at 12 and 16 per edge a 1% spread read
  // +1.48% and +1.83% with it, of the +3.03% the body takes up
  // (tests/unit/test_sphere_shape_measure.cpp).
  std::vector<Vec3> inner;
  for (int p = 0; p < count; ++p)
    if ((x[p] - centroid).norm() < 0.5 * R) inner.push_back(x[p]);
  double plateau = 1.0;
  if (!inner.empty()) {
    const std::vector<double> c = colour(inner);
    plateau = 0;
    for (const double value : c) plateau += value / static_cast<double>(c.size());
  }
  if (!volume_rays_)
    volume_rays_ = std::make_unique<LevelSetRays>(fibonacci_directions(directions_), 0.5 * h, 3.0 * R + a);
  const BatchedColour relative = [&colour, plateau](const std::vector<Vec3>& y) {
    std::vector<double> c = colour(y);
    for (double& value : c) value /= plateau;
    return c;
  };
  const std::vector<double> volume_root = volume_rays_->crossings(relative, centroid, 1e-12 * R);
  double cubes = 0;
  for (const double r : volume_root) {
    const double corrected = r > 0 ? r + moment_ratio_ * a * a / r : 0.0;
    cubes += corrected * corrected * corrected;
  }
  shape.radius_spread = (hi - lo) / R;
  const double mean = sum / directions_;  // corrected as a whole, as the module always has
  shape.mean_radius = (mean + (mean > 0 ? moment_ratio_ * a * a / mean : 0.0)) / R;
  shape.volume_error = 4.0 * kPi / 3.0 * cubes / directions_ / volume - 1;
  return shape;
}

}  // namespace ispg
