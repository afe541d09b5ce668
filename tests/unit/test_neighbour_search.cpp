// Neighbour search against brute force: cell list queries (sphere, ellipsoid, box),
// the open-support boundary on lattices, degenerate clouds, cell sorting and the
// Verlet skin, and the rows kept for moving evaluation points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/neighbours/cell_list.hpp"
#include "framework/neighbours/cell_sort.hpp"
#include "framework/neighbours/moving_point_neighbours.hpp"
#include "framework/neighbours/neighbour_search.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {
namespace {

std::vector<Vec3> random_cloud(int n, const Vec3& lower, const Vec3& upper, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(n);
  for (auto& p : x)
    for (int d = 0; d < 3; ++d) p[d] = lower[d] + (upper[d] - lower[d]) * u(rng);
  return x;
}

// Lattice points (i, j, k) * h for i < nx, j < ny, k < nz, x fastest.
std::vector<Vec3> lattice(int nx, int ny, int nz, double h) {
  std::vector<Vec3> x;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) x.emplace_back(i * h, j * h, k * h);
  return x;
}

// Membership written out independently of SearchSupport::contains.
bool inside(const SearchSupport& s, const Vec3& r) {
  const Vec3& a = s.radius;
  if (s.shape == SupportShape::Box)
    return std::abs(r.x()) < a.x() && std::abs(r.y()) < a.y() && std::abs(r.z()) < a.z();
  if (a.x() == a.y() && a.y() == a.z())
    return r.x() * r.x() + r.y() * r.y() + r.z() * r.z() < a.x() * a.x();
  const double t = (r.x() / a.x()) * (r.x() / a.x()) + (r.y() / a.y()) * (r.y() / a.y()) +
                   (r.z() / a.z()) * (r.z() / a.z());
  return t < 1.0;
}

std::vector<std::vector<int>> brute_force(const std::vector<Vec3>& particles,
                                          const std::vector<Vec3>& points, const SearchSupport& s) {
  std::vector<std::vector<int>> rows(points.size());
  for (std::size_t p = 0; p < points.size(); ++p)
    for (std::size_t j = 0; j < particles.size(); ++j)
      if (inside(s, particles[j] - points[p])) rows[p].push_back(static_cast<int>(j));
  return rows;
}

// Row p of the list, sorted (rows come in cell traversal order).
std::vector<int> row(const NeighbourList& list, int p) {
  std::vector<int> r(list.neighbours.begin() + list.begin(p), list.neighbours.begin() + list.end(p));
  std::sort(r.begin(), r.end());
  return r;
}

void expect_equal_to_brute_force(const std::vector<Vec3>& particles, const std::vector<Vec3>& points,
                                 const SearchSupport& s) {
  const NeighbourList list = find_neighbours(particles, points, s);
  const auto expected = brute_force(particles, points, s);
  ASSERT_EQ(list.num_points(), static_cast<int>(points.size()));
  std::size_t entries = 0;
  for (int p = 0; p < list.num_points(); ++p) {
    ASSERT_EQ(row(list, p), expected[p]) << "point " << p;
    entries += expected[p].size();
  }
  EXPECT_EQ(list.num_entries(), entries);
}

TEST(NeighbourSearch, RandomCloudSphereInNonCubicBoxMatchesBruteForce) {
  const auto x = random_cloud(3000, Vec3(-1.0, 0.0, 2.0), Vec3(2.0, 1.0, 2.4), 1);
  expect_equal_to_brute_force(x, x, SearchSupport::sphere(0.12));
}

TEST(NeighbourSearch, RandomCloudBoxMatchesBruteForce) {
  const auto x = random_cloud(3000, Vec3(0.0, 0.0, 0.0), Vec3(3.0, 1.0, 0.5), 2);
  expect_equal_to_brute_force(x, x, SearchSupport::box(Vec3(0.2, 0.08, 0.05)));
}

TEST(NeighbourSearch, RandomCloudEllipsoidMatchesBruteForce) {
  const auto x = random_cloud(3000, Vec3(0.0, 0.0, 0.0), Vec3(1.0, 2.0, 0.7), 3);
  expect_equal_to_brute_force(x, x, {SupportShape::Ellipsoid, Vec3(0.07, 0.2, 0.11)});
}

