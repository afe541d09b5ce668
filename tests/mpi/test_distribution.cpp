// Distribution of particles over ranks: RCB partition, migration, periodic wrap, the
// ghost halo with periodic images, halo update and reverse-add, and neighbour lists
// over owned + ghost particles against brute force on the gathered (all-rank) cloud.
// Run at 1 and 2 ranks; every reference comes from a brute-force formula.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/neighbours/neighbour_search.hpp"
#include "framework/parallel/bounding_box.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/parallel/halo.hpp"
#include "framework/parallel/migration.hpp"
#include "framework/parallel/partition.hpp"
#include "framework/parallel/periodic_box.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {
namespace {

// The domain [0,2) x [0,1) x [0,0.6), periodic on x and z, walls on y.
const Vec3 kLower(0.0, 0.0, 0.0);
const Vec3 kUpper(2.0, 1.0, 0.6);
PeriodicBox periodic_xz() { return PeriodicBox(kLower, kUpper, {true, false, true}); }

// Values every particle carries, as functions of its global id, to check that all
// fields travel with it.
double scalar_of(std::int64_t gid) { return 0.25 * static_cast<double>(gid) + 1.0; }
Vec3 vector_of(std::int64_t gid) { return Vec3(static_cast<double>(gid), -2.0 * static_cast<double>(gid), 3.0); }
std::int64_t integer_of(std::int64_t gid) { return 7 * gid + 3; }

struct TestFields {
  ScalarFieldId scalar;
  VectorFieldId vector;
  IntegerFieldId integer;
};

TestFields add_test_fields(ParticleSet& ps) {
  return {ps.add_scalar({"test_scalar", FieldType::Scalar, "", "test", true, true}),
          ps.add_vector({"test_vector", FieldType::Vector, "", "test", true, true}),
          ps.add_integer({"test_integer", FieldType::Integer, "", "test", true, true})};
}

// `count` particles on this rank, uniformly random in [lo, hi), global ids first_gid + i.
void fill_random(ParticleSet& ps, int count, const Vec3& lo, const Vec3& hi, std::int64_t first_gid,
                 unsigned seed) {
  const TestFields f = add_test_fields(ps);
  ps.resize_owned(count);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    for (int d = 0; d < 3; ++d) ps.position()[i][d] = lo[d] + (hi[d] - lo[d]) * u(rng);
    const std::int64_t gid = first_gid + i;
    ps.global_id()[i] = gid;
    ps.mass()[i] = 0.5 * static_cast<double>(gid);
    ps.flags()[i] = gid % 4;
    ps.scalar(f.scalar)[i] = scalar_of(gid);
    ps.vector(f.vector)[i] = vector_of(gid);
    ps.integer(f.integer)[i] = integer_of(gid);
  }
}

// Uneven counts per rank: rank r creates 900 + 500 r particles.
int count_on(int rank) { return 900 + 500 * rank; }
std::int64_t first_gid_on(int rank) {
  std::int64_t g = 0;
  for (int r = 0; r < rank; ++r) g += count_on(r);
  return g;
}
std::int64_t total_count(int ranks) { return first_gid_on(ranks); }

// The owned particles of every rank, on every rank.
struct Cloud {
  std::vector<std::int64_t> gid;
  std::vector<Vec3> x;
  std::vector<int> rank;
  std::unordered_map<std::int64_t, int> index_of_gid;
};

Cloud gather_owned(const ParticleSet& ps, const Communicator& comm) {
  const int n = ps.num_owned();
  std::vector<int> counts(comm.size()), displ(comm.size(), 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm.raw());
  for (int r = 1; r < comm.size(); ++r) displ[r] = displ[r - 1] + counts[r - 1];
  const int total = displ.back() + counts.back();
  Cloud c;
  c.gid.resize(total);
  c.x.resize(total);
  MPI_Allgatherv(ps.global_id().data(), n, MPI_INT64_T, c.gid.data(), counts.data(), displ.data(), MPI_INT64_T,
                 comm.raw());
  std::vector<double> mine(3 * static_cast<std::size_t>(n)), all(3 * static_cast<std::size_t>(total));
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) mine[3 * i + d] = ps.position()[i][d];
  std::vector<int> counts3(comm.size()), displ3(comm.size());
  for (int r = 0; r < comm.size(); ++r) {
    counts3[r] = 3 * counts[r];
    displ3[r] = 3 * displ[r];
  }
  MPI_Allgatherv(mine.data(), 3 * n, MPI_DOUBLE, all.data(), counts3.data(), displ3.data(), MPI_DOUBLE, comm.raw());
  for (int k = 0; k < total; ++k) c.x[k] = Vec3(all[3 * k], all[3 * k + 1], all[3 * k + 2]);
  for (int r = 0; r < comm.size(); ++r)
    for (int k = displ[r]; k < displ[r] + counts[r]; ++k) c.rank.push_back(r);
  for (int k = 0; k < total; ++k) c.index_of_gid[c.gid[k]] = k;
  return c;
}

