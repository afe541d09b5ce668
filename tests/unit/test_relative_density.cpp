// The relative number density of relative_density.hpp on lattices whose answer is known
// from the geometry: 1 inside a lattice of the reference spacing, the inverse cube of the
// stretch inside a stretched one, and near 1 beside a wall plane the lattice stops at
// (the wall's part of the support is added back).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "framework/neighbours/neighbour_search.hpp"
#include "framework/particles/particle_set.hpp"
#include "geometry/walls/plane_wall.hpp"
#include "geometry/walls/wall_set.hpp"
#include "physics/incompressible/relative_density.hpp"

namespace ispg {
namespace {

constexpr double kH = 0.1;
constexpr double kSupport = 2.1;

// A cell-centred n^3 lattice of spacing `stretch` h filling [0, n stretch h]^3; every
// particle has volume h^3 and spacing h.
ParticleSet lattice(int n, double stretch) {
  ParticleSet ps;
  ps.resize_owned(n * n * n);
  int p = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i, ++p) {
        ps.position()[p] = stretch * kH * Vec3(i + 0.5, j + 0.5, k + 0.5);
        ps.spacing()[p] = kH;
        ps.volume()[p] = kH * kH * kH;
      }
  return ps;
}

int index(int n, int i, int j, int k) { return i + n * (j + n * k); }

TEST(RelativeDensity, LatticeNumberDensityIsNearTheContinuumValue) {
  // The lattice sum of a kernel normalised over the ball tends to 1 as the radius grows.
  EXPECT_NEAR(lattice_number_density(2.1), 1.0, 0.05);
  EXPECT_NEAR(lattice_number_density(4.0), 1.0, 0.01);
}

TEST(RelativeDensity, OneInsideTheLatticeAndTheStretchCubedInsideAStretchedOne) {
  const int n = 9, centre = index(n, 4, 4, 4);
  for (double stretch : {1.0, 1.06}) {
    ParticleSet ps = lattice(n, stretch);
    NeighbourSearch search(SearchSupport::sphere(kSupport * kH));
    const std::vector<double> rho = relative_density(ps, search.build(ps), nullptr, kSupport);
    // Stretched, the kernel samples the lattice at other radii: the continuum value
    // 1 / stretch^3 holds to the lattice sum's own error.
    const double expected = 1.0 / (stretch * stretch * stretch);
    EXPECT_NEAR(rho[centre], expected, stretch == 1.0 ? 1e-12 : 0.02) << stretch;
  }
}

TEST(RelativeDensity, AWallPlaneFillsTheSupportItCuts) {
  // The lattice's bottom layer is h/2 above the plane z = 0: without the wall its
  // support is cut to 0.86; the wall's continuum part (0.18) overfills it to 1.04, as
  // the lattice's outer layer is denser than the continuum the correction assumes. The
  // second layer, the first with an interior row in a flow, is right to 1e-2.
  const int n = 9;
  ParticleSet ps = lattice(n, 1.0);
  NeighbourSearch search(SearchSupport::sphere(kSupport * kH));
  const NeighbourList list = search.build(ps);
  WallSet walls;
  WallProperties floor;
  floor.name = "floor";
  walls.add(std::make_unique<PlaneWall>("floor", Vec3::Zero(), Vec3(0, 0, 1)), floor);
  const std::vector<double> bare = relative_density(ps, list, nullptr, kSupport);
  const std::vector<double> walled = relative_density(ps, list, &walls, kSupport);
  const int bottom = index(n, 4, 4, 0), second = index(n, 4, 4, 1);
  EXPECT_LT(bare[bottom], 0.9);
  EXPECT_NEAR(walled[bottom], 1.0, 0.05);
  EXPECT_NEAR(walled[second], 1.0, 0.01);
  // Two layers up the plane is beyond the support: the wall adds nothing.
  EXPECT_DOUBLE_EQ(walled[index(n, 4, 4, 3)], bare[index(n, 4, 4, 3)]);
}

}  // namespace
}  // namespace ispg
