// The measure of module cap_shape_reference on drops whose shape is known: spherical caps
// cut from a cubic lattice whose layers sit half a spacing above the pad (the tutorial's
// placement), each particle the cell it stands for. One lattice cap has a staircase surface
// whose top lies anywhere within a layer of the true one, so its height is off by up to half
// a spacing either way; the measure's bias is the mean over caps of volumes from 0.9 to 1.1
// and lattice offsets along the pad, against the sphere each was cut from.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "framework/core/constants.hpp"
#include "geometry/walls/plane_wall.hpp"
#include "physics/verification/cap_shape_measure.hpp"

namespace ispg {
namespace {

struct Bias {
  double height = 0, width = 0, angle = 0, volume = 0;  ///< mean relative errors; angle in degrees
};

Bias mean_errors(double theta_deg, int per_edge, bool correction) {
  const double theta = theta_deg * kPi / 180, h = 1.0 / per_edge, c = std::cos(theta);
  const PlaneWall pad("pad", Vec3::Zero(), Vec3::UnitZ());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> offset(-0.5 * h, 0.5 * h);
  const int samples = 16;
  Bias b;
  for (int s = 0; s < samples; ++s) {
    // Heights over one spacing above the unit-volume cap's: the top layer's staircase
    // takes every position within the layer once.
    const double height = spherical_cap(1.0, theta).height + h * (s + 0.5) / samples;
    const double R = height / (1 - c), zc = -R * c;
    const SphericalCap exact = spherical_cap(kPi * R * R * R * (2 - 3 * c + c * c * c) / 3, theta);
    const double ox = offset(rng), oy = offset(rng);
    std::vector<Vec3> x;
    const int n = static_cast<int>(std::ceil(R / h)) + 2;
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j)
        for (int k = 0; k <= 2 * n; ++k) {
          const Vec3 p(i * h + ox, j * h + oy, (k + 0.5) * h);
          if ((p - Vec3(0, 0, zc)).norm() < R) x.push_back(p);
        }
    const std::vector<double> v(x.size(), h * h * h);
    // A new measure each time: the rays' brackets are for one drop moving slowly.
    const CapShapeMeasure measure(CapShapeSettings{4.0, 400, correction});
    const CapShape shape = measure.measure(x, v, h, pad, theta);
    b.height += (shape.height / exact.height - 1) / samples;
    b.width += (shape.width / exact.width - 1) / samples;
    b.angle += (shape.contact_angle * 180 / kPi - theta_deg) / samples;
    b.volume += (shape.level_set_volume / (kPi * R * R * R * (2 - 3 * c + c * c * c) / 3) - 1) / samples;

  }
  std::printf("%5.0f deg %2d per edge, shrinkage correction %-3s: height %+.2f%%  width %+.2f%%  angle %+.2f deg, "
              "level-set volume %+.2f%%\n",
              theta_deg, per_edge, correction ? "on" : "off", 100 * b.height, 100 * b.width, b.angle, 100 * b.volume);
  return b;
}

// The tutorial's resolution. Uncorrected, the level set lies 1.2-1.5% low at every angle
// (the smoothing's shrinkage, cap_shape_measure.hpp); the correction must bring height and
// width within 0.5% and the angle within half a degree, well inside the 1% the caps are
// held to.
TEST(CapShapeMeasure, LatticeCapsAt11PerEdge) {
  for (double angle : {60.0, 90.0, 120.0, 150.0}) {
    const Bias off = mean_errors(angle, 11, false);
    EXPECT_LT(off.height, -0.01) << angle << " degrees: the uncorrected level set should lie low";
    const Bias on = mean_errors(angle, 11, true);
    EXPECT_LT(std::abs(on.height), 0.005) << angle << " degrees";
    EXPECT_LT(std::abs(on.width), 0.005) << angle << " degrees";
    EXPECT_LT(std::abs(on.angle), 0.5) << angle << " degrees";
  }
}

// The resolution study's finer lattices (tutorial 01 at 16 and 21 per edge): the measure
// must not lend the caps an error that does not fall with the spacing.
TEST(CapShapeMeasure, LatticeCapsAt16And21PerEdge) {
  for (int per_edge : {16, 21})
    for (double angle : {60.0, 90.0, 120.0}) {
      const Bias on = mean_errors(angle, per_edge, true);
      EXPECT_LT(std::abs(on.height), 0.005) << angle << " degrees, " << per_edge << " per edge";
      EXPECT_LT(std::abs(on.width), 0.005) << angle << " degrees, " << per_edge << " per edge";
      EXPECT_LT(std::abs(on.angle), 0.5) << angle << " degrees, " << per_edge << " per edge";
    }
}

}  // namespace
}  // namespace ispg
