// The Voronoi volume correction of voronoi_volume_correction.hpp on the cube of
// cube_to_sphere.yaml (10 per edge, cell-centred), its outer layer held as a free surface:
//  - on the lattice every bounded cell is already its particle's volume, and the correction
//    leaves a zero move as it is;
//  - with the inner particles' moves jittered (0.15 spacings, seeded by global id), each
//    sweep count brings the cells at the moved positions closer to the particles' volumes
//    than the one before (1, 4, 16 sweeps; 16 to within 5% of the jitter's RMS), and the
//    held particles' moves are left alone;
//  - the moves on 2 ranks (4 sweeps) are those of one rank (a serial copy of the case on each rank),
//    which needs the ghosts' moves from their owners and the ghosts' changes summed into them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "framework/discretization/discretization.hpp"
#include "framework/run/simulation.hpp"
#include "geometry/cells/voronoi_cell_volumes.hpp"
#include "physics/incompressible/voronoi_volume_correction.hpp"
#include "tests/support/case_simulation.hpp"

namespace ispg {
namespace {

const std::string kCase = "tests/verification/cube_to_sphere.yaml";
constexpr double kHalfEdge = 0.5;
constexpr double kJitter = 0.15;

// A reproducible pseudo-random number in [-1, 1) from an integer (a 64-bit mix).
double hashed(std::uint64_t key) {
  key += 0x9e3779b97f4a7c15ULL;
  key = (key ^ (key >> 30)) * 0xbf58476d1ce4e5b9ULL;
  key = (key ^ (key >> 27)) * 0x94d049bb133111ebULL;
  key ^= key >> 31;
  return 2.0 * double(key >> 11) / double(1ULL << 53) - 1.0;
}

Vec3 jitter_direction(std::uint64_t id) { return Vec3(hashed(3 * id), hashed(3 * id + 1), hashed(3 * id + 2)); }

struct Outcome {
  std::vector<Vec3> move;  ///< by global id (every rank holds all)
  std::vector<char> held;  ///< by global id
  VoronoiCorrectionReport report;
};

// The outer layer held (free-surface flag), the others' moves jittered by `jitter` spacings,
// then corrected; the moves gathered by global id on every rank.
Outcome corrected_moves(const Communicator& comm, double jitter, int sweeps = 1, double step = 0.5) {
  const auto simulation = simulation_of_case(kCase, comm);
  Simulation& sim = *simulation;
  auto& ps = sim.particles();
  const int n = ps.num_owned();
  const double h = ps.spacing()[0];
  VoronoiVolumeCorrection correction(ps, sweeps, step);
  std::vector<char> held(n, 0);
  std::vector<Vec3> move(n, Vec3::Zero());
  for (int p = 0; p < n; ++p) {
    const Vec3& x = ps.position()[p];
    held[p] = x.cwiseAbs().maxCoeff() > kHalfEdge - h;
    if (held[p]) {
      ps.flags()[p] |= kFreeSurface;
      continue;
    }
    const auto id = static_cast<std::uint64_t>(ps.global_id()[p]);
    move[p] = jitter * h * jitter_direction(id);
  }
  sim.discretization().update_ghosts(ps, {ps.find_field("flags")});
  std::vector<char> held_local(held);
  for (int g = n; g < ps.num_local(); ++g) held_local.push_back((ps.flags()[g] & kFreeSurface) != 0);
  Outcome out;
  out.report = correction.apply(sim, held_local, 2 * h, {}, {}, move);
  const long long total = comm.sum(static_cast<long long>(n));
  std::vector<double> packed(4 * total, 0.0);
  for (int p = 0; p < n; ++p) {
    const auto id = ps.global_id()[p];
    for (int c = 0; c < 3; ++c) packed[4 * id + c] = move[p][c];
    packed[4 * id + 3] = held[p];
  }
  comm.sum_in_place(packed);
  out.move.resize(total);
  out.held.resize(total);
  for (long long i = 0; i < total; ++i) {
    out.move[i] = Vec3(packed[4 * i], packed[4 * i + 1], packed[4 * i + 2]);
    out.held[i] = packed[4 * i + 3] > 0.5;
  }
  return out;
}

// The lattice positions by global id (every rank).
std::vector<Vec3> lattice_positions(const Communicator& comm) {
  const auto simulation = simulation_of_case(kCase, comm);
  const auto& ps = simulation->particles();
  const long long total = comm.sum(static_cast<long long>(ps.num_owned()));
  std::vector<double> packed(3 * total, 0.0);
  for (int p = 0; p < ps.num_owned(); ++p)
    for (int c = 0; c < 3; ++c) packed[3 * ps.global_id()[p] + c] = ps.position()[p][c];
  comm.sum_in_place(packed);
  std::vector<Vec3> x(total);
  for (long long i = 0; i < total; ++i) x[i] = Vec3(packed[3 * i], packed[3 * i + 1], packed[3 * i + 2]);
  return x;
}

struct Violation {
  double worst = 0, rms = 0;
};

// |cell - h^3| / h^3 over the bounded cells of the unheld particles at x + move: the
// largest and the RMS.
Violation violation(const std::vector<Vec3>& x, const std::vector<Vec3>& move, const std::vector<char>& held,
                    double h) {
  std::vector<Vec3> moved(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) moved[i] = x[i] + move[i];
  const std::vector<double> cell = voronoi_cell_volumes(moved, static_cast<int>(moved.size()), 2 * h);
  Violation v;
  int count = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!held[i] && cell[i] > 0) {
      const double e = cell[i] / (h * h * h) - 1;
      v.worst = std::max(v.worst, std::abs(e));
      v.rms += e * e;
      ++count;
    }
  v.rms = std::sqrt(v.rms / std::max(count, 1));
  return v;
}

TEST(VoronoiVolumeCorrection, LeavesTheLatticeAlone) {
  Communicator comm;
  const Outcome o = corrected_moves(comm, 0.0);
  EXPECT_EQ(o.report.constraints, 8 * 8 * 8);
  EXPECT_LT(o.report.worst_before, 1e-9);
  double largest = 0;
  for (const Vec3& d : o.move) largest = std::max(largest, d.norm());
  EXPECT_LT(largest, 1e-12);
}

TEST(VoronoiVolumeCorrection, BringsJitteredCellsTowardsTheParticleVolume) {
  Communicator comm;
  const double h = 0.1;
  const std::vector<Vec3> x = lattice_positions(comm);
  const Outcome one = corrected_moves(comm, kJitter);
  // The jitter alone: the same moves without the correction.
  std::vector<Vec3> jitter(x.size(), Vec3::Zero());
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!one.held[i]) jitter[i] = kJitter * h * jitter_direction(i);
  const Violation before = violation(x, jitter, one.held, h);
  EXPECT_NEAR(one.report.worst_before, before.worst, 1e-12);
  EXPECT_GT(before.rms, 0.05);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (one.held[i]) {
      EXPECT_EQ(one.move[i].norm(), 0.0) << i;
    }
  }
  // Each sweep removes a share of the violation (the header's figures).
  double last = before.rms;
  for (int sweeps : {1, 4, 16}) {
    const Outcome o = sweeps == 1 ? one : corrected_moves(comm, kJitter, sweeps);
    const Violation after = violation(x, o.move, o.held, h);
    if (comm.is_root())
      std::printf("sweeps %2d (step 0.5): RMS %.4f -> %.4f, largest %.4f -> %.4f\n", sweeps, before.rms, after.rms,
                  before.worst, after.worst);
    EXPECT_LT(after.rms, 0.7 * last) << sweeps << " sweeps";
    last = after.rms;
  }
  EXPECT_LT(last, 0.05 * before.rms);
}

TEST(VoronoiVolumeCorrection, RanksAgreeWithOneRank) {
  Communicator comm;
  const Outcome distributed = corrected_moves(comm, kJitter, 4);
  const Outcome serial = corrected_moves(Communicator(MPI_COMM_SELF), kJitter, 4);
  ASSERT_EQ(distributed.move.size(), serial.move.size());
  double largest = 0;
  for (std::size_t i = 0; i < serial.move.size(); ++i)
    largest = std::max(largest, (distributed.move[i] - serial.move[i]).norm());
  EXPECT_LT(largest, 1e-13) << "on " << comm.size() << " ranks";
  EXPECT_EQ(distributed.report.constraints, serial.report.constraints);
}

}  // namespace
}  // namespace ispg
