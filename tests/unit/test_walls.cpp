// Wall geometry: signed distances, closest points and fluid-side normals of planes, box
// containers and box obstacles against closed-form references; WallSet::project_out keeps
// points at a minimum distance from every wall; the case-file factory reports bad input
// naming the wall and the key.
#include <gtest/gtest.h>

#include <Teuchos_Array.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "framework/core/error.hpp"
#include "framework/params/case_file.hpp"
#include "framework/params/declare.hpp"
#include "framework/params/validate.hpp"
#include "geometry/cells/voronoi_cell_volumes.hpp"
#include "geometry/walls/box_obstacle_wall.hpp"
#include "geometry/walls/box_wall.hpp"
#include "geometry/walls/plane_wall.hpp"
#include "geometry/walls/wall_parameters.hpp"
#include "geometry/walls/wall_set.hpp"

namespace ispg {
namespace {

constexpr double kTol = 1e-12;

Vec3 random_point(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return Vec3(u(rng), u(rng), u(rng));
}

// Euclidean distance from x to the closed box [lo, hi] (0 inside), from its definition.
double distance_to_box(const Vec3& x, const Vec3& lo, const Vec3& hi) {
  double s = 0;
  for (int d = 0; d < 3; ++d) {
    const double g = std::max({lo[d] - x[d], 0.0, x[d] - hi[d]});
    s += g * g;
  }
  return std::sqrt(s);
}

// Distance from an inside point to the nearest face of [lo, hi].
double distance_to_nearest_face(const Vec3& x, const Vec3& lo, const Vec3& hi) {
  return std::min((x - lo).minCoeff(), (hi - x).minCoeff());
}

bool on_box_surface(const Vec3& c, const Vec3& lo, const Vec3& hi) {
  bool on_face = false;
  for (int d = 0; d < 3; ++d) {
    if (c[d] < lo[d] - kTol || c[d] > hi[d] + kTol) return false;
    if (std::abs(c[d] - lo[d]) < kTol || std::abs(c[d] - hi[d]) < kTol) on_face = true;
  }
  return on_face;
}

// The invariants every wall query must satisfy: n_w is a unit vector, x = closest + d n_w,
// and a small step from the closest point along n_w enters the fluid.
void expect_consistent(const Wall& wall, const Vec3& x) {
  const WallPointQuery q = wall.query(x);
  EXPECT_NEAR(q.normal.norm(), 1.0, kTol) << wall.name() << " at " << x.transpose();
  EXPECT_LT((q.closest_point + q.signed_distance * q.normal - x).norm(), 1e-12)
      << wall.name() << " at " << x.transpose();
  EXPECT_GT(wall.signed_distance(q.closest_point + 1e-6 * q.normal), 0.0)
      << wall.name() << " at " << x.transpose();
  EXPECT_LT(wall.signed_distance(q.closest_point - 1e-6 * q.normal), 0.0)
      << wall.name() << " at " << x.transpose();
}

TEST(PlaneWall, DistanceClosestPointAndNormalMatchTheFormula) {
  const Vec3 p(0.3, -0.2, 0.5);
  const Vec3 n(1.0, 2.0, -2.0);  // length 3, normalised by the wall
  const Vec3 unit = n / 3.0;
  const PlaneWall wall("slope", p, n);
  EXPECT_EQ(wall.name(), "slope");
  std::mt19937_64 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 x = random_point(rng, -2, 2);
    const double d = (x - p).dot(n) / 3.0;
    EXPECT_NEAR(wall.signed_distance(x), d, kTol);
    EXPECT_LT((wall.closest_point(x) - (x - d * unit)).norm(), kTol);
    EXPECT_NEAR((wall.closest_point(x) - p).dot(unit), 0.0, kTol);  // on the plane
    EXPECT_LT((wall.normal(x) - unit).norm(), kTol);
    expect_consistent(wall, x);
  }
  // The fluid is where the normal points.
  EXPECT_NEAR(wall.signed_distance(p + 0.25 * unit), 0.25, kTol);
  EXPECT_NEAR(wall.signed_distance(p - 0.25 * unit), -0.25, kTol);
}

TEST(PlaneWall, BoundingBoxIsFlatOnlyAlongAnAxisNormal) {
  const PlaneWall floor("floor", Vec3(0, 0, 0.1), Vec3(0, 0, 5));
  const BoundingBox b = floor.bounding_box();
  EXPECT_DOUBLE_EQ(b.lower.z(), 0.1);
  EXPECT_DOUBLE_EQ(b.upper.z(), 0.1);
  EXPECT_TRUE(std::isinf(b.lower.x()) && std::isinf(b.upper.y()));
  const BoundingBox tilted = PlaneWall("tilted", Vec3::Zero(), Vec3(0, 1, 1)).bounding_box();
  EXPECT_TRUE(std::isinf(tilted.lower.z()) && std::isinf(tilted.upper.x()));
}

TEST(PlaneWall, ZeroNormalIsAnInputErrorNamingWallAndKey) {
  try {
    PlaneWall("floor", Vec3::Zero(), Vec3::Zero());
    FAIL() << "no error for a zero normal";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'floor'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'normal'"), std::string::npos) << msg;
  }
}

TEST(BoxWall, InsidePointsAreAtTheNearestFaceDistance) {
  const Vec3 lo(-1, 0, 2), hi(2, 0.5, 3);
  const BoxWall tank("tank", lo, hi);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 x = lo + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(hi - lo);
    const double d = distance_to_nearest_face(x, lo, hi);
    const WallPointQuery q = tank.query(x);
    EXPECT_NEAR(q.signed_distance, d, kTol);
    EXPECT_NEAR((q.closest_point - x).norm(), d, kTol);
    EXPECT_TRUE(on_box_surface(q.closest_point, lo, hi)) << q.closest_point.transpose();
    // The normal is an inward axis direction.
    EXPECT_NEAR(q.normal.cwiseAbs().maxCoeff(), 1.0, kTol);
    EXPECT_TRUE(((q.closest_point + 1e-6 * q.normal).array() > lo.array()).all() &&
                ((q.closest_point + 1e-6 * q.normal).array() < hi.array()).all());
    expect_consistent(tank, x);
  }
}