BoundingBox owned_box_of(const Cloud& c, int rank) {
  BoundingBox b;
  for (std::size_t k = 0; k < c.x.size(); ++k)
    if (c.rank[k] == rank) b.expand(c.x[k]);
  return b;
}

// Image shift n (integers per axis) of position `ghost` relative to its original `x`.
std::array<int, 3> shift_index(const Vec3& ghost, const Vec3& x, const PeriodicBox& box) {
  std::array<int, 3> n{};
  for (int d = 0; d < 3; ++d) n[d] = box.periodic(d) ? static_cast<int>(std::lround((ghost[d] - x[d]) / box.length(d))) : 0;
  return n;
}
Vec3 shift_of(const std::array<int, 3>& n, const PeriodicBox& box) {
  return Vec3(n[0] * box.length(0), n[1] * box.length(1), n[2] * box.length(2));
}

// Brute force: every (global id, image) of the whole cloud within `cutoff` of the owned
// box of `rank`, except that rank's own particles unshifted.
using GhostKey = std::tuple<std::int64_t, int, int, int>;
std::vector<GhostKey> expected_ghosts(const Cloud& c, int rank, double cutoff, const PeriodicBox& box) {
  const BoundingBox region = owned_box_of(c, rank);
  std::vector<GhostKey> keys;
  for (std::size_t k = 0; k < c.x.size(); ++k)
    for (int nx = -1; nx <= 1; ++nx)
      for (int ny = -1; ny <= 1; ++ny)
        for (int nz = -1; nz <= 1; ++nz) {
          const std::array<int, 3> n{nx, ny, nz};
          bool valid = true;
          for (int d = 0; d < 3; ++d) valid = valid && (box.periodic(d) || n[d] == 0);
          if (!valid || (c.rank[k] == rank && nx == 0 && ny == 0 && nz == 0)) continue;
          if (region.squared_distance(c.x[k] + shift_of(n, box)) < cutoff * cutoff)
            keys.emplace_back(c.gid[k], nx, ny, nz);
        }
  std::sort(keys.begin(), keys.end());
  return keys;
}

// A distributed cloud: random particles on every rank (some outside the periodic box),
// wrapped, partitioned and migrated.
struct Distributed {
  ParticleSet ps;
  TestFields fields;
  Partition partition;
};

void distribute(Distributed& d, const Communicator& comm, const PeriodicBox& box) {
  const int r = comm.rank();
  fill_random(d.ps, count_on(r), kLower - Vec3(0.3, 0.0, 0.2), kUpper + Vec3(0.4, 0.0, 0.1), first_gid_on(r),
              100 + r);
  d.fields = add_test_fields(d.ps);
  box.wrap_owned(d.ps);
  d.partition = Partition::compute(d.ps, comm);
  migrate(d.ps, d.partition, comm);
}

