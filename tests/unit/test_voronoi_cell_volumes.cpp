// The Voronoi cell volumes of geometry/cells/voronoi_cell_volumes.hpp on point sets whose
// answer is known from the geometry: h^3 inside a cubic lattice; a moved point changes its
// own cell and its neighbours' but not the space they fill together; hull points, and
// cells reaching beyond the extent asked for, are reported unbounded.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/cells/voronoi_cell_volumes.hpp"

namespace ispg {
namespace {

constexpr double kH = 0.1;
constexpr int kN = 7;

int index(int i, int j, int k) { return i + kN * (j + kN * k); }

std::vector<Vec3> lattice() {
  std::vector<Vec3> x;
  for (int k = 0; k < kN; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) x.push_back(kH * Vec3(i, j, k));
  return x;
}

TEST(VoronoiCellVolumes, LatticeInteriorCellsAreSpacingCubed) {
  const std::vector<Vec3> x = lattice();
  const std::vector<double> v = voronoi_cell_volumes(x, static_cast<int>(x.size()), 2 * kH);
  int interior = 0;
  for (int k = 0; k < kN; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        const bool hull = i == 0 || j == 0 || k == 0 || i == kN - 1 || j == kN - 1 || k == kN - 1;
        const double cell = v[index(i, j, k)];
        if (hull) {
          EXPECT_LT(cell, 0) << i << " " << j << " " << k;
        } else {
          EXPECT_NEAR(cell / (kH * kH * kH), 1.0, 1e-9) << i << " " << j << " " << k;
          ++interior;
        }
      }
  EXPECT_EQ(interior, (kN - 2) * (kN - 2) * (kN - 2));
}

TEST(VoronoiCellVolumes, MovedPointKeepsTheSpaceItsNeighbourhoodFills) {
  std::vector<Vec3> x = lattice();
  const int c = index(3, 3, 3);
  x[c] += kH * Vec3(0.2, -0.15, 0.1);
  const std::vector<double> v = voronoi_cell_volumes(x, static_cast<int>(x.size()), 2 * kH);
  // The moved point's cell borders only the 26 around it, so the 27 cells still fill the
  // 3 x 3 x 3 block of the lattice's cells.
  double block = 0;
  for (int k = 2; k <= 4; ++k)
    for (int j = 2; j <= 4; ++j)
      for (int i = 2; i <= 4; ++i) {
        ASSERT_GT(v[index(i, j, k)], 0);
        block += v[index(i, j, k)];
      }
  EXPECT_NEAR(block / (27 * kH * kH * kH), 1.0, 1e-9);
  EXPECT_GT(std::abs(v[c] / (kH * kH * kH) - 1.0), 1e-3);  // its own cell did change
}

TEST(VoronoiCellVolumes, CellsReachingBeyondTheExtentAreUnbounded) {
  std::vector<Vec3> x = lattice();
  // Remove a point: its neighbours' cells grow into the hole, up to a spacing away.
  const int hole = index(3, 3, 3);
  x.erase(x.begin() + hole);
  const int beside = index(4, 3, 3) - 1;  // the point after the hole moved down by one
  const std::vector<double> wide = voronoi_cell_volumes(x, static_cast<int>(x.size()), 2 * kH);
  ASSERT_GT(wide[beside], kH * kH * kH);
  // A lattice cell reaches sqrt(3) / 2 = 0.87 spacings; the cells beside the hole reach
  // its centre, a spacing away.
  const std::vector<double> tight = voronoi_cell_volumes(x, static_cast<int>(x.size()), 0.95 * kH);
  EXPECT_LT(tight[beside], 0);
  EXPECT_NEAR(tight[index(1, 1, 1)] / (kH * kH * kH), 1.0, 1e-9);
  // Only the first `count` points are measured; the others still shape their cells.
  const std::vector<double> first = voronoi_cell_volumes(x, beside + 1, 2 * kH);
  ASSERT_EQ(first.size(), static_cast<std::size_t>(beside + 1));
  EXPECT_DOUBLE_EQ(first[beside], wide[beside]);
}

}  // namespace
}  // namespace ispg