TEST(BoxWall, NearACornerTheNearestFaceWins) {
  const Vec3 lo(0, 0, 0), hi(1, 2, 3);
  const BoxWall tank("tank", lo, hi);
  // Near the lower corner, nearest to the y face.
  const Vec3 a(0.03, 0.01, 0.02);
  EXPECT_NEAR(tank.signed_distance(a), 0.01, kTol);
  EXPECT_LT((tank.closest_point(a) - Vec3(0.03, 0.0, 0.02)).norm(), kTol);
  EXPECT_LT((tank.normal(a) - Vec3(0, 1, 0)).norm(), kTol);
  // Near the upper corner, nearest to the z face.
  const Vec3 b(1 - 0.2, 2 - 0.3, 3 - 0.1);
  EXPECT_NEAR(tank.signed_distance(b), 0.1, kTol);
  EXPECT_LT((tank.closest_point(b) - Vec3(0.8, 1.7, 3.0)).norm(), kTol);
  EXPECT_LT((tank.normal(b) - Vec3(0, 0, -1)).norm(), kTol);
  // On the diagonal (a tie) the lowest axis wins, as documented.
  const Vec3 c(0.05, 0.05, 0.05);
  EXPECT_LT((tank.normal(c) - Vec3(1, 0, 0)).norm(), kTol);
  // On an edge: distance 0.
  EXPECT_NEAR(tank.signed_distance(Vec3(1, 2, 1.5)), 0.0, kTol);
}