TEST(PeriodicBox, WrapMovesByWholePeriodsIntoTheBox) {
  const PeriodicBox box = periodic_xz();
  EXPECT_EQ(box.image_shifts().size(), 9u);
  EXPECT_TRUE(box.image_shifts()[0].isZero(0.0));
  const Vec3 w = box.wrap(Vec3(2.5, 7.0, -1.3));  // y is not periodic: unchanged
  EXPECT_NEAR(w.x(), 0.5, 1e-14);
  EXPECT_DOUBLE_EQ(w.y(), 7.0);
  EXPECT_NEAR(w.z(), -1.3 + 3 * 0.6, 1e-14);
  EXPECT_EQ(box.wrap(Vec3(2.0, 0.5, 0.6)).x(), 0.0);   // the upper face maps to the lower
  EXPECT_EQ(box.wrap(Vec3(-4.0, 0.5, 0.0)).x(), 0.0);
  EXPECT_NEAR(box.wrap(Vec3(-1e-17, 0.5, 0.0)).x(), 0.0, 1e-15);
  EXPECT_LT(box.wrap(Vec3(-1e-17, 0.5, 0.0)).x(), 2.0);
  const Vec3 m = box.minimum_image(Vec3(1.9, 0.9, -0.5));
  EXPECT_NEAR(m.x(), -0.1, 1e-14);
  EXPECT_DOUBLE_EQ(m.y(), 0.9);
  EXPECT_NEAR(m.z(), 0.1, 1e-14);
  EXPECT_THROW(PeriodicBox(Vec3::Zero(), Vec3(1.0, 0.0, 1.0), {false, true, false}), Error);
}

TEST(Partition, BalancedCountsAndConsistentRegionsForAnyNumberOfParts) {
  const Communicator comm;
  ParticleSet ps;
  fill_random(ps, count_on(comm.rank()), kLower, kUpper, first_gid_on(comm.rank()), 7 + comm.rank());
  const long long total = total_count(comm.size());
  for (int parts : {1, 2, 3, 5, 7, 8}) {
    const Partition p = Partition::compute(ps.position().data(), ps.num_owned(), parts, comm);
    ASSERT_EQ(p.num_parts(), parts);
    std::vector<long long> counts(parts, 0);
    for (int i = 0; i < ps.num_owned(); ++i) {
      const int owner = p.owner_of(ps.position()[i]);
      ASSERT_GE(owner, 0);
      ASSERT_LT(owner, parts);
      EXPECT_TRUE(p.region(owner).contains_half_open(ps.position()[i]));
      ++counts[owner];
    }
    comm.sum_in_place(counts);
    // Each cut is placed to within one particle of its target; a part's deviation
    // accumulates over the log2(parts) cuts above it.
    const double mean = static_cast<double>(total) / parts;
    for (int q = 0; q < parts; ++q) EXPECT_LE(std::abs(counts[q] - mean), 4.0) << parts << " parts, part " << q;

    // Regions tile space: a random point lies in exactly one, the one owner_of names.
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> u(-1.0, 3.0);
    for (int t = 0; t < 200; ++t) {
      const Vec3 y(u(rng), u(rng), u(rng));
      int containing = 0;
      for (int q = 0; q < parts; ++q) containing += p.region(q).contains_half_open(y) ? 1 : 0;
      EXPECT_EQ(containing, 1);
      EXPECT_TRUE(p.region(p.owner_of(y)).contains_half_open(y));
    }
    // Every rank holds the same tree.
    std::vector<double> cuts;
    for (const auto& n : p.nodes()) cuts.push_back(n.cut);
    std::vector<double> root = cuts;
    MPI_Bcast(root.data(), static_cast<int>(root.size()), MPI_DOUBLE, 0, comm.raw());
    EXPECT_EQ(cuts, root);
  }
}

TEST(Partition, WeightsAreBalancedNotCounts) {
  const Communicator comm;
  ParticleSet ps;
  fill_random(ps, count_on(comm.rank()), kLower, kUpper, first_gid_on(comm.rank()), 17 + comm.rank());
  // Particles with x >= 1 weigh 3: the weight, not the count, must be split evenly.
  std::vector<double> w(ps.num_owned());
  for (int i = 0; i < ps.num_owned(); ++i) w[i] = ps.position()[i].x() >= 1.0 ? 3.0 : 1.0;
  const Partition p = Partition::compute(ps.position().data(), ps.num_owned(), 2, comm, w.data());
  std::vector<double> sums(2, 0.0);
  for (int i = 0; i < ps.num_owned(); ++i) sums[p.owner_of(ps.position()[i])] += w[i];
  comm.sum_in_place(sums);
  EXPECT_LE(std::abs(sums[0] - sums[1]), 3.0 + 1e-9);
  // About 1/4 of the weight lies below x = 1, so the cut is on x, above 1.
  EXPECT_EQ(p.nodes()[0].axis, 0);
  EXPECT_GT(p.nodes()[0].cut, 1.0);
}

