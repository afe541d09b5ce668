// Scene blocks: the stretch of a filled shape keeps what a deformed-drop test relies on, and
// the initial velocity field is the block's drift plus its gradient about the shape's centre.
#include <gtest/gtest.h>

#include <Teuchos_Array.hpp>

#include <cmath>
#include <vector>

#include "framework/core/constants.hpp"
#include "framework/core/error.hpp"
#include "framework/scene/block_generator.hpp"

namespace ispg {
namespace {

Teuchos::Array<double> array(const Vec3& v) { return Teuchos::Array<double>(std::vector<double>{v.x(), v.y(), v.z()}); }

Teuchos::ParameterList sphere_block(double spacing, const Vec3& stretch) {
  Teuchos::ParameterList b;
  declare_block_parameters(b);
  b.set("shape", std::string("sphere"));
  b.set("center", array(Vec3(1.0, -2.0, 0.5)));
  b.set("radius", 0.5);
  b.set("spacing", spacing);
  b.set("stretch", array(stretch));
  return b;
}

}  // namespace

TEST(BlockGenerator, VolumePreservingStretchMakesTheSpheroid) {
  const double s = 1.05, h = 0.05;
  const Vec3 factors(1 / std::sqrt(s), 1 / std::sqrt(s), s);
  const auto round = generate_block(sphere_block(h, Vec3::Ones()), "drop");
  const auto stretched = generate_block(sphere_block(h, factors), "drop");
  ASSERT_EQ(round.size(), stretched.size());
  const Vec3 c(1.0, -2.0, 0.5);
  double v_round = 0, v_stretched = 0, q = 0;
  for (std::size_t i = 0; i < round.size(); ++i) {
    // Each point moves by the affine map about the centre; volume and spacing keep det = 1.
    const Vec3 expected = c + factors.cwiseProduct(round[i].position - c);
    EXPECT_NEAR((stretched[i].position - expected).norm(), 0.0, 1e-14);
    EXPECT_NEAR(stretched[i].volume, h * h * h, 1e-16);
    EXPECT_NEAR(stretched[i].spacing, h, 1e-15);
    v_round += round[i].volume;
    v_stretched += stretched[i].volume;
    const Vec3 d = stretched[i].position - c;
    q += stretched[i].volume * 0.5 * (3 * d.z() * d.z() - d.squaredNorm());
  }
  EXPECT_NEAR(v_stretched, v_round, 1e-12);
  // The quadrupole of a spheroid of semi-axes R / sqrt(s), R / sqrt(s), R s is
  // (4 pi R^5 / 15) (s^2 - 1 / s): the lattice reproduces it to its discretization error.
  const double R = 0.5;
  const double spheroid = 4 * kPi * std::pow(R, 5) / 15 * (s * s - 1 / s);
  EXPECT_NEAR(q / spheroid, 1.0, 0.02);
}

TEST(BlockGenerator, StretchScalesVolumesAndSpacing) {
  const auto points = generate_block(sphere_block(0.1, Vec3(2.0, 1.0, 1.0)), "drop");
  ASSERT_FALSE(points.empty());
  EXPECT_NEAR(points[0].volume, 2e-3, 1e-15);
  EXPECT_NEAR(points[0].spacing, 0.1 * std::cbrt(2.0), 1e-15);
}

TEST(BlockGenerator, NonPositiveStretchIsAnError) {
  EXPECT_THROW(generate_block(sphere_block(0.1, Vec3(1.0, 0.0, 1.0)), "drop"), Error);
}

TEST(BlockGenerator, InitialVelocityIsTheBlockVelocityPlusTheGradientAboutTheCentre) {
  // The l = 2 potential flow c (-x, -y, 2z) about the sphere's centre, on top of a drift.
  Teuchos::ParameterList b = sphere_block(0.1, Vec3::Ones());
  const double c = 0.19;
  b.set("velocity", array(Vec3(0.5, 0.0, -1.0)));
  b.set("velocity_gradient", Teuchos::Array<double>(std::vector<double>{-c, 0, 0, 0, -c, 0, 0, 0, 2 * c}));
  const Vec3 centre(1.0, -2.0, 0.5), d(0.1, -0.2, 0.3);
  const Vec3 v = initial_velocity(b, centre + d);
  EXPECT_NEAR((v - Vec3(0.5 - c * d.x(), -c * d.y(), -1.0 + 2 * c * d.z())).norm(), 0.0, 1e-15);
  EXPECT_NEAR((initial_velocity(b, centre) - Vec3(0.5, 0.0, -1.0)).norm(), 0.0, 1e-15);
  // A box's centre is its middle; rows of G act on the offset's components.
  Teuchos::ParameterList box;
  declare_block_parameters(box);
  box.set("min", array(Vec3(0, 0, 0)));
  box.set("max", array(Vec3(2, 4, 6)));
  box.set("velocity_gradient", Teuchos::Array<double>(std::vector<double>{0, 1, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_NEAR((initial_velocity(box, Vec3(1, 5, 3)) - Vec3(3, 0, 0)).norm(), 0.0, 1e-15);
}

}  // namespace ispg
