// walls.layer_settling (walls_module.hpp: first layer) on tutorial 01's cube, whose case sets
// 0.1: after keep_out a wall particle above layer_distance (0.5 spacings) has moved that
// fraction of its excess towards the pad, along the pad's normal only; particles at h/2 and
// particles that are not wall particles stay where they are.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/walls/walls_module.hpp"
#include "tests/support/case_simulation.hpp"

namespace ispg {
namespace {

TEST(LayerSettling, AWallParticleAboveHalfASpacingMovesTheCasesFractionOfTheExcessDown) {
  Communicator comm;
  const auto simulation = simulation_of_case("tutorials/01_solder_cube_to_cap/case.yaml", comm);
  Simulation& sim = *simulation;
  auto& ps = sim.particles();
  const WallsModule& walls = classified_walls(sim);
  const int n = ps.num_owned();
  const double h = ps.spacing()[0];
  // Lift one first-layer particle to 0.7 h (still a wall particle: contact_distance 0.75).
  int lifted = -1, resting = -1, interior = -1;
  for (int p = 0; p < n; ++p) {
    const bool wall = (ps.flags()[p] & kWallContact) != 0;
    if (wall && lifted < 0) lifted = p;
    else if (wall && resting < 0) resting = p;
    else if (!wall && interior < 0) interior = p;
  }
  ASSERT_GE(lifted, 0);
  ASSERT_GE(resting, 0);
  ASSERT_GE(interior, 0);
  ps.position()[lifted].z() = 0.7 * h;
  const std::vector<Vec3> before(ps.position().begin(), ps.position().begin() + n);
  walls.keep_out(ps, {});
  const double settled = 0.7 * h - 0.1 * (0.7 - 0.5) * h;
  EXPECT_NEAR(ps.position()[lifted].z(), settled, 1e-12 * h);
  EXPECT_DOUBLE_EQ(ps.position()[lifted].x(), before[lifted].x());
  EXPECT_DOUBLE_EQ(ps.position()[lifted].y(), before[lifted].y());
  EXPECT_NEAR((ps.position()[resting] - before[resting]).norm(), 0.0, 1e-15);
  EXPECT_NEAR((ps.position()[interior] - before[interior]).norm(), 0.0, 1e-15);
}

// layer_settling_surface: false (walls_module.hpp: receding contact lines): a lifted wall
// particle on the free surface stays where it is, one under the surface still settles.
TEST(LayerSettling, WithoutSurfaceSettlingAContactLineParticleStaysWhereItIs) {
  Communicator comm;
  const auto simulation = simulation_of_case("tutorials/01_solder_cube_to_cap/case.yaml", comm,
                                             {"modules.walls.layer_settling_surface=false"});
  Simulation& sim = *simulation;
  auto& ps = sim.particles();
  const WallsModule& walls = classified_walls(sim);
  const double h = ps.spacing()[0];
  int on_surface = -1, under_surface = -1;
  for (int p = 0; p < ps.num_owned(); ++p) {
    if (!(ps.flags()[p] & kWallContact)) continue;
    if (on_surface < 0) on_surface = p;
    else if (under_surface < 0) under_surface = p;
  }
  ASSERT_GE(under_surface, 0);
  ps.flags()[on_surface] |= kFreeSurface;
  ps.position()[on_surface].z() = 0.7 * h;
  ps.position()[under_surface].z() = 0.7 * h;
  walls.keep_out(ps, {});
  EXPECT_DOUBLE_EQ(ps.position()[on_surface].z(), 0.7 * h);
  EXPECT_NEAR(ps.position()[under_surface].z(), 0.7 * h - 0.1 * (0.7 - 0.5) * h, 1e-12 * h);
}

}  // namespace
}  // namespace ispg