TEST(Partition, CutsFallMidwayBetweenLatticePlanes) {
  const Communicator comm;
  // A 10 x 4 x 4 lattice of spacing 0.25, created on rank 0 only: the longest axis is x
  // and the two halves of 5 planes each meet at x = (4 + 5) / 2 * 0.25.
  std::vector<Vec3> x;
  if (comm.rank() == 0)
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) x.emplace_back(0.25 * i, 0.25 * j, 0.25 * k);
  const Partition p = Partition::compute(x.data(), static_cast<int>(x.size()), 2, comm);
  EXPECT_EQ(p.nodes()[0].axis, 0);
  EXPECT_DOUBLE_EQ(p.nodes()[0].cut, 1.125);
  // Three parts: 1/3 of 10 planes is 3.33 planes; the cut lands between planes 3 and 4
  // (the closer balance: 48 of 160 below), then the rest splits 3.5 : 3.5 -> 4 : 3 or 3 : 4.
  const Partition three = Partition::compute(x.data(), static_cast<int>(x.size()), 3, comm);
  EXPECT_EQ(three.nodes()[0].axis, 0);
  EXPECT_DOUBLE_EQ(three.nodes()[0].cut, 0.625);
}

TEST(Partition, MorePartsThanParticles) {
  const Communicator comm;
  std::vector<Vec3> x;
  if (comm.rank() == comm.size() - 1) x = {Vec3(0.1, 0.2, 0.3), Vec3(0.4, 0.2, 0.3), Vec3(0.9, 0.8, 0.1)};
  const Partition p = Partition::compute(x.data(), static_cast<int>(x.size()), 8, comm);
  std::set<int> owners;
  for (const Vec3& y : x) owners.insert(p.owner_of(y));
  EXPECT_EQ(owners.size(), x.size());  // three particles, three different parts
  for (int q = 0; q < 8; ++q) EXPECT_FALSE(p.region(q).empty()) << q;
}

TEST(Migration, ConservesParticlesAndEveryFieldAndPutsEachInItsOwnersRegion) {
  const Communicator comm;
  Distributed d;
  distribute(d, comm, periodic_xz());
  const ParticleSet& ps = d.ps;
  EXPECT_EQ(comm.sum(static_cast<long long>(ps.num_owned())), total_count(comm.size()));
  const Cloud c = gather_owned(ps, comm);
  std::vector<std::int64_t> gids = c.gid;
  std::sort(gids.begin(), gids.end());
  ASSERT_EQ(static_cast<long long>(gids.size()), total_count(comm.size()));
  for (std::size_t k = 0; k < gids.size(); ++k) ASSERT_EQ(gids[k], static_cast<std::int64_t>(k));
  for (int i = 0; i < ps.num_owned(); ++i) {
    const Vec3& x = ps.position()[i];
    ASSERT_EQ(d.partition.owner_of(x), comm.rank());
    ASSERT_TRUE(d.partition.region(comm.rank()).contains_half_open(x));
    ASSERT_TRUE(periodic_xz().inside(x));
    const std::int64_t gid = ps.global_id()[i];
    EXPECT_EQ(ps.scalar(d.fields.scalar)[i], scalar_of(gid));
    EXPECT_EQ(ps.vector(d.fields.vector)[i], vector_of(gid));
    EXPECT_EQ(ps.integer(d.fields.integer)[i], integer_of(gid));
    EXPECT_EQ(ps.mass()[i], 0.5 * static_cast<double>(gid));
    EXPECT_EQ(ps.flags()[i], gid % 4);
  }
  // Balanced to within a few particles.
  EXPECT_LE(std::abs(ps.num_owned() - static_cast<double>(total_count(comm.size())) / comm.size()), 4.0);
}

TEST(Migration, ParticlesReadOnOneRankAreSpreadOverAll) {
  const Communicator comm;
  ParticleSet ps;
  fill_random(ps, comm.rank() == 0 ? 3000 : 0, kLower, kUpper, 0, 5);
  const Partition partition = Partition::compute(ps, comm);
  const int left = migrate(ps, partition, comm);
  // Rank 0 receives nothing (no other rank has particles): what it kept is what stayed.
  EXPECT_EQ(left, comm.rank() == 0 ? 3000 - ps.num_owned() : 0);
  EXPECT_EQ(comm.sum(ps.num_owned()), 3000);
  EXPECT_NEAR(ps.num_owned(), 3000.0 / comm.size(), 4.0);
  for (int i = 0; i < ps.num_owned(); ++i) ASSERT_EQ(partition.owner_of(ps.position()[i]), comm.rank());
  // Migrating again to the same partition moves nothing.
  EXPECT_EQ(comm.sum(migrate(ps, partition, comm)), 0);
}

