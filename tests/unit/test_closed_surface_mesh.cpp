// The body surface of geometry/surface/closed_surface_mesh.hpp on point sets whose answers
// are known: a box lattice (its surface goes through its outer points, its volume is the
// box's exactly, its normals on the faces are the faces'), a jittered lattice (the volume
// rate against the volume's change under a finite motion, and none under a rigid rotation),
// and degenerate inputs.
#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "geometry/surface/closed_surface_mesh.hpp"

namespace ispg {
namespace {

constexpr double kH = 0.1;

std::vector<Vec3> box_lattice(int nx, int ny, int nz) {
  std::vector<Vec3> x;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) x.push_back(kH * Vec3(i, j, k) + Vec3(0.3, -0.2, 0.1));
  return x;
}

std::vector<Vec3> jittered(std::vector<Vec3> x, double amplitude, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (Vec3& p : x) p += amplitude * kH * Vec3(uniform(generator), uniform(generator), uniform(generator));
  return x;
}

TEST(ClosedSurfaceMesh, BoxLatticeSurfaceIsTheBoxThroughItsOuterPoints) {
  for (const auto& n : std::vector<std::array<int, 3>>{{5, 6, 7}, {10, 10, 10}, {12, 12, 12}}) {
    const std::vector<Vec3> x = box_lattice(n[0], n[1], n[2]);
    const ClosedSurfaceMesh mesh = body_surface(x, 1.0 * kH);
    const double exact = (n[0] - 1) * kH * (n[1] - 1) * kH * (n[2] - 1) * kH;
    EXPECT_NEAR(enclosed_volume(mesh, x) / exact, 1.0, 1e-12) << n[0] << " " << n[1] << " " << n[2];
    int p = 0;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i, ++p) {
          const bool outer = i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1;
          ASSERT_EQ(bool(mesh.on_surface[p]), outer) << i << " " << j << " " << k;
          // Inside a face (not on an edge), the normal is the face's.
          const int faces = (i == 0 || i == n[0] - 1) + (j == 0 || j == n[1] - 1) + (k == 0 || k == n[2] - 1);
          if (faces == 1 && k == n[2] - 1) {
            EXPECT_NEAR((mesh.normal[p] - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
          }
          if (faces == 1 && i == 0) {
            EXPECT_NEAR((mesh.normal[p] - Vec3(-1, 0, 0)).norm(), 0.0, 1e-12);
          }
        }
  }
}

TEST(ClosedSurfaceMesh, JitteredLatticeKeepsItsOuterPointsAndAboutItsVolume) {
  // A 0.05-spacing jitter moves the outer points by at most 0.05 h: the box of side L
  // gains or loses at most 6 L^2 (0.05 h) of volume, and every outer point stays outer.
  const int n = 10;
  const std::vector<Vec3> x = jittered(box_lattice(n, n, n), 0.05, 3);
  const ClosedSurfaceMesh mesh = body_surface(x, 1.0 * kH);
  const double side = (n - 1) * kH;
  EXPECT_NEAR(enclosed_volume(mesh, x) / (side * side * side), 1.0, 6 * 0.05 * kH / side);
  int outer = 0, on = 0;
  for (int p = 0; p < n * n * n; ++p) {
    const int i = p % n, j = (p / n) % n, k = p / (n * n);
    const bool is_outer = i == 0 || j == 0 || k == 0 || i == n - 1 || j == n - 1 || k == n - 1;
    outer += is_outer;
    on += is_outer && mesh.on_surface[p];
    EXPECT_FALSE(!is_outer && mesh.on_surface[p]) << i << " " << j << " " << k;
  }
  EXPECT_EQ(on, outer);
}

TEST(ClosedSurfaceMesh, VolumeRateIsTheVolumeFluxOfTheMotion) {
  const std::vector<Vec3> x = jittered(box_lattice(8, 8, 8), 0.05, 5);
  const ClosedSurfaceMesh mesh = body_surface(x, 1.0 * kH);
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Vec3> u(x.size());
  for (Vec3& v : u) v = Vec3(uniform(generator), uniform(generator), uniform(generator));
  // V(x + s u) is a cubic in s: the central difference is the rate plus s^2 times its cubic term.
  const double s = 1e-5;
  std::vector<Vec3> plus(x), minus(x);
  for (std::size_t i = 0; i < x.size(); ++i) {
    plus[i] += s * u[i];
    minus[i] -= s * u[i];
  }
  const double difference = (enclosed_volume(mesh, plus) - enclosed_volume(mesh, minus)) / (2 * s);
  EXPECT_NEAR(volume_rate(mesh, x, u), difference, 1e-9);
  // The unit normals at unit speed: the rate is below the area, 6 (0.7)^2, as the normals
  // on the edges and corners lean across the faces, by at most their strips' share.
  const double area = 6 * 0.7 * 0.7;
  EXPECT_LT(volume_rate(mesh, x, mesh.normal), area);
  EXPECT_GT(volume_rate(mesh, x, mesh.normal), (1 - 4.0 / 7.0 * (1 - std::sqrt(0.5))) * area);
  // A rigid rotation moves no volume.
  const Vec3 omega(0.3, -1.1, 0.7);
  for (std::size_t i = 0; i < x.size(); ++i) u[i] = omega.cross(x[i]);
  EXPECT_NEAR(volume_rate(mesh, x, u), 0.0, 1e-12);
}

TEST(ClosedSurfaceMesh, DegenerateInputsGiveAnEmptyMesh) {
  const std::vector<Vec3> few{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  EXPECT_TRUE(body_surface(few, 1.0).triangles.empty());
  std::vector<Vec3> plane;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) plane.push_back(kH * Vec3(i, j, 0));
  const ClosedSurfaceMesh mesh = body_surface(plane, 1.0 * kH);
  EXPECT_TRUE(mesh.triangles.empty());
  EXPECT_EQ(enclosed_volume(mesh, plane), 0.0);
}

}  // namespace
}  // namespace ispg