TEST(NeighbourSearch, CellsSmallerThanTheRadiusWidenTheStencil) {
  // Enough points that the cells keep the requested edges (no enlargement): the
  // stencil must then reach 3 cells on x, 2 on y and 1 on z.
  const auto x = random_cloud(5000, Vec3::Zero(), Vec3::Ones(), 19);
  const CellList cells(x.data(), 5000, Vec3(0.034, 0.05, 0.2));
  ASSERT_LT(cells.cell_edge().x(), 0.1 / 2);
  const SearchSupport s = SearchSupport::sphere(0.1);
  const NeighbourList list = find_neighbours(cells, x.data(), 5000, s);
  const auto expected = brute_force(x, x, s);
  for (int p = 0; p < 5000; ++p) ASSERT_EQ(row(list, p), expected[p]) << "point " << p;
}

TEST(NeighbourSearch, ReusedOutputListIsOverwrittenAndReachCoversTheSupport) {
  const auto x = random_cloud(2000, Vec3::Zero(), Vec3::Ones(), 20);
  const SearchSupport wide = SearchSupport::sphere(0.12), narrow = SearchSupport::box(Vec3(0.05, 0.03, 0.04));
  const CellList cells(x.data(), 2000, Vec3::Constant(0.12));
  NeighbourList out;
  find_neighbours(cells, x.data(), 2000, wide, out);
  find_neighbours(cells, x.data(), 1500, narrow, out);
  const auto expected = brute_force(x, std::vector<Vec3>(x.begin(), x.begin() + 1500), narrow);
  ASSERT_EQ(out.num_points(), 1500);
  for (int p = 0; p < 1500; ++p) ASSERT_EQ(row(out, p), expected[p]);
  // reach(): the farthest point of the support, the halo cutoff it needs.
  EXPECT_DOUBLE_EQ(narrow.reach(), std::sqrt(0.05 * 0.05 + 0.03 * 0.03 + 0.04 * 0.04));
  EXPECT_DOUBLE_EQ(wide.reach(), 0.12);
  EXPECT_DOUBLE_EQ((SearchSupport{SupportShape::Ellipsoid, Vec3(0.1, 0.3, 0.2)}.reach()), 0.3);
}

TEST(NeighbourSearch, EveryParticleListsItself) {
  const auto x = random_cloud(500, Vec3::Zero(), Vec3::Ones(), 4);
  const NeighbourList list = find_neighbours(x, x, SearchSupport::sphere(0.05));
  for (int p = 0; p < list.num_points(); ++p) {
    const auto r = row(list, p);
    EXPECT_TRUE(std::binary_search(r.begin(), r.end(), p)) << "particle " << p;
  }
}

// h = 0.25 makes every lattice coordinate and squared distance exact, so "exactly at
// distance r" is exact in floating point and the open support must exclude it.
TEST(NeighbourSearch, LatticePointsAtExactlyTheRadiusAreExcluded) {
  const double h = 0.25;
  const auto x = lattice(9, 9, 9, h);
  const int centre = 4 + 9 * (4 + 9 * 4);
  // Sphere r = 2h: offsets n with |n|^2 < 4, i.e. |n|^2 in {0,1,2,3}: 1 + 6 + 12 + 8.
  NeighbourList s = find_neighbours(x, {x[centre]}, SearchSupport::sphere(2 * h));
  EXPECT_EQ(s.count(0), 27);
  // Just above 2h the six axis points at distance exactly 2h come in.
  s = find_neighbours(x, {x[centre]}, SearchSupport::sphere(2 * h * (1 + 1e-12)));
  EXPECT_EQ(s.count(0), 33);
  // Sphere r = 5h: |n|^2 < 25 excludes the points (3,4,0)h, (5,0,0)h at exactly 5h.
  const auto big = lattice(11, 11, 11, h);
  const int big_centre = 5 + 11 * (5 + 11 * 5);
  int expected = 0;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j)
      for (int k = -5; k <= 5; ++k) expected += (i * i + j * j + k * k < 25) ? 1 : 0;
  s = find_neighbours(big, {big[big_centre]}, SearchSupport::sphere(5 * h));
  EXPECT_EQ(s.count(0), expected);
  // Box a = 2h per axis: |n_i| < 2, a 3x3x3 block; with a = (2h, 3h, h): 3 * 5 * 1.
  NeighbourList b = find_neighbours(x, {x[centre]}, SearchSupport::box(Vec3::Constant(2 * h)));
  EXPECT_EQ(b.count(0), 27);
  b = find_neighbours(x, {x[centre]}, SearchSupport::box(Vec3(2 * h, 3 * h, h)));
  EXPECT_EQ(b.count(0), 15);
  // And the whole lattice, corners and faces included, against brute force.
  expect_equal_to_brute_force(x, x, SearchSupport::sphere(2 * h));
  expect_equal_to_brute_force(x, x, SearchSupport::box(Vec3(2 * h, h, 3 * h)));
}