TEST(BoxWall, OutsidePointsHaveNegativeEuclideanDistance) {
  const Vec3 lo(0, 0, 0), hi(1, 1, 1);
  const BoxWall tank("tank", lo, hi);
  // Beyond the upper corner: the corner is the closest point.
  const Vec3 off(0.3, 0.4, 1.2);
  const Vec3 x = hi + off;
  EXPECT_NEAR(tank.signed_distance(x), -off.norm(), kTol);
  EXPECT_LT((tank.closest_point(x) - hi).norm(), kTol);
  EXPECT_LT((tank.normal(x) + off / off.norm()).norm(), kTol);
  std::mt19937_64 rng(13);
  int outside = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 y = random_point(rng, -1, 2);
    const double gap = distance_to_box(y, lo, hi);
    if (gap == 0.0) continue;
    ++outside;
    EXPECT_NEAR(tank.signed_distance(y), -gap, kTol);
    EXPECT_LT((tank.closest_point(y) - y.cwiseMax(lo).cwiseMin(hi)).norm(), kTol);
    expect_consistent(tank, y);
  }
  EXPECT_GT(outside, 1000);
}

TEST(BoxWall, MinNotBelowMaxIsAnInputErrorNamingWallAndKeys) {
  try {
    BoxWall("tank", Vec3(0, 0, 0), Vec3(1, 0, 1));
    FAIL() << "no error for min >= max";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'tank'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'min'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'max'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("y axis"), std::string::npos) << msg;
  }
  EXPECT_THROW(BoxObstacleWall("block", Vec3(0, 0, 2), Vec3(1, 1, 1)), InputError);
}

TEST(BoxObstacleWall, OutsideCornerRegionsAreAtTheExactDistanceToTheCorner) {
  const Vec3 lo(0.2, 0.3, 0.4), hi(0.6, 0.9, 0.5);
  const BoxObstacleWall block("block", lo, hi);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.01, 0.5);
  for (int corner = 0; corner < 8; ++corner) {
    Vec3 c, dir;
    for (int d = 0; d < 3; ++d) {
      const bool up = (corner >> d) & 1;
      c[d] = up ? hi[d] : lo[d];
      dir[d] = up ? 1.0 : -1.0;
    }
    for (int i = 0; i < 50; ++i) {
      const Vec3 off = Vec3(u(rng), u(rng), u(rng)).cwiseProduct(dir);
      const Vec3 x = c + off;
      const WallPointQuery q = block.query(x);
      EXPECT_NEAR(q.signed_distance, off.norm(), kTol);
      EXPECT_LT((q.closest_point - c).norm(), kTol);
      EXPECT_LT((q.normal - off / off.norm()).norm(), kTol);
      expect_consistent(block, x);
    }
  }
}

TEST(BoxObstacleWall, RandomPointsMatchTheBoxDistanceAndInsideIsNegative) {
  const Vec3 lo(0.2, 0.3, 0.4), hi(0.6, 0.9, 0.5);
  const BoxObstacleWall block("block", lo, hi);
  std::mt19937_64 rng(19);
  int inside = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 x = random_point(rng, 0, 1);
    const double gap = distance_to_box(x, lo, hi);
    const WallPointQuery q = block.query(x);
    if (gap > 0) {
      EXPECT_NEAR(q.signed_distance, gap, kTol);
      EXPECT_LT((q.closest_point - x.cwiseMax(lo).cwiseMin(hi)).norm(), kTol);
    } else {
      ++inside;
      EXPECT_NEAR(q.signed_distance, -distance_to_nearest_face(x, lo, hi), kTol);
      EXPECT_LT(q.signed_distance, 0.0);
      EXPECT_TRUE(on_box_surface(q.closest_point, lo, hi));
    }
    expect_consistent(block, x);
  }
  EXPECT_GT(inside, 20);
}

TEST(BoxObstacleWall, OnAFaceTheNormalIsTheFaceNormal) {
  const BoxObstacleWall block("block", Vec3(0, 0, 0), Vec3(1, 1, 1));
  const Vec3 top(0.3, 0.6, 1.0);
  EXPECT_NEAR(block.signed_distance(top), 0.0, kTol);
  EXPECT_LT((block.normal(top) - Vec3(0, 0, 1)).norm(), kTol);
  const Vec3 side(0.0, 0.5, 0.4);
  EXPECT_LT((block.normal(side) - Vec3(-1, 0, 0)).norm(), kTol);
  // Just inside the top face: leave through it.
  EXPECT_NEAR(block.signed_distance(Vec3(0.5, 0.5, 0.99)), -0.01, kTol);
  EXPECT_LT((block.normal(Vec3(0.5, 0.5, 0.99)) - Vec3(0, 0, 1)).norm(), kTol);
}

