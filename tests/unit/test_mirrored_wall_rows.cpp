// The mirror-image wall rows of mirrored_wall_rows.hpp on the dam break's column (cell-centred
// particles beside a floor and a left wall, a corner between them): for a linear phi whose
// normal derivative on each wall is Eq. 26's, (rho / dt) n . v*, the images continue phi as
// the same linear field, so the row's Laplacian (folded coefficients plus the images'
// Neumann shift) must vanish; and a uniform v* has no divergence.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "framework/discretization/discretization.hpp"
#include "framework/run/simulation.hpp"
#include "physics/incompressible/laplacian_table.hpp"
#include "physics/incompressible/mirrored_wall_rows.hpp"
#include "physics/walls/walls_module.hpp"
#include "tests/support/case_simulation.hpp"

namespace ispg {
namespace {

const std::string kCase = "tests/verification/dam_break.yaml";

void check_linear_fields(bool quadratic) {
  Communicator comm;
  const auto simulation = simulation_of_case(kCase, comm);
  Simulation& sim = *simulation;
  auto& ps = sim.particles();
  const WallsModule& walls = classified_walls(sim);
  const int n = ps.num_owned();
  std::vector<char> interior(n), rows(n);
  for (int p = 0; p < n; ++p) {
    rows[p] = (ps.flags()[p] & kWallContact) != 0;
    interior[p] = !rows[p];
  }
  LaplacianTable table(quadratic);
  const ShapeFunctionTable& lap = table.build(sim, interior);
  MirroredWallRows mirrored;
  mirrored.build(sim, lap, rows, walls);

  // phi = c . x + 3 with (rho / dt) v* = c everywhere: grad phi = (rho / dt) v* on every wall.
  const Vec3 c(0.7, -0.4, 1.3);
  std::vector<Vec3> v_star(ps.num_local(), c);  // in units rho / dt = 1
  int checked = 0, corner = 0;
  double worst_laplacian = 0, worst_divergence = 0;
  for (int p = 0; p < n; ++p) {
    if (!mirrored.has_row(p)) continue;
    double lap_phi = 0;
    for (int k = lap.begin(p); k < lap.end(p); ++k) lap_phi += mirrored.laplacian(k) * (c.dot(ps.position()[lap.nodes[k]]) + 3);
    const double h = ps.spacing()[p];
    // The row: lap phi(folded) = (rho / dt) (div v* + neumann shift); both sides scaled by h^2 / (|c| h).
    worst_laplacian = std::max(worst_laplacian, std::abs(lap_phi - mirrored.neumann_shift(p, v_star)) * h / c.norm());
    worst_divergence = std::max(worst_divergence, std::abs(mirrored.velocity_gradient(p, v_star).trace()) * h / c.norm());
    ++checked;
    const Vec3& x = ps.position()[p];
    if (x.x() < 2.2 * h && x.z() < 2.2 * h) ++corner;
  }
  EXPECT_GT(checked, 50);
  EXPECT_GT(corner, 0);  // rows with images across both walls were among them
  EXPECT_LT(worst_laplacian, 1e-8);
  EXPECT_LT(worst_divergence, 1e-10);
}

TEST(MirroredWallRows, LinearPhiWithTheWallsNeumannDataHasNoLaplacianQuadraticBasis) { check_linear_fields(true); }

TEST(MirroredWallRows, LinearPhiWithTheWallsNeumannDataHasNoLaplacianLinearBasis) { check_linear_fields(false); }

}  // namespace
}  // namespace ispg
