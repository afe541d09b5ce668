// The volume constraint of physics/incompressible/volume_constraint.hpp on a box lattice
// whose moves shrink it: the adjusted moves leave the body surface enclosing the volume
// asked for (what it enclosed before, or a target, by the fraction asked for), and only
// the particles on the surface are moved, along the surface's normals.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "framework/parallel/communicator.hpp"
#include "geometry/surface/closed_surface_mesh.hpp"
#include "physics/incompressible/volume_constraint.hpp"

namespace ispg {
namespace {

constexpr double kH = 0.1;
constexpr int kN = 8;

std::vector<Vec3> lattice() {
  std::vector<Vec3> x;
  for (int k = 0; k < kN; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) x.push_back(kH * Vec3(i, j, k));
  return x;
}

// A move that shrinks the lattice by 1% about its centre, and the positions it leads to.
std::vector<Vec3> shrinking(const std::vector<Vec3>& x) {
  const Vec3 centre = Vec3::Constant(0.5 * (kN - 1) * kH);
  std::vector<Vec3> move(x.size());
  for (std::size_t p = 0; p < x.size(); ++p) move[p] = -0.01 * (x[p] - centre);
  return move;
}

std::vector<Vec3> moved(const std::vector<Vec3>& x, const std::vector<Vec3>& move) {
  std::vector<Vec3> y(x);
  for (std::size_t p = 0; p < x.size(); ++p) y[p] += move[p];
  return y;
}

TEST(VolumeConstraint, KeepsTheVolumeThroughTheMove) {
  Communicator comm;
  if (comm.size() > 1) GTEST_SKIP() << "one rank holds the whole lattice";
  const std::vector<Vec3> x = lattice();
  std::vector<Vec3> move = shrinking(x);
  const std::vector<Vec3> unadjusted = move;
  const VolumeConstraintReport report = constrain_surface_volume(comm, x, kH, 0.0, 0.0, move);
  ASSERT_TRUE(report.applied);
  const double side = (kN - 1) * kH;
  EXPECT_NEAR(report.volume, side * side * side, 1e-12);
  EXPECT_EQ(report.surface_points, kN * kN * kN - (kN - 2) * (kN - 2) * (kN - 2));
  // The volume after the adjusted move, on the surface built before it.
  const ClosedSurfaceMesh mesh = body_surface(x, kH);
  EXPECT_NEAR(enclosed_volume(mesh, moved(x, move)) / report.volume, 1.0, 1e-10);
  // About the 3% the shrinking took, over the surface: delta = 0.03 V / A = 0.03 side / 6.
  EXPECT_NEAR(report.offset / (0.03 * side / 6), 1.0, 0.1);
  for (std::size_t p = 0; p < x.size(); ++p) {
    const Vec3 change = move[p] - unadjusted[p];
    if (!mesh.on_surface[p]) {
      EXPECT_EQ(change.norm(), 0.0) << p;
    } else {
      EXPECT_NEAR((change - report.offset * mesh.normal[p]).norm(), 0.0, 1e-15) << p;
    }
  }
}

TEST(VolumeConstraint, ClosesTheAskedFractionOfTheGapToATarget) {
  Communicator comm;
  if (comm.size() > 1) GTEST_SKIP() << "one rank holds the whole lattice";
  const std::vector<Vec3> x = lattice();
  const double side = (kN - 1) * kH;
  const double before = side * side * side;
  const double target = 1.02 * before;
  for (double relaxation : {0.0, 0.1, 1.0}) {
    std::vector<Vec3> move = shrinking(x);
    const VolumeConstraintReport report = constrain_surface_volume(comm, x, kH, target, relaxation, move);
    ASSERT_TRUE(report.applied);
    const double after = enclosed_volume(body_surface(x, kH), moved(x, move));
    EXPECT_NEAR(after, before + relaxation * (target - before), 1e-10 * before) << relaxation;
  }
}

}  // namespace
}  // namespace ispg