// A box container, a sloping floor and a floating block, with gaps wider than 2 * 0.05.
WallSet three_walls() {
  WallSet set;
  set.add(std::make_unique<BoxWall>("tank", Vec3(0, 0, 0), Vec3(1, 1, 1)),
          {"tank", WallBoundaryCondition::no_slip, 90.0});
  set.add(std::make_unique<PlaneWall>("slope", Vec3(0, 0, 0.2), Vec3(-0.3, 0, 1)),
          {"slope", WallBoundaryCondition::free_slip, 60.0});
  set.add(std::make_unique<BoxObstacleWall>("block", Vec3(0.3, 0.3, 0.6), Vec3(0.6, 0.7, 0.8)),
          {"block", WallBoundaryCondition::no_slip, 120.0});
  return set;
}

TEST(WallSet, NearestWallIsTheSmallestSignedDistance) {
  const WallSet set = three_walls();
  ASSERT_EQ(set.size(), 3u);
  EXPECT_EQ(set.find("slope"), 1u);
  EXPECT_EQ(set.find("nothing"), WallSet::npos);
  // Above the block, nearer to it than to the tank's lid.
  const NearestWall a = set.nearest(Vec3(0.45, 0.5, 0.85));
  EXPECT_EQ(a.index, 2u);
  EXPECT_NEAR(a.signed_distance, 0.05, kTol);
  // Near the tank's y = 1 wall.
  const NearestWall b = set.nearest(Vec3(0.1, 0.98, 0.9));
  EXPECT_EQ(b.index, 0u);
  EXPECT_NEAR(b.signed_distance, 0.02, kTol);
  // Below the slope (z < 0.2 + 0.3 x): the slope, negatively.
  const Vec3 c(0.5, 0.5, 0.3);
  const NearestWall n = set.nearest(c);
  EXPECT_EQ(n.index, 1u);
  EXPECT_NEAR(n.signed_distance, (0.3 - 0.2 - 0.3 * 0.5) / std::sqrt(1.09), kTol);
  EXPECT_EQ(WallSet().nearest(c).index, WallSet::npos);
}

TEST(WallSet, FreeSlipTranslationsAndRotationAxesAreThoseNoWallActsAlongOrAbout) {
  // A free-slip plane leaves the two directions along it; a second plane across the first
  // leaves their common line; a no-slip wall or a bounded one leaves none.
  const Vec3 n = Vec3(0.3, -0.2, 1.0).normalized();
  WallSet pad;
  pad.add(std::make_unique<PlaneWall>("pad", Vec3::Zero(), n), {"pad", WallBoundaryCondition::free_slip, 60.0});
  EXPECT_LT((pad.free_slip_translations() - (Mat3::Identity() - n * n.transpose())).norm(), 1e-12);

  WallSet channel;  // the dam break's floor and end walls: free along y only
  channel.add(std::make_unique<PlaneWall>("floor", Vec3::Zero(), Vec3::UnitZ()),
              {"floor", WallBoundaryCondition::free_slip, 90.0});
  channel.add(std::make_unique<PlaneWall>("left", Vec3::Zero(), Vec3::UnitX()),
              {"left", WallBoundaryCondition::free_slip, 90.0});
  channel.add(std::make_unique<PlaneWall>("right", Vec3(6, 0, 0), -Vec3::UnitX()),
              {"right", WallBoundaryCondition::free_slip, 90.0});
  EXPECT_LT((channel.free_slip_translations() - Vec3::UnitY() * Vec3::UnitY().transpose()).norm(), 1e-12);

  WallSet sticky;
  sticky.add(std::make_unique<PlaneWall>("pad", Vec3::Zero(), n), {"pad", WallBoundaryCondition::no_slip, 60.0});
  EXPECT_EQ(sticky.free_slip_translations(), Mat3::Zero());
  WallSet tank;
  tank.add(std::make_unique<BoxWall>("tank", Vec3::Zero(), Vec3::Ones()),
           {"tank", WallBoundaryCondition::free_slip, 90.0});
  EXPECT_EQ(tank.free_slip_translations(), Mat3::Zero());
  EXPECT_EQ(WallSet().free_slip_translations(), Mat3::Identity());

  // Rotations: about the normal of a free-slip plane (and of parallel planes), about none
  // where planes cross or a wall has no slip, about every axis without walls.
  EXPECT_LT((pad.free_slip_rotation_axes() - n * n.transpose()).norm(), 1e-12);
  WallSet gap;  // a drop squeezed between a pad and a parallel chip
  gap.add(std::make_unique<PlaneWall>("pad", Vec3::Zero(), Vec3::UnitZ()),
          {"pad", WallBoundaryCondition::free_slip, 60.0});
  gap.add(std::make_unique<PlaneWall>("chip", Vec3(0, 0, 1), -Vec3::UnitZ()),
          {"chip", WallBoundaryCondition::free_slip, 90.0});
  EXPECT_LT((gap.free_slip_rotation_axes() - Vec3::UnitZ() * Vec3::UnitZ().transpose()).norm(), 1e-12);
  EXPECT_LT(channel.free_slip_rotation_axes().norm(), 1e-12);
  EXPECT_EQ(sticky.free_slip_rotation_axes(), Mat3::Zero());
  EXPECT_EQ(tank.free_slip_rotation_axes(), Mat3::Zero());
  EXPECT_EQ(WallSet().free_slip_rotation_axes(), Mat3::Identity());
}