TEST(NeighbourSearch, ArbitraryPointsInsideAndFarOutsideTheCloud) {
  const auto x = random_cloud(2000, Vec3::Zero(), Vec3(2.0, 1.0, 1.0), 5);
  auto points = random_cloud(300, Vec3(-0.3, -0.3, -0.3), Vec3(2.3, 1.3, 1.3), 6);
  points.emplace_back(1e9, -1e9, 0.5);   // far outside: clamped cells, no neighbours
  points.emplace_back(-0.05, 0.5, 0.5);  // just outside a face
  expect_equal_to_brute_force(x, points, SearchSupport::sphere(0.1));
  expect_equal_to_brute_force(x, points, SearchSupport::box(Vec3(0.1, 0.15, 0.05)));
  const NeighbourList list = find_neighbours(x, points, SearchSupport::sphere(0.1));
  EXPECT_EQ(list.count(300), 0);
}

TEST(NeighbourSearch, SparseClustersFarApartWithManyEmptyCells) {
  // Two clusters 1e4 apart: a grid of search-radius cells would have 1e15 cells; the
  // cell count is capped by enlarging the cells, and the result must not change.
  auto x = random_cloud(400, Vec3::Zero(), Vec3::Constant(0.5), 7);
  const auto far = random_cloud(400, Vec3::Constant(1e4), Vec3::Constant(1e4 + 0.5), 8);
  x.insert(x.end(), far.begin(), far.end());
  const CellList cells(x.data(), static_cast<int>(x.size()), Vec3::Constant(0.05));
  EXPECT_LE(cells.num_cells(), 4 * 800 + 64);
  expect_equal_to_brute_force(x, x, SearchSupport::sphere(0.05));
}

TEST(NeighbourSearch, FlatCloudAndSingleAndNoParticles) {
  // All z = 0 (a 2D problem): one cell layer.
  auto flat = random_cloud(1000, Vec3::Zero(), Vec3(1.0, 1.0, 0.0), 9);
  expect_equal_to_brute_force(flat, flat, SearchSupport::sphere(0.06));

  const std::vector<Vec3> one{Vec3(0.3, -2.0, 7.0)};
  NeighbourList list = find_neighbours(one, one, SearchSupport::sphere(0.1));
  ASSERT_EQ(list.num_points(), 1);
  EXPECT_EQ(row(list, 0), std::vector<int>{0});
  list = find_neighbours(one, {Vec3(0.3, -2.0, 7.2)}, SearchSupport::sphere(0.1));
  EXPECT_EQ(list.count(0), 0);

  const std::vector<Vec3> none;
  list = find_neighbours(none, {Vec3::Zero()}, SearchSupport::sphere(0.1));
  EXPECT_EQ(list.num_points(), 1);
  EXPECT_EQ(list.num_entries(), 0u);
  list = find_neighbours(none, none, SearchSupport::sphere(0.1));
  EXPECT_EQ(list.num_points(), 0);
}

TEST(NeighbourSearch, RejectsBadInput) {
  const auto x = random_cloud(10, Vec3::Zero(), Vec3::Ones(), 10);
  EXPECT_THROW(find_neighbours(x, x, SearchSupport::sphere(0.0)), Error);
  EXPECT_THROW(find_neighbours(x, x, SearchSupport::box(Vec3(0.1, -0.1, 0.1))), Error);
  auto bad = x;
  bad[3].y() = std::nan("");
  EXPECT_THROW(find_neighbours(bad, x, SearchSupport::sphere(0.1)), Error);
  EXPECT_THROW(find_neighbours(x, bad, SearchSupport::sphere(0.1)), Error);
  EXPECT_THROW(NeighbourSearch(SearchSupport::sphere(0.1), -0.1), Error);
}

bool is_permutation_of_range(std::vector<int> order, int n) {
  if (static_cast<int>(order.size()) != n) return false;
  std::sort(order.begin(), order.end());
  for (int i = 0; i < n; ++i)
    if (order[i] != i) return false;
  return true;
}