TEST(Migration, BadDestinationThrowsOnEveryRank) {
  const Communicator comm;
  ParticleSet ps;
  fill_random(ps, 10, kLower, kUpper, 10 * comm.rank(), 3);
  std::vector<int> destination(10, 0);
  if (comm.rank() == comm.size() - 1) destination[4] = comm.size();  // one bad entry, one rank
  EXPECT_THROW(migrate(ps, destination, comm), Error);
}

TEST(Halo, GhostsAreExactlyTheParticlesAndImagesWithinCutoffOfTheRegion) {
  const Communicator comm;
  const PeriodicBox box = periodic_xz();
  Distributed d;
  distribute(d, comm, box);
  const double cutoff = 0.15;
  const Halo halo = Halo::build(d.ps, cutoff, box, comm);
  ParticleSet& ps = d.ps;
  ASSERT_EQ(ps.num_ghost(), halo.num_ghosts());
  const Cloud c = gather_owned(ps, comm);

  std::vector<GhostKey> found;
  for (int g = ps.num_owned(); g < ps.num_local(); ++g) {
    const std::int64_t gid = ps.global_id()[g];
    const auto it = c.index_of_gid.find(gid);
    ASSERT_NE(it, c.index_of_gid.end()) << "ghost with unknown global id " << gid;
    const Vec3& original = c.x[it->second];
    const auto n = shift_index(ps.position()[g], original, box);
    EXPECT_LT((ps.position()[g] - (original + shift_of(n, box))).norm(), 1e-12) << "gid " << gid;
    found.emplace_back(gid, n[0], n[1], n[2]);
    // Every field is a copy of the owner's.
    EXPECT_EQ(ps.scalar(d.fields.scalar)[g], scalar_of(gid));
    EXPECT_EQ(ps.vector(d.fields.vector)[g], vector_of(gid));
    EXPECT_EQ(ps.integer(d.fields.integer)[g], integer_of(gid));
  }
  std::sort(found.begin(), found.end());
  const auto expected = expected_ghosts(c, comm.rank(), cutoff, box);
  EXPECT_EQ(found, expected);
  // Periodic images exist even on one rank, and images keep the global id.
  const long long images = comm.sum(static_cast<long long>(std::count_if(
      found.begin(), found.end(), [](const GhostKey& k) { return std::get<1>(k) != 0 || std::get<3>(k) != 0; })));
  EXPECT_GT(images, 0);
  // Ghosts held everywhere = copies sent from everywhere.
  EXPECT_EQ(comm.sum(halo.num_ghosts()), comm.sum(halo.num_sent()));
}

TEST(Halo, UpdateRefreshesChosenFieldsAndShiftsImagePositions) {
  const Communicator comm;
  const PeriodicBox box = periodic_xz();
  Distributed d;
  distribute(d, comm, box);
  ParticleSet& ps = d.ps;
  const Halo halo = Halo::build(ps, 0.15, box, comm);
  const std::vector<Vec3> ghost_before(ps.position().begin() + ps.num_owned(), ps.position().end());
  auto displacement = [](std::int64_t gid) { return Vec3(1e-3 * static_cast<double>(gid % 7), -2e-3, 5e-4); };
  for (int i = 0; i < ps.num_owned(); ++i) {
    const std::int64_t gid = ps.global_id()[i];
    ps.position()[i] += displacement(gid);
    ps.pressure()[i] = 3.0 * static_cast<double>(gid) + 0.5;
    ps.scalar(d.fields.scalar)[i] = -1.0;  // changed but not updated below
  }
  halo.update(ps, {ps.find_field("pressure"), ps.find_field("position")});
  for (int g = ps.num_owned(); g < ps.num_local(); ++g) {
    const std::int64_t gid = ps.global_id()[g];
    EXPECT_EQ(ps.pressure()[g], 3.0 * static_cast<double>(gid) + 0.5);
    EXPECT_LT((ps.position()[g] - (ghost_before[g - ps.num_owned()] + displacement(gid))).norm(), 1e-12);
    EXPECT_EQ(ps.scalar(d.fields.scalar)[g], scalar_of(gid));
  }
  // A halo does not fit a set whose owned particles changed.
  ps.resize_owned(ps.num_owned());
  EXPECT_THROW(halo.update(ps, {ps.find_field("pressure")}), Error);
}