TEST(WallSet, ProjectOutLeavesEveryPointAtTheMinimumDistanceOfEveryWall) {
  const WallSet set = three_walls();
  const double min_distance = 0.05;
  std::mt19937_64 rng(23);
  int moved = 0, kept = 0;
  for (int i = 0; i < 10000; ++i) {
    const Vec3 x = random_point(rng, -0.2, 1.2);
    bool far_enough = true;
    for (std::size_t w = 0; w < set.size(); ++w)
      far_enough = far_enough && set.wall(w).signed_distance(x) >= min_distance;
    const Vec3 p = set.project_out(x, min_distance);
    for (std::size_t w = 0; w < set.size(); ++w)
      ASSERT_GE(set.wall(w).signed_distance(p), min_distance - 1e-12)
          << "wall " << set.wall(w).name() << ", start " << x.transpose() << ", end "
          << p.transpose();
    if (far_enough) {
      ++kept;
      ASSERT_EQ(p, x) << "moved a point that was far enough: " << x.transpose();
    } else {
      ++moved;
    }
  }
  // Both kinds of point were exercised.
  EXPECT_GT(moved, 3000);
  EXPECT_GT(kept, 1000);
}

TEST(WallSet, ProjectOutMovesAlongTheNormalToExactlyTheMinimumDistance) {
  WallSet set;
  set.add(std::make_unique<PlaneWall>("floor", Vec3::Zero(), Vec3(0, 0, 1)), {"floor"});
  const Vec3 p = set.project_out(Vec3(0.3, 0.4, -0.7), 0.1);
  EXPECT_LT((p - Vec3(0.3, 0.4, 0.1)).norm(), kTol);
  // A container corner from outside ends at min_distance from all three faces.
  WallSet tank;
  tank.add(std::make_unique<BoxWall>("tank", Vec3::Zero(), Vec3::Ones()), {"tank"});
  const Vec3 q = tank.project_out(Vec3(1.5, 1.2, 1.1), 0.1);
  EXPECT_LT((q - Vec3(0.9, 0.9, 0.9)).norm(), 1e-12) << q.transpose();
}

TEST(WallSet, ProjectOutReportsAGapTooNarrowForTheMinimumDistance) {
  WallSet set;
  set.add(std::make_unique<BoxWall>("slot", Vec3(0, 0, 0), Vec3(1, 0.1, 1)), {"slot"});
  try {
    set.project_out(Vec3(0.5, 0.05, 0.5), 0.06);
    FAIL() << "no error for a slot narrower than 2 * min_distance";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'slot'"), std::string::npos) << e.what();
  }
}

