// walls.layer_settling (walls_module.hpp: first layer) on tutorial 01's cube, whose case sets
// 0.1: after keep_out a wall particle above layer_distance (0.5 spacings) has moved that
// fraction of its excess towards the pad, along the pad's normal only; particles at h/2 and
// particles that are not wall particles stay where they are. walls.layer_gap_filling (gaps of
// the first layer), which the case sets to 0.1 too: a second-layer particle whose
// first-layer particle below has moved aside is marked and comes down; on the full lattice
// none is, nor with the option at 0.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "framework/discretization/discretization.hpp"

#include "physics/walls/walls_module.hpp"
#include "tests/support/case_simulation.hpp"

namespace ispg {
namespace {

// Tutorial 01's cube (with `overrides`), its particles classified against the pad.
struct CubeOnPad {
  explicit CubeOnPad(const std::vector<std::string>& overrides = {})
      : simulation(simulation_of_case("tutorials/01_solder_cube_to_cap/case.yaml", comm, overrides)),
        ps(simulation->particles()),
        walls(classified_walls(*simulation)),
        h(ps.spacing()[0]) {}
  const NeighbourList& neighbours() const { return simulation->discretization().neighbours(); }
  Communicator comm;
  std::unique_ptr<Simulation> simulation;
  ParticleSet& ps;
  const WallsModule& walls;
  double h;
};

TEST(LayerSettling, AWallParticleAboveHalfASpacingMovesTheCasesFractionOfTheExcessDown) {
  CubeOnPad cube;
  auto& ps = cube.ps;
  const WallsModule& walls = cube.walls;
  const double h = cube.h;
  // Lift one first-layer particle to 0.7 h (still a wall particle: contact_distance 0.75).
  int lifted = -1, resting = -1, interior = -1;
  for (int p = 0; p < ps.num_owned(); ++p) {
    const bool wall = (ps.flags()[p] & kWallContact) != 0;
    if (wall && lifted < 0) lifted = p;
    else if (wall && resting < 0) resting = p;
    else if (!wall && interior < 0) interior = p;
  }
  ASSERT_GE(lifted, 0);
  ASSERT_GE(resting, 0);
  ASSERT_GE(interior, 0);
  ps.position()[lifted].z() = 0.7 * h;
  const std::vector<Vec3> before(ps.position().begin(), ps.position().begin() + ps.num_owned());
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
  CubeOnPad cube({"modules.walls.layer_settling_surface=false"});
  auto& ps = cube.ps;
  const WallsModule& walls = cube.walls;
  const double h = cube.h;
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

// The owned particle nearest x, or -1.
int nearest_particle(const ParticleSet& ps, const Vec3& x) {
  int best = -1;
  for (int p = 0; p < ps.num_owned(); ++p)
    if (best < 0 || (ps.position()[p] - x).norm() < (ps.position()[best] - x).norm()) best = p;
  return best;
}

int count_marked(const ParticleSet& ps) {
  int marked = 0;
  for (int p = 0; p < ps.num_owned(); ++p) marked += (ps.flags()[p] & kLayerGapAbove) != 0;
  return marked;
}

TEST(LayerGapFilling, OnlyTheParticleAboveAGapIsMarkedAndItComesDownTheCasesFraction) {
  CubeOnPad cube;
  auto& ps = cube.ps;
  const double h = cube.h;
  // The cube's middle column: the lattice's first two layers at h/2 and 3h/2.
  const int below = nearest_particle(ps, Vec3(0, 0, 0.5 * h));
  const int above = nearest_particle(ps, Vec3(0, 0, 1.5 * h));
  ASSERT_NEAR(ps.position()[above].z(), 1.5 * h, 1e-12);
  ASSERT_TRUE(ps.flags()[below] & kWallContact);
  ASSERT_FALSE(ps.flags()[above] & kWallContact);
  cube.walls.mark_layer_gaps(ps, cube.neighbours());
  EXPECT_EQ(count_marked(ps), 0) << "a full first layer has no gap";
  // Move the particle below aside by 0.8 spacings (beyond layer_gap_radius 0.75 from the
  // column, 0.2 from its neighbour's), leaving a hole under `above` only.
  ps.position()[below].x() += 0.8 * h;
  cube.walls.mark_layer_gaps(ps, cube.neighbours());
  EXPECT_EQ(count_marked(ps), 1);
  EXPECT_TRUE(ps.flags()[above] & kLayerGapAbove);
  const Vec3 before = ps.position()[above];
  cube.walls.keep_out(ps, {});
  EXPECT_NEAR(ps.position()[above].z(), 1.5 * h - 0.1 * (1.5 - 0.5) * h, 1e-12 * h);
  EXPECT_DOUBLE_EQ(ps.position()[above].x(), before.x());
  EXPECT_DOUBLE_EQ(ps.position()[above].y(), before.y());
}

TEST(LayerGapFilling, WithoutItNothingIsMarked) {
  CubeOnPad cube({"modules.walls.layer_gap_filling=0"});
  auto& ps = cube.ps;
  const WallsModule& walls = cube.walls;
  const double h = cube.h;
  ps.position()[nearest_particle(ps, Vec3(0, 0, 0.5 * h))].x() += 0.8 * h;
  walls.mark_layer_gaps(ps, cube.neighbours());
  EXPECT_EQ(count_marked(ps), 0);
}

}  // namespace
}  // namespace ispg