TEST(CellSort, OrderIsAPermutationGroupingEachCell) {
  const auto x = random_cloud(5000, Vec3::Zero(), Vec3(2.0, 1.0, 1.5), 11);
  const double edge = 0.1;
  const CellList cells(x.data(), 5000, Vec3::Constant(edge));
  auto cell_of = [&](const Vec3& p) {
    const auto c = cells.cell_coords(p);
    return cells.linear_index(c[0], c[1], c[2]);
  };
  for (CellOrder order : {CellOrder::XFastest, CellOrder::Morton}) {
    const auto perm = cell_sort_order(x.data(), 5000, edge, order);
    ASSERT_TRUE(is_permutation_of_range(perm, 5000));
    // Each cell is one run, and within a run the original order is kept.
    std::set<int> finished;
    for (int i = 1; i < 5000; ++i) {
      const int a = cell_of(x[perm[i - 1]]), b = cell_of(x[perm[i]]);
      if (a == b) {
        EXPECT_LT(perm[i - 1], perm[i]);
      } else {
        EXPECT_TRUE(finished.insert(a).second) << "cell " << a << " appears in two runs";
        EXPECT_EQ(finished.count(b), 0u);
        if (order == CellOrder::XFastest) {
          EXPECT_LT(a, b);
        }
      }
    }
  }
}

TEST(CellSort, NeighbourSetsAreUnchangedBySorting) {
  ParticleSet ps;
  const auto x = random_cloud(4000, Vec3::Zero(), Vec3(1.0, 3.0, 1.0), 12);
  ps.resize_owned(4000);
  ps.position() = x;
  for (int i = 0; i < 4000; ++i) ps.global_id()[i] = 1000 + i;
  const SearchSupport s = SearchSupport::sphere(0.11);
  NeighbourSearch search(s);
  const NeighbourList before = search.build(ps);
  for (CellOrder order : {CellOrder::XFastest, CellOrder::Morton}) {
    ParticleSet sorted;
    sorted.resize_owned(4000);
    sorted.position() = x;
    sorted.global_id() = ps.global_id();
    const auto perm = cell_sort_order(sorted, 0.11, order);
    sorted.permute_owned(perm);
    const NeighbourList after = search.build(sorted);
    for (int i = 0; i < 4000; ++i) {
      // Row i of `after` is particle perm[i]; compare neighbour sets by global id.
      std::set<std::int64_t> a, b;
      for (int k = after.begin(i); k < after.end(i); ++k) a.insert(sorted.global_id()[after.neighbours[k]]);
      for (int k = before.begin(perm[i]); k < before.end(perm[i]); ++k)
        b.insert(ps.global_id()[before.neighbours[k]]);
      ASSERT_EQ(a, b) << "particle with global id " << sorted.global_id()[i];
    }
  }
}

TEST(NeighbourSearchOnParticleSet, OwnedRowsSearchOwnedAndGhosts) {
  ParticleSet ps;
  const auto owned = random_cloud(1500, Vec3::Zero(), Vec3::Ones(), 13);
  const auto ghosts = random_cloud(700, Vec3::Constant(-0.1), Vec3::Constant(1.1), 14);
  ps.resize_owned(1500);
  ps.position() = owned;
  ps.resize_ghosts(700);
  std::copy(ghosts.begin(), ghosts.end(), ps.position().begin() + 1500);
  const SearchSupport s = SearchSupport::box(Vec3(0.09, 0.07, 0.12));
  NeighbourSearch search(s);
  const NeighbourList& list = search.build(ps);
  ASSERT_EQ(list.num_points(), 1500);
  const auto expected = brute_force(ps.position(), owned, s);
  bool some_ghost = false;
  for (int p = 0; p < 1500; ++p) {
    ASSERT_EQ(row(list, p), expected[p]);
    some_ghost = some_ghost || (!expected[p].empty() && expected[p].back() >= 1500);
  }
  EXPECT_TRUE(some_ghost);
  // query() of arbitrary points uses the same particles.
  const auto points = random_cloud(50, Vec3::Zero(), Vec3::Ones(), 15);
  const NeighbourList q = search.query(ps, points);
  const auto expected_q = brute_force(ps.position(), points, s);
  for (int p = 0; p < 50; ++p) EXPECT_EQ(row(q, p), expected_q[p]);
}