TEST(WallSet, AddRejectsDuplicateNamesAndBadContactAngles) {
  WallSet set;
  set.add(std::make_unique<PlaneWall>("floor", Vec3::Zero(), Vec3(0, 0, 1)), {"floor"});
  EXPECT_THROW(set.add(std::make_unique<PlaneWall>("floor", Vec3::Zero(), Vec3(0, 0, 1)), {"floor"}),
               InputError);
  EXPECT_THROW(set.add(std::make_unique<PlaneWall>("lid", Vec3::Zero(), Vec3(0, 0, -1)), {"top"}),
               InputError);
  EXPECT_THROW(set.add(std::make_unique<PlaneWall>("lid", Vec3::Zero(), Vec3(0, 0, -1)),
                       {"lid", WallBoundaryCondition::no_slip, 179.0}),
               InputError);
  EXPECT_EQ(set.size(), 1u);
}

// The valid list of a section of user-named walls.
Teuchos::ParameterList valid_walls() {
  Teuchos::ParameterList valid;
  declare_wall_parameters(params::add_named_sections(valid, "walls", "the walls"));
  return valid;
}

// The message of the InputError that reading `yaml` raises ("" if none).
std::string wall_input_error(const std::string& yaml) {
  try {
    auto input = params::read_case_string(yaml, "walls.yaml");
    params::validate_and_fill(input, valid_walls(), {"walls.yaml", ""});
    make_wall_set(input.sublist("walls"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WallParameters, FactoryBuildsEachTypeWithItsProperties) {
  auto input = params::read_case_string(
      "walls:\n"
      "  tank: {type: box, min: [0, 0, 0], max: [2, 1, 1], boundary: free_slip}\n"
      "  slope: {type: plane, point: [0, 0, 0.5], normal: [0, -1, 1], contact_angle: 30}\n"
      "  block: {type: box_obstacle, min: [0.5, 0.2, 0.2], max: [1, 0.4, 0.4]}\n",
      "walls.yaml");
  params::validate_and_fill(input, valid_walls(), {"walls.yaml", ""});
  const WallSet set = make_wall_set(input.sublist("walls"));
  ASSERT_EQ(set.size(), 3u);
  const std::size_t tank = set.find("tank"), slope = set.find("slope"), block = set.find("block");
  ASSERT_NE(tank, WallSet::npos);
  ASSERT_NE(slope, WallSet::npos);
  ASSERT_NE(block, WallSet::npos);
  EXPECT_EQ(set.properties(tank).boundary, WallBoundaryCondition::free_slip);
  EXPECT_DOUBLE_EQ(set.properties(tank).contact_angle_deg, 90.0);  // the default
  EXPECT_EQ(set.properties(slope).boundary, WallBoundaryCondition::no_slip);
  EXPECT_DOUBLE_EQ(set.properties(slope).contact_angle_deg, 30.0);
  const Vec3 x(1.5, 0.9, 0.8);
  EXPECT_NEAR(set.wall(tank).signed_distance(x), 0.1, kTol);
  EXPECT_NEAR(set.wall(slope).signed_distance(x), (0.8 - 0.5 - 0.9) / std::sqrt(2.0), kTol);
  EXPECT_NEAR(set.wall(block).signed_distance(x),
              distance_to_box(x, Vec3(0.5, 0.2, 0.2), Vec3(1, 0.4, 0.4)), kTol);
}

TEST(WallParameters, ErrorsNameTheWallAndTheKey) {
  const auto zero_normal = wall_input_error("walls:\n  floor: {type: plane, normal: [0, 0, 0]}\n");
  EXPECT_NE(zero_normal.find("'floor'"), std::string::npos) << zero_normal;
  EXPECT_NE(zero_normal.find("'normal'"), std::string::npos) << zero_normal;

  const auto flat_box =
      wall_input_error("walls:\n  tank: {type: box, min: [0, 0, 1], max: [1, 1, 1]}\n");
  EXPECT_NE(flat_box.find("'tank'"), std::string::npos) << flat_box;
  EXPECT_NE(flat_box.find("'min'"), std::string::npos) << flat_box;
  EXPECT_NE(flat_box.find("z axis"), std::string::npos) << flat_box;

  const auto inverted =
      wall_input_error("walls:\n  block: {type: box_obstacle, min: [2, 0, 0], max: [1, 1, 1]}\n");
  EXPECT_NE(inverted.find("'block'"), std::string::npos) << inverted;

  // Caught by validation against the declared keys.
  const auto angle = wall_input_error("walls:\n  lid: {type: plane, contact_angle: 178}\n");
  EXPECT_NE(angle.find("lid"), std::string::npos) << angle;
  EXPECT_NE(angle.find("contact_angle"), std::string::npos) << angle;
  const auto condition = wall_input_error("walls:\n  lid: {boundary: sticky}\n");
  EXPECT_NE(condition.find("boundary"), std::string::npos) << condition;
  const auto type = wall_input_error("walls:\n  lid: {type: sphere}\n");
  EXPECT_NE(type.find("type"), std::string::npos) << type;

  EXPECT_EQ(wall_input_error("walls:\n  floor: {type: plane, normal: [0, 0, 2]}\n"), "");
}

TEST(WallParameters, UnvalidatedPropertiesAreStillChecked) {
  Teuchos::ParameterList w;
  declare_wall_parameters(w);
  w.set("contact_angle", 2.0);
  try {
    make_wall_properties(w, "lid");
    FAIL() << "no error for a contact angle of 2 degrees";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'lid'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'contact_angle'"), std::string::npos) << msg;
  }
  w.set("contact_angle", 45.0);
  w.set("boundary", std::string("free_slip"));
  EXPECT_EQ(make_wall_properties(w, "lid").boundary, WallBoundaryCondition::free_slip);
}

TEST(WallSet, MirrorImagesCutTheVoronoiCellsAtTheWalls) {
  // A cell-centred lattice in the corner of a floor and a side wall: with the images, the
  // cells of the layers on the walls end at the walls and hold h^3 like the others; without
  // them they are unbounded. (No wall along y: the lattice's ends there stay unbounded.)
  WallSet set;
  set.add(std::make_unique<PlaneWall>("floor", Vec3::Zero(), Vec3::UnitZ()),
          {"floor", WallBoundaryCondition::free_slip, 90.0});
  set.add(std::make_unique<PlaneWall>("side", Vec3::Zero(), Vec3::UnitX()),
          {"side", WallBoundaryCondition::free_slip, 90.0});
  constexpr int kN = 6;
  constexpr double kH = 0.1;
  std::vector<Vec3> points;
  for (int k = 0; k < kN; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) points.push_back(kH * Vec3(i + 0.5, j + 0.5, k + 0.5));
  const int count = static_cast<int>(points.size());
  const std::vector<double> alone = voronoi_cell_volumes(points, count, 2 * kH);
  set.append_mirror_images(points, points.size(), 2 * kH, 0.25 * kH);
  // Images of the two layers within 2h of each wall: 2 layers of 36 per wall.
  EXPECT_EQ(points.size(), static_cast<std::size_t>(count + 2 * 2 * kN * kN));
  const std::vector<double> cut = voronoi_cell_volumes(points, count, 2 * kH);
  int checked = 0;
  for (int k = 0; k < kN - 1; ++k)
    for (int j = 1; j < kN - 1; ++j)
      for (int i = 0; i < kN - 1; ++i) {
        const int p = i + kN * (j + kN * k);
        EXPECT_NEAR(cut[p] / (kH * kH * kH), 1.0, 1e-9) << i << " " << j << " " << k;
        if (i == 0 || k == 0) {
          EXPECT_LT(alone[p], 0) << i << " " << j << " " << k;
        }
        ++checked;
      }
  EXPECT_EQ(checked, 5 * 4 * 5);
  // A point on a wall (a node) has no image.
  std::vector<Vec3> node{Vec3(0.5, 0.5, 0.0)};
  set.append_mirror_images(node, 1, 2 * kH, 0.25 * kH);
  EXPECT_EQ(node.size(), 1u);
}

}  // namespace
}  // namespace ispg