TEST(Halo, ReverseAddSumsEveryGhostIntoItsOwner) {
  const Communicator comm;
  const PeriodicBox box = periodic_xz();
  Distributed d;
  distribute(d, comm, box);
  ParticleSet& ps = d.ps;
  const double cutoff = 0.15;
  const Halo halo = Halo::build(ps, cutoff, box, comm);
  const Cloud c = gather_owned(ps, comm);
  // Owned: 10 and zero vectors; ghosts: 1, their image index n, and (rank + 1).
  for (int i = 0; i < ps.num_owned(); ++i) {
    ps.scalar(d.fields.scalar)[i] = 10.0;
    ps.vector(d.fields.vector)[i] = Vec3::Zero();
    ps.integer(d.fields.integer)[i] = 0;
  }
  for (int g = ps.num_owned(); g < ps.num_local(); ++g) {
    const auto n = shift_index(ps.position()[g], c.x[c.index_of_gid.at(ps.global_id()[g])], box);
    ps.scalar(d.fields.scalar)[g] = 1.0;
    ps.vector(d.fields.vector)[g] = Vec3(n[0], n[1], n[2]);
    ps.integer(d.fields.integer)[g] = comm.rank() + 1;
  }
  halo.reverse_add(ps, {d.fields.scalar.index, d.fields.vector.index, d.fields.integer.index});
  // Brute force over every rank's ghost set, from the formula.
  std::map<std::int64_t, double> copies;
  std::map<std::int64_t, Vec3> shifts;
  std::map<std::int64_t, std::int64_t> ranks;
  for (int r = 0; r < comm.size(); ++r)
    for (const auto& [gid, nx, ny, nz] : expected_ghosts(c, r, cutoff, box)) {
      copies[gid] += 1.0;
      shifts.emplace(gid, Vec3::Zero()).first->second += Vec3(nx, ny, nz);
      ranks[gid] += r + 1;
    }
  int with_copies = 0;
  for (int i = 0; i < ps.num_owned(); ++i) {
    const std::int64_t gid = ps.global_id()[i];
    EXPECT_EQ(ps.scalar(d.fields.scalar)[i], 10.0 + (copies.count(gid) ? copies[gid] : 0.0)) << gid;
    EXPECT_EQ(ps.vector(d.fields.vector)[i], shifts.count(gid) ? shifts[gid] : Vec3::Zero()) << gid;
    EXPECT_EQ(ps.integer(d.fields.integer)[i], ranks.count(gid) ? ranks[gid] : 0) << gid;
    with_copies += copies.count(gid) ? 1 : 0;
  }
  EXPECT_GT(comm.sum(with_copies), 0);
  for (int g = ps.num_owned(); g < ps.num_local(); ++g) EXPECT_EQ(ps.scalar(d.fields.scalar)[g], 1.0);
  EXPECT_THROW(halo.reverse_add(ps, {ps.find_field("position")}), Error);
}

// Brute-force neighbour global ids of every owned particle of this rank on the whole
// cloud, with the periodic minimum-image separation.
std::map<std::int64_t, std::multiset<std::int64_t>> brute_force_neighbours(const ParticleSet& ps, const Cloud& c,
                                                                          const SearchSupport& s,
                                                                          const PeriodicBox& box) {
  std::map<std::int64_t, std::multiset<std::int64_t>> result;
  for (int i = 0; i < ps.num_owned(); ++i) {
    auto& set = result[ps.global_id()[i]];
    for (std::size_t k = 0; k < c.x.size(); ++k)
      if (s.contains(box.minimum_image(c.x[k] - ps.position()[i]))) set.insert(c.gid[k]);
  }
  return result;
}

std::multiset<std::int64_t> listed_gids(const ParticleSet& ps, const NeighbourList& list, int i) {
  std::multiset<std::int64_t> gids;
  for (int k = list.begin(i); k < list.end(i); ++k) gids.insert(ps.global_id()[list.neighbours[k]]);
  return gids;
}

