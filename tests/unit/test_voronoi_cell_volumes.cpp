// The Voronoi cell volumes of geometry/cells/voronoi_cell_volumes.hpp on point sets whose
// answer is known from the geometry: h^3 inside a cubic lattice; a moved point changes its
// own cell and its neighbours' but not the space they fill together; hull points, and
// cells reaching beyond the extent asked for, are reported unbounded; the facets give the
// derivatives of a cell's volume by its own point and by those across them, as central
// differences of the volumes do.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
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

TEST(VoronoiCellVolumes, FacetsGiveTheVolumeDerivatives) {
  std::vector<Vec3> x = lattice();
  // A jittered lattice (a fixed pseudo-random pattern up to 0.2 spacings).
  std::uint64_t state = 12345;
  const auto next = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(state >> 11) / double(1ULL << 53) * 2 - 1;
  };
  for (Vec3& p : x) p += 0.2 * kH * Vec3(next(), next(), next());
  const int count = static_cast<int>(x.size());
  std::vector<std::vector<VoronoiFacet>> facets;
  const std::vector<double> v = voronoi_cell_volumes(x, count, 2 * kH, &facets);
  const int i = index(3, 3, 3);
  ASSERT_GT(v[i], 0);
  ASSERT_GE(facets[i].size(), 8u);
  double area = 0;
  for (const VoronoiFacet& f : facets[i]) area += f.area * (x[f.across] - x[i]).norm() / 6;
  EXPECT_NEAR(area, v[i], 1e-15);  // the pyramids make up the cell
  // d v_i / d x_k by central differences, k = i and every point across a facet.
  const double step = 1e-6 * kH;
  const auto derivative = [&](int k) {
    Vec3 g;
    for (int c = 0; c < 3; ++c) {
      std::vector<Vec3> y = x;
      y[k][c] += step;
      const double up = voronoi_cell_volumes(y, count, 2 * kH)[i];
      y[k][c] -= 2 * step;
      g[c] = (up - voronoi_cell_volumes(y, count, 2 * kH)[i]) / (2 * step);
    }
    return g;
  };
  Vec3 own = Vec3::Zero();
  for (const VoronoiFacet& f : facets[i]) {
    const double d = (x[f.across] - x[i]).norm();
    own += f.area / d * (f.centroid - x[i]);
    const Vec3 across = f.area / d * (x[f.across] - f.centroid);
    EXPECT_LT((derivative(f.across) - across).norm(), 1e-6 * kH * kH) << "across " << f.across;
  }
  EXPECT_LT((derivative(i) - own).norm(), 1e-6 * kH * kH);
  EXPECT_GT(own.norm(), 1e-3 * kH * kH);  // the jitter makes it non-zero
}

}  // namespace
}  // namespace ispg