// Moves every particle by a random displacement of length (sphere) or per-axis size
// (box) `fraction` of the allowed skin*a/2.
void displace(ParticleSet& ps, const SearchSupport& s, double skin, double fraction, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < ps.num_owned(); ++i) {
    Vec3 d(u(rng), u(rng), u(rng));
    if (s.shape == SupportShape::Ellipsoid) d = d.normalized() * fraction;
    else d = d.cwiseSign() * fraction;
    ps.position()[i] += d.cwiseProduct(s.radius) * (0.5 * skin);
  }
}

TEST(NeighbourSearchSkin, ListStaysCompleteUntilRebuildIsRequested) {
  for (const SearchSupport& s : {SearchSupport::sphere(0.1), SearchSupport::box(Vec3(0.1, 0.05, 0.08))}) {
    const double skin = 0.3;
    ParticleSet ps;
    ps.resize_owned(3000);
    ps.position() = random_cloud(3000, Vec3::Zero(), Vec3::Ones(), 16);
    NeighbourSearch search(s, skin);
    EXPECT_TRUE(search.needs_rebuild(ps));  // nothing built yet
    search.build(ps);
    const std::vector<Vec3> built = ps.position();
    EXPECT_FALSE(search.needs_rebuild(ps));
    EXPECT_DOUBLE_EQ(search.search_support().radius.x(), s.radius.x() * 1.3);

    // Every particle moves by 99% of the allowance: no rebuild, and the old list still
    // holds every pair now within the support.
    displace(ps, s, skin, 0.99, 17);
    EXPECT_FALSE(search.needs_rebuild(ps));
    const auto now = brute_force(ps.position(), ps.position(), s);
    for (int p = 0; p < 3000; ++p) {
      const auto old = row(search.list(), p);
      for (int j : now[p]) ASSERT_TRUE(std::binary_search(old.begin(), old.end(), j)) << p << " " << j;
    }
    // One particle 1% beyond the allowance (skin*a_x/2 along x) asks for a rebuild.
    ps.position()[42] = built[42] + Vec3(1.01 * 0.5 * skin * s.radius.x(), 0.0, 0.0);
    EXPECT_TRUE(search.needs_rebuild(ps));
    search.build(ps);
    EXPECT_FALSE(search.needs_rebuild(ps));
    ps.resize_owned(2999);
    EXPECT_TRUE(search.needs_rebuild(ps));  // the particle count changed
  }
}

TEST(NeighbourSearchSkin, ZeroSkinRebuildsOnAnyMovement) {
  ParticleSet ps;
  ps.resize_owned(100);
  ps.position() = random_cloud(100, Vec3::Zero(), Vec3::Ones(), 18);
  NeighbourSearch search(SearchSupport::sphere(0.2));
  search.build(ps);
  EXPECT_FALSE(search.needs_rebuild(ps));
  ps.position()[7].z() += 1e-12;
  EXPECT_TRUE(search.needs_rebuild(ps));
}

// Points that move by less than the margin keep their rows; points that move farther are
// searched again; at every stage each row holds every particle within the support of the
// point's current position (against brute force).
TEST(MovingPointNeighbours, RowsHoldTheSupportWhilePointsMove) {
  const std::vector<Vec3> particles = random_cloud(3000, Vec3::Zero(), Vec3(1.0, 1.0, 0.6), 7);
  std::vector<Vec3> y = random_cloud(200, Vec3(0.1, 0.1, 0.1), Vec3(0.9, 0.9, 0.5), 8);
  const double support = 0.12;
  const CellList cells(particles.data(), static_cast<int>(particles.size()), Vec3::Constant(support));
  MovingPointNeighbours near(cells, y, support, 0.15);
  std::vector<int> all(y.size());
  std::iota(all.begin(), all.end(), 0);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double step : {0.0, 0.3 * 0.15 * support, 2.0 * 0.15 * support, 0.3 * 0.15 * support}) {
    for (Vec3& p : y) p += step * Vec3(u(rng), u(rng), u(rng)).normalized();
    near.follow(y, all);
    for (std::size_t p = 0; p < y.size(); ++p) {
      const auto [first, last] = near.row(static_cast<int>(p));
      const std::set<int> listed(first, last);
      for (std::size_t j = 0; j < particles.size(); ++j)
        if ((particles[j] - y[p]).norm() < support) {
          EXPECT_TRUE(listed.count(static_cast<int>(j))) << p << " " << j;
        }
    }
  }
  // The two small moves stay within the margin of where the rows were searched; the large
  // one leaves it for every point.
  EXPECT_EQ(near.searched_again(), static_cast<int>(y.size()));
}

}  // namespace
}  // namespace ispg