TEST(Halo, NeighbourListsOverGhostsEqualPeriodicBruteForceOnTheWholeCloud) {
  const Communicator comm;
  const PeriodicBox box = periodic_xz();
  Distributed d;
  distribute(d, comm, box);
  ParticleSet& ps = d.ps;
  // Radii below half of every period, so every pair has one image within range.
  for (const SearchSupport& s : {SearchSupport::sphere(0.13), SearchSupport::box(Vec3(0.08, 0.1, 0.06)),
                                 SearchSupport{SupportShape::Ellipsoid, Vec3(0.14, 0.06, 0.1)}}) {
    Halo::build(ps, s.reach(), box, comm);
    NeighbourSearch search(s);
    const NeighbourList& list = search.build(ps);
    ASSERT_EQ(list.num_points(), ps.num_owned());
    const Cloud c = gather_owned(ps, comm);
    const auto expected = brute_force_neighbours(ps, c, s, box);
    long long entries = 0;
    for (int i = 0; i < ps.num_owned(); ++i) {
      ASSERT_EQ(listed_gids(ps, list, i), expected.at(ps.global_id()[i])) << "global id " << ps.global_id()[i];
      entries += list.count(i);
    }
    EXPECT_GT(comm.sum(entries), 2 * total_count(comm.size()));  // not trivially empty
  }
}

TEST(Halo, VerletListWithSkinStaysCompleteWhileGhostPositionsAreUpdated) {
  const Communicator comm;
  const PeriodicBox box = periodic_xz();
  Distributed d;
  distribute(d, comm, box);
  ParticleSet& ps = d.ps;
  const SearchSupport s = SearchSupport::sphere(0.1);
  NeighbourSearch search(s, 0.4);
  const Halo halo = Halo::build(ps, search.search_support().reach(), box, comm);
  search.build(ps);
  const NeighbourList listed = search.list();
  const std::vector<Vec3> built(ps.position().begin(), ps.position().begin() + ps.num_owned());
  // Every particle moves by 95% of the allowed skin * a / 2 in a direction set by its id.
  for (int i = 0; i < ps.num_owned(); ++i) {
    const double t = static_cast<double>(ps.global_id()[i]);
    const Vec3 dir = Vec3(std::cos(t), std::sin(t), std::cos(3.0 * t)).normalized();
    ps.position()[i] += dir * (0.95 * 0.4 * 0.1 / 2);
  }
  halo.update(ps, {ps.find_field("position")});
  EXPECT_FALSE(search.needs_rebuild(ps, comm));
  const Cloud c = gather_owned(ps, comm);
  const auto now = brute_force_neighbours(ps, c, s, box);
  for (int i = 0; i < ps.num_owned(); ++i) {
    const auto old = listed_gids(ps, listed, i);
    for (std::int64_t gid : now.at(ps.global_id()[i]))
      ASSERT_TRUE(old.count(gid) > 0) << "particle " << ps.global_id()[i] << " lost neighbour " << gid;
  }
  // One particle on the last rank moving beyond skin * a / 2 = 0.02 asks every rank to rebuild.
  if (comm.rank() == comm.size() - 1 && ps.num_owned() > 0) ps.position()[0] = built[0] + Vec3(0.025, 0.0, 0.0);
  EXPECT_TRUE(search.needs_rebuild(ps, comm));
}

TEST(Halo, RejectsCutoffBeyondThePeriodAndUnwrappedParticles) {
  const Communicator comm;
  const PeriodicBox box = periodic_xz();
  ParticleSet ps;
  fill_random(ps, 50, kLower, kUpper, 50 * comm.rank(), 11);
  EXPECT_THROW(Halo::build(ps, 0.7, box, comm), Error);  // period on z is 0.6
  EXPECT_THROW(Halo::build(ps, 0.0, box, comm), Error);
  if (comm.rank() == 0) ps.position()[3].x() = 2.5;  // outside, on one rank only
  EXPECT_THROW(Halo::build(ps, 0.1, box, comm), Error);
  box.wrap_owned(ps);
  EXPECT_NO_THROW(Halo::build(ps, 0.1, box, comm));
}

}  // namespace
}  // namespace ispg
