// The measure of module sphere_shape_reference on balls whose answer is known: balls of
// volume 1 cut from a cubic lattice (each particle the cell it stands for), at rest, and the
// same balls spread out about their centre (positions scaled, volumes kept), as a drop whose
// particles no longer fill the volume they carry. The volume the measure reads must follow
// the spreading: that is what the free drops' volume checks rely on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "framework/core/constants.hpp"
#include "physics/verification/sphere_shape_measure.hpp"

namespace ispg {
namespace {

struct Ball {
  std::vector<Vec3> x;
  std::vector<double> v;
  double volume = 0;
  Vec3 centroid = Vec3::Zero();
};

/// The lattice ball of volume 1 at spacing h, the lattice offset by `offset`, scaled by s
/// about its centroid.
Ball lattice_ball(double h, const Vec3& offset, double s) {
  const double R = std::cbrt(3 / (4 * kPi));
  const int n = static_cast<int>(std::ceil(R / h)) + 2;
  Ball b;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -n; k <= n; ++k) {
        const Vec3 p = Vec3(i, j, k) * h + offset;
        if (p.norm() < R) b.x.push_back(p);
      }
  for (const Vec3& p : b.x) b.centroid += p;
  b.centroid /= static_cast<double>(b.x.size());
  for (Vec3& p : b.x) p = b.centroid + s * (p - b.centroid);
  b.v.assign(b.x.size(), h * h * h);
  b.volume = h * h * h * static_cast<double>(b.x.size());
  return b;
}

/// Mean volume_error and spread over lattice offsets.
SphereShape mean_shape(int per_edge, double s) {
  const double h = 1.0 / per_edge;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> offset(-0.5 * h, 0.5 * h);
  const int samples = 8;
  SphereShape mean;
  for (int i = 0; i < samples; ++i) {
    const Ball b = lattice_ball(h, Vec3(offset(rng), offset(rng), offset(rng)), s);
    const SphereShapeMeasure measure(4.0, 200);
    const SphereShape shape = measure.measure(b.x, b.v, static_cast<int>(b.x.size()), h, b.centroid, b.volume);
    mean.volume_error += shape.volume_error / samples;
    mean.radius_spread += shape.radius_spread / samples;
    mean.mean_radius += shape.mean_radius / samples;
  }
  std::printf("%2d per edge, scaled by %.3f: volume %+.3f%% (the spread body's own: %+.3f%%), mean radius %.4f, "
              "spread %.2f%%\n",
              per_edge, s, 100 * mean.volume_error, 100 * (s * s * s - 1), mean.mean_radius, 100 * mean.radius_spread);
  return mean;
}

TEST(SphereShapeMeasure, LatticeBallsReadTheirVolume) {
  // The measure's own bias on a cut lattice (at 8 per edge the support of 4 spacings is
  // half the radius, and the staircase is coarse).
  for (const int n : {10, 12, 16}) {
    const SphereShape s = mean_shape(n, 1.0);
    EXPECT_LT(std::abs(s.volume_error), 5e-3) << n << " per edge";
    EXPECT_LT(std::abs(s.mean_radius - 1), 2e-3) << n << " per edge";
  }
}

TEST(SphereShapeMeasure, ASpreadBallReadsTheVolumeItTakesUp) {
  // Spread by 1% in radius, the particles take up 3.03% more than their volume: the
  // reading must show that, within the measure's bias at rest.
  for (const int n : {10, 12, 16}) {
    const double at_rest = mean_shape(n, 1.0).volume_error;
    const double spread = mean_shape(n, 1.01).volume_error;
    EXPECT_NEAR(spread - at_rest, 1.01 * 1.01 * 1.01 - 1, 1e-3) << n << " per edge";
  }
}

}  // namespace
}  // namespace ispg
