// The surface-particle layer's curvature relative to a smooth surface (layer_curvature.hpp)
// against -lap eta of a known height field.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "framework/core/constants.hpp"
#include "geometry/surface/layer_curvature.hpp"
#include "geometry/walls/plane_wall.hpp"

namespace ispg {
namespace {

struct Layer {
  std::vector<Vec3> x, normal;
  std::vector<double> offset;
  std::vector<char> valid;
};

// A square lattice in the plane z = 0 (normal +z); a particle raised by eta(x) is eta
// closer to the smooth surface above it, so its offset is d0 - eta.
template <class Height>
Layer plane_layer(double h, int half_width, Height eta, int first_column) {
  Layer l;
  for (int i = first_column; i <= half_width; ++i)
    for (int j = -half_width; j <= half_width; ++j) {
      const Vec3 x(i * h, j * h, 0.0);
      l.x.push_back(x + eta(x) * Vec3::UnitZ());
      l.normal.push_back(Vec3::UnitZ());
      l.offset.push_back(0.5 * h - eta(x));
      l.valid.push_back(1);
    }
  return l;
}

template <class Height>
Layer plane_layer(double h, int half_width, Height eta) {
  return plane_layer(h, half_width, eta, -half_width);
}

TEST(LayerCurvature, FlatLayerHasNone) {
  const double h = 0.1;
  const Layer l = plane_layer(h, 6, [](const Vec3&) { return 0.0; });
  const auto k = layer_curvature(l.x, l.normal, l.offset, l.valid, static_cast<int>(l.x.size()), 2.1 * h);
  for (double v : k) EXPECT_NEAR(v, 0.0, 1e-12);
}

TEST(LayerCurvature, CosineHeightGivesMinusItsLaplacian) {
  // eta = A cos(k x): -lap eta = A k^2 cos(k x). Wavelength 16 spacings.
  const double h = 0.1, A = 0.01, k = 2 * kPi / (16 * h);
  const auto eta = [&](const Vec3& x) { return A * std::cos(k * x.x()); };
  const Layer l = plane_layer(h, 12, eta);
  const auto kappa = layer_curvature(l.x, l.normal, l.offset, l.valid, static_cast<int>(l.x.size()), 2.1 * h);
  double worst = 0;
  for (std::size_t p = 0; p < l.x.size(); ++p) {
    const Vec3& x = l.x[p];
    if (std::abs(x.x()) > 9.5 * h || std::abs(x.y()) > 9.5 * h) continue;  // full neighbourhoods only
    worst = std::max(worst, std::abs(kappa[p] - A * k * k * std::cos(k * x.x())));
  }
  // The mean over the lattice neighbours is second-order: (k h)^2 / 12-ish relative error.
  EXPECT_LT(worst, 0.05 * A * k * k);
}

TEST(LayerCurvature, RaisedParticleIsPushedBackAndLoneOneIsLeftAlone) {
  const double h = 0.1;
  const auto bump = [&](const Vec3& x) { return x.norm() < 1e-9 ? 0.2 * h : 0.0; };
  Layer l = plane_layer(h, 4, bump);
  const int centre = static_cast<int>(l.x.size()) / 2;
  ASSERT_NEAR(l.x[centre].x(), 0.0, 1e-12);
  const auto k = layer_curvature(l.x, l.normal, l.offset, l.valid, static_cast<int>(l.x.size()), 2.1 * h);
  EXPECT_GT(k[centre], 0.0);      // a higher pressure there
  EXPECT_LT(k[centre + 1], 0.0);  // its neighbour sees a dip relative to it
  const auto alone = layer_curvature({Vec3::Zero()}, {Vec3::UnitZ()}, {0.05}, {1}, 1, 2.1 * h);
  EXPECT_EQ(alone[0], 0.0);
}

TEST(LayerCurvature, SlopeFreeFormReadsTheCosineLikeTheMean) {
  const double h = 0.1, A = 0.01, k = 2 * kPi / (16 * h);
  const auto eta = [&](const Vec3& x) { return A * std::cos(k * x.x()); };
  const Layer l = plane_layer(h, 12, eta);
  const auto kappa = layer_curvature(l.x, l.normal, l.offset, l.valid, static_cast<int>(l.x.size()), 2.1 * h,
                                     LayerCurvatureForm::slope_free);
  double worst = 0;
  for (std::size_t p = 0; p < l.x.size(); ++p) {
    const Vec3& x = l.x[p];
    if (std::abs(x.x()) > 9.5 * h || std::abs(x.y()) > 9.5 * h) continue;
    worst = std::max(worst, std::abs(kappa[p] - A * k * k * std::cos(k * x.x())));
  }
  EXPECT_LT(worst, 0.05 * A * k * k);
}

TEST(LayerCurvature, ALimitHoldsAFarRaisedParticleAndLeavesAGentleLayer) {
  const double h = 0.1, limit = 0.05 * h;
  const auto bump = [&](const Vec3& x) { return x.norm() < 1e-9 ? 0.2 * h : 0.0; };
  const Layer raised = plane_layer(h, 4, bump);
  const int centre = static_cast<int>(raised.x.size()) / 2;
  const int n = static_cast<int>(raised.x.size());
  for (LayerCurvatureForm form : {LayerCurvatureForm::mean, LayerCurvatureForm::slope_free}) {
    const auto free = layer_curvature(raised.x, raised.normal, raised.offset, raised.valid, n, 2.1 * h, form);
    const auto held = layer_curvature(raised.x, raised.normal, raised.offset, raised.valid, n, 2.1 * h, form, limit);
    EXPECT_GT(held[centre], 0.0);
    EXPECT_LT(held[centre], 0.5 * free[centre]);  // 0.2 h out, held to what 0.05 h reads
  }
  // A cosine layer whose particles stand at most 0.01 h out of their neighbours' mean.
  const double A = 0.01 * h, k = 2 * kPi / (16 * h);
  const Layer gentle = plane_layer(h, 12, [&](const Vec3& x) { return A * std::cos(k * x.x()); });
  const int m = static_cast<int>(gentle.x.size());
  const auto free = layer_curvature(gentle.x, gentle.normal, gentle.offset, gentle.valid, m, 2.1 * h);
  const auto held = layer_curvature(gentle.x, gentle.normal, gentle.offset, gentle.valid, m, 2.1 * h,
                                    LayerCurvatureForm::mean, limit);
  for (int p = 0; p < m; ++p) EXPECT_EQ(held[p], free[p]);
}

// A layer that ends at x = 0 (as it does at a wall): the particles of the first columns see
// their neighbours on one side only.
TEST(LayerCurvature, SlopeFreeFormDoesNotReadASlopeAsCurvatureWhereTheLayerEnds) {
  const double h = 0.1, slope = 0.05;
  const auto tilt = [&](const Vec3& x) { return slope * x.x(); };  // a plane: no curvature
  const Layer l = plane_layer(h, 6, tilt, 0);
  const int n = static_cast<int>(l.x.size());
  const auto mean = layer_curvature(l.x, l.normal, l.offset, l.valid, n, 2.1 * h, LayerCurvatureForm::mean);
  const auto fit = layer_curvature(l.x, l.normal, l.offset, l.valid, n, 2.1 * h, LayerCurvatureForm::slope_free);
  double mean_at_edge = 0, worst_fit = 0;
  for (int p = 0; p < n; ++p) {
    worst_fit = std::max(worst_fit, std::abs(fit[p]));
    if (std::abs(l.x[p].x()) < 1e-9 && std::abs(l.x[p].y()) < 4.5 * h) mean_at_edge = std::max(mean_at_edge, std::abs(mean[p]));
  }
  // The mean reads -4 slope <rho_x> / <rho^2>, about the slope over a spacing.
  EXPECT_GT(mean_at_edge, 0.5 * slope / h);
  EXPECT_LT(worst_fit, 1e-9 * slope / h);
}

TEST(LayerCurvature, SlopeFreeFormReadsAParaboloidExactlyAtTheLayersEnd) {
  // eta = b |x - x0|^2 about a point off the lattice: -lap eta = -4 b everywhere.
  const double h = 0.1, b = 0.3;
  const Vec3 x0(-0.37 * h, 0.21 * h, 0.0);
  const auto bowl = [&](const Vec3& x) { return b * (x - x0).squaredNorm(); };
  const Layer l = plane_layer(h, 5, bowl, 0);
  const int n = static_cast<int>(l.x.size());
  const auto fit = layer_curvature(l.x, l.normal, l.offset, l.valid, n, 2.1 * h, LayerCurvatureForm::slope_free);
  // Away from the strip's corners, whose three main neighbours (a quarter disc) do not fix g
  // and c apart (the point is left at 0 there).
  for (int p = 0; p < n; ++p)
    if (std::abs(l.x[p].y()) < 4.5 * h) {
      EXPECT_NEAR(fit[p], -4 * b, 1e-9) << "at " << l.x[p].transpose();
    }
}

TEST(LayerCurvature, SlopeFreeFormLeavesAParticleWhoseNeighboursAreOnALine) {
  const double h = 0.1;
  std::vector<Vec3> x, normal;
  std::vector<double> offset;
  for (int i = 0; i < 5; ++i) {
    x.emplace_back(i * h, 0.0, 0.0);
    normal.push_back(Vec3::UnitZ());
    offset.push_back(0.05 + 0.01 * i * i);
  }
  const auto fit = layer_curvature(x, normal, offset, std::vector<char>(5, 1), 5, 2.1 * h,
                                   LayerCurvatureForm::slope_free);
  for (double v : fit) EXPECT_EQ(v, 0.0);
}

// The layer ends at a wall across it (the plane x = -h / 2, liquid on x > -h / 2); a bowl
// eta = b |x - x_w|^2 centred on the wall is even about it, so its mirror image continues it
// exactly, and the mean then reads -4 b at the layer's end as it does inside.
TEST(LayerCurvature, WallImagesCompleteTheLayerWhereItMeetsAWall) {
  const double h = 0.1, b = 0.3;
  const Vec3 centre(-0.5 * h, 0.0, 0.0);
  const auto bowl = [&](const Vec3& x) { return b * (x - centre).squaredNorm(); };
  Layer l = plane_layer(h, 8, bowl, 0);
  for (Vec3& x : l.x) x.z() = 0;  // the smooth surface bends, the particles stay in the plane:
                                  // the weights are then symmetric about each particle
  const int n = static_cast<int>(l.x.size());
  const auto ended = layer_curvature(l.x, l.normal, l.offset, l.valid, n, 2.1 * h);
  const PlaneWall wall("wall", centre, Vec3::UnitX());
  append_layer_wall_images(l.x, l.normal, l.offset, l.valid, {&wall}, 2.1 * h);
  EXPECT_GT(static_cast<int>(l.x.size()), n);
  const auto completed = layer_curvature(l.x, l.normal, l.offset, l.valid, n, 2.1 * h);
  double worst_ended = 0, worst_completed = 0;
  for (int p = 0; p < n; ++p) {
    if (l.x[p].x() > 2.5 * h || std::abs(l.x[p].y()) > 5.5 * h) continue;  // the columns at the wall
    worst_ended = std::max(worst_ended, std::abs(ended[p] + 4 * b));
    worst_completed = std::max(worst_completed, std::abs(completed[p] + 4 * b));
  }
  // The mean over a lattice of a quadratic is exact where the neighbourhood is symmetric.
  EXPECT_LT(worst_completed, 1e-9);
  EXPECT_GT(worst_ended, 0.1 * 4 * b);
}

}  // namespace
}  // namespace ispg
