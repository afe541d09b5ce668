// The ghost pressure nodes of surface_ghost_nodes.hpp on the cube of cube_to_sphere.yaml
// (10 per edge, cell-centred): every outer particle gets one ghost half a spacing outside
// along its normal; the completed tables keep the original rows entry for entry before the
// ghosts; and with the ghosts carrying the field's values at their positions, the completed
// Laplacian table reproduces a quadratic field with its gradient and Laplacian, and the
// completed shape table a linear one with its gradient, at every particle, the outer ones
// (whose own supports are one-sided) included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "framework/discretization/discretization.hpp"
#include "framework/run/simulation.hpp"
#include "framework/shape/apply_shape_functions.hpp"
#include "physics/incompressible/laplacian_table.hpp"
#include "physics/incompressible/surface_ghost_nodes.hpp"
#include "tests/support/case_simulation.hpp"

namespace ispg {
namespace {

const std::string kCase = "tests/verification/cube_to_sphere.yaml";
constexpr double kHalfEdge = 0.5;

// f = 2 + b . x + x^T C x, its gradient and Laplacian.
const Vec3 kB(0.3, -1.1, 0.7);
Mat3 quadratic_part() {
  Mat3 C;
  C << 1.0, 0.2, -0.3, 0.2, -0.5, 0.4, -0.3, 0.4, 0.8;
  return C;
}
double field(const Vec3& x) { return 2 + kB.dot(x) + x.dot(quadratic_part() * x); }
Vec3 field_gradient(const Vec3& x) { return kB + 2 * quadratic_part() * x; }

TEST(SurfaceGhostNodes, CompletedTablesReproduceFieldsAtTheOuterParticles) {
  Communicator comm;
  const auto simulation = simulation_of_case(kCase, comm);
  Simulation& sim = *simulation;
  auto& ps = sim.particles();
  const int n = ps.num_owned();
  const double h = ps.spacing()[0];
  // The outer layer, with outward normals (faces, edges and corners: the normalised sum).
  std::vector<Vec3> normal(ps.num_local(), Vec3::Zero());
  std::vector<char> outer(n, 0);
  int outer_count = 0;
  for (int p = 0; p < n; ++p) {
    const Vec3& x = ps.position()[p];
    Vec3 sum = Vec3::Zero();
    for (int a = 0; a < 3; ++a)
      if (std::abs(x[a]) > kHalfEdge - h) sum[a] = x[a] > 0 ? 1.0 : -1.0;
    if (sum.squaredNorm() == 0) continue;
    outer[p] = 1;
    ++outer_count;
    normal[p] = sum.normalized();
    ps.flags()[p] |= kFreeSurface;
  }
  ASSERT_EQ(outer_count, 10 * 10 * 10 - 8 * 8 * 8);
  std::vector<char> interior(n);
  for (int p = 0; p < n; ++p) interior[p] = !outer[p];
  LaplacianTable table(true);
  const ShapeFunctionTable& lap = table.build(sim, interior);
  SurfaceGhostNodes ghosts(0.5);
  ghosts.build(sim, lap, normal);

  ASSERT_EQ(ghosts.num_ghosts(), outer_count);
  EXPECT_EQ(ghosts.global_count(), outer_count);
  std::vector<Vec3> ghost_position(ghosts.num_ghosts());
  for (int g = 0; g < ghosts.num_ghosts(); ++g) {
    const int J = ghosts.owner(g);
    EXPECT_TRUE(outer[J]);
    ghost_position[g] = ps.position()[J] + 0.5 * h * normal[J];
  }
  // The original rows come first, entry for entry.
  const ShapeFunctionTable& shape = sim.discretization().shape_functions(ps, 1);
  for (int p = 0; p < n; ++p) {
    ASSERT_GE(ghosts.laplacian().end(p) - ghosts.laplacian().begin(p), lap.end(p) - lap.begin(p));
    for (int k = lap.begin(p); k < lap.end(p); ++k)
      ASSERT_EQ(ghosts.laplacian().nodes[ghosts.laplacian().begin(p) + (k - lap.begin(p))], lap.nodes[k]);
    for (int k = shape.begin(p); k < shape.end(p); ++k)
      ASSERT_EQ(ghosts.shape().nodes[ghosts.shape().begin(p) + (k - shape.begin(p))], shape.nodes[k]);
  }

  // The quadratic field on particles and ghosts; the linear part of it for the shape table.
  std::vector<double> f(ps.num_local()), f_ghost(ghosts.num_ghosts()), l(ps.num_local()), l_ghost(ghosts.num_ghosts());
  for (int p = 0; p < ps.num_local(); ++p) {
    f[p] = field(ps.position()[p]);
    l[p] = 2 + kB.dot(ps.position()[p]);
  }
  for (int g = 0; g < ghosts.num_ghosts(); ++g) {
    f_ghost[g] = field(ghost_position[g]);
    l_ghost[g] = 2 + kB.dot(ghost_position[g]);
  }
  const std::vector<double> f_all = ghosts.extend(f, f_ghost), l_all = ghosts.extend(l, l_ghost);
  const double lap_exact = 2 * quadratic_part().trace();
  int completed_outer = 0;
  double worst_value = 0, worst_gradient = 0, worst_laplacian = 0, worst_linear = 0;
  for (int p = 0; p < n; ++p) {
    if (!ghosts.completed(p)) continue;
    completed_outer += outer[p];
    const Vec3& x = ps.position()[p];
    worst_value = std::max(worst_value, std::abs(interpolate(ghosts.laplacian(), p, f_all) - field(x)));
    worst_gradient =
        std::max(worst_gradient, (gradient(ghosts.laplacian(), p, f_all) - field_gradient(x)).norm() * h);
    worst_laplacian = std::max(worst_laplacian, std::abs(laplacian(ghosts.laplacian(), p, f_all) - lap_exact) * h * h);
    worst_linear = std::max(worst_linear, std::abs(interpolate(ghosts.shape(), p, l_all) - l[p]) +
                                              (gradient(ghosts.shape(), p, l_all) - kB).norm() * h);
  }
  // Every outer particle's rows completed (a box has no degenerate neighbourhood with its ghosts).
  EXPECT_EQ(completed_outer, outer_count);
  EXPECT_LT(worst_value, 1e-9);
  EXPECT_LT(worst_gradient, 1e-9);
  EXPECT_LT(worst_laplacian, 1e-8);
  EXPECT_LT(worst_linear, 1e-10);
}

}  // namespace
}  // namespace ispg
