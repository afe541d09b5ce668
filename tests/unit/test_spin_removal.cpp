// incompressible.conserve_angular_momentum (spin_removal.hpp) on tutorial 01's cube on its
// free-slip pad: given velocities with a rigid rotation about the pad's normal and random
// parts, remove_spin brings the angular momentum about the normal to the target and leaves
// the other two components alone, and what it subtracts is a rigid rotation about the
// normal through the centre of mass (tangential to the pad: no particle gets a velocity
// across it). Without walls it brings all three components to the target.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>
#include <vector>

#include "physics/incompressible/spin_removal.hpp"
#include "tests/support/case_simulation.hpp"

namespace ispg {
namespace {

struct Spun {
  std::vector<Vec3> before;
  Vec3 centre = Vec3::Zero();
};

// Velocities: omega_z e_z x (x - c) + a random part of size 0.1.
Spun spin_up(Simulation& sim, double omega_z) {
  auto& ps = sim.particles();
  const int n = ps.num_owned();
  Spun s;
  double volume = 0;
  for (int p = 0; p < n; ++p) {
    s.centre += ps.volume()[p] * ps.position()[p];
    volume += ps.volume()[p];
  }
  s.centre /= volume;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int p = 0; p < n; ++p) {
    ps.velocity()[p] = omega_z * Vec3::UnitZ().cross(ps.position()[p] - s.centre) + Vec3(u(rng), u(rng), u(rng));
    ps.smoothed_velocity()[p] = ps.velocity()[p];
  }
  s.before.assign(ps.velocity().begin(), ps.velocity().begin() + n);
  return s;
}

TEST(SpinRemoval, OnAFreeSlipPadOnlyTheAngularMomentumAboutItsNormalGoesToTheTarget) {
  Communicator comm;
  const auto simulation = simulation_of_case("tutorials/01_solder_cube_to_cap/case.yaml", comm);
  Simulation& sim = *simulation;
  const Mat3 axes = classified_walls(sim).free_rotation_axes();
  const Spun s = spin_up(sim, 0.5);
  const Vec3 L0 = angular_momentum(sim);
  ASSERT_GT(std::abs(L0.z()), 0.0);
  const Vec3 target(0, 0, 0.25 * L0.z());
  const double omega = remove_spin(sim, axes, target);
  const Vec3 L = angular_momentum(sim);
  const double scale = L0.norm();
  EXPECT_NEAR(L.z(), target.z(), 1e-12 * scale);
  EXPECT_NEAR(L.x(), L0.x(), 1e-12 * scale);
  EXPECT_NEAR(L.y(), L0.y(), 1e-12 * scale);
  // The change is -omega e_z x (x - c), the same omega for every particle, none along z.
  const auto& ps = sim.particles();
  EXPECT_GT(omega, 0.0);
  double fitted = 0;
  for (int p = 0; p < ps.num_owned(); ++p) {
    const Vec3 change = ps.velocity()[p] - s.before[p];
    const Vec3 arm = Vec3::UnitZ().cross(ps.position()[p] - s.centre);
    EXPECT_NEAR(change.z(), 0.0, 1e-14);
    if (arm.squaredNorm() > 1e-4) {
      const double rate = -change.dot(arm) / arm.squaredNorm();
      if (fitted == 0) fitted = rate;
      EXPECT_NEAR(rate, fitted, 1e-12 * std::abs(fitted));
      EXPECT_NEAR((change + rate * arm).norm(), 0.0, 1e-14);
    }
    EXPECT_EQ(ps.smoothed_velocity()[p], ps.velocity()[p]);
  }
  EXPECT_NEAR(std::abs(fitted), omega, 1e-12 * omega);
}

TEST(SpinRemoval, WithoutWallsEveryComponentGoesToTheTarget) {
  Communicator comm;
  const auto simulation = simulation_of_case("tutorials/01_solder_cube_to_cap/case.yaml", comm);
  Simulation& sim = *simulation;
  spin_up(sim, 0.5);
  const double scale = angular_momentum(sim).norm();
  remove_spin(sim, Mat3::Identity(), Vec3::Zero());
  EXPECT_LT(angular_momentum(sim).norm(), 1e-12 * scale);
}

}  // namespace
}  // namespace ispg
