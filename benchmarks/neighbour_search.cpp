// Neighbour search: seconds for cell-list build + query of all owned particles, with
// the particles in generation order, shuffled, and cell-sorted (x-fastest and Morton).
//
//   bench_neighbour_search [max_particles=1000000] [repeats=3]
//
// Sizes 1e5 and 1e6, and 1e7 (cell-sorted random cloud only) when max_particles >= 1e7.
// Clouds of N particles in the unit cube, about 40 neighbours each: uniformly random,
// and a lattice jittered by +-25% of its spacing. The sphere radius r gives
// (4/3) pi r^3 N = 40; the box half-width 0.806 r gives the same volume. "sort s" is
// cell_sort_order + ParticleSet::permute_owned, paid once every k steps by the caller.
// "mean index distance" is the mean |j - i| over the sphere list's entries: how far in
// memory the neighbours of particle i are, which every later loop over the list pays.
// Times are thread CPU seconds, the minimum over the repeats, i.e. a rebuild that reuses
// the list's memory as NeighbourSearch does in a time loop (the first build also pays
// the page faults of a fresh 160 MB list at 1e6). One process, one core.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <string>
#include <ctime>
#include <vector>

#include "benchmarks/bench_support.hpp"
#include "framework/neighbours/cell_sort.hpp"
#include "framework/neighbours/neighbour_search.hpp"
#include "framework/particles/particle_set.hpp"

namespace {

using ispg::Vec3;
// CPU time of this thread: on a machine shared with other work it is far steadier than
// wall-clock time (it still includes cache and memory-bandwidth contention).
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::vector<Vec3> random_cloud(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(n);
  for (auto& p : x) p = Vec3(u(rng), u(rng), u(rng));
  return x;
}

// The largest m^3 <= n lattice points, x fastest (the natural generation order).
std::vector<Vec3> jittered_lattice(int n, std::mt19937& rng) {
  const int m = static_cast<int>(std::floor(std::cbrt(static_cast<double>(n)) + 1e-9));
  return ispg::bench::jittered_cube_lattice(m, 0.25, rng);
}

struct Timing {
  double sort = 0.0;
  double sphere = 1e300;
  double box = 1e300;
  double mean_neighbours = 0.0;
  double index_distance = 0.0;
};

// How far in memory a particle's neighbours are from it: mean |j - i| over all entries
// of the list, the gather distance that every later operator loop over the list pays.
double mean_index_distance(const ispg::NeighbourList& list) {
  double sum = 0.0;
  for (int p = 0; p < list.num_points(); ++p)
    for (int k = list.begin(p); k < list.end(p); ++k) sum += std::abs(list.neighbours[k] - p);
  return sum / std::max<double>(1.0, static_cast<double>(list.num_entries()));
}

enum class Order { Generated, Shuffled, XFastest, Morton };
const char* order_name(Order o) {
  switch (o) {
    case Order::Generated: return "generated";
    case Order::Shuffled: return "shuffled";
    case Order::XFastest: return "cell-sorted x-fastest";
    case Order::Morton: return "cell-sorted Morton";
  }
  return "?";
}

Timing run(const std::vector<Vec3>& cloud, Order order, double radius, int repeats) {
  ispg::ParticleSet ps;
  ps.resize_owned(static_cast<int>(cloud.size()));
  ps.position() = cloud;
  std::iota(ps.global_id().begin(), ps.global_id().end(), 0);
  Timing t;
  if (order == Order::Shuffled) {
    std::vector<int> perm(cloud.size());
    std::iota(perm.begin(), perm.end(), 0);
    std::mt19937 rng(7);
    std::shuffle(perm.begin(), perm.end(), rng);
    ps.permute_owned(perm);
  } else if (order == Order::XFastest || order == Order::Morton) {
    const double t0 = cpu_seconds();
    const auto perm = ispg::cell_sort_order(
        ps, radius, order == Order::Morton ? ispg::CellOrder::Morton : ispg::CellOrder::XFastest);
    ps.permute_owned(perm);
    t.sort = cpu_seconds() - t0;
  }
  ispg::NeighbourSearch sphere(ispg::SearchSupport::sphere(radius));
  ispg::NeighbourSearch box(ispg::SearchSupport::box(Vec3::Constant(0.806 * radius)));
  for (int r = 0; r < repeats; ++r) {
    double t0 = cpu_seconds();
    const auto& list = sphere.build(ps);
    t.sphere = std::min(t.sphere, cpu_seconds() - t0);
    t.mean_neighbours = static_cast<double>(list.num_entries()) / std::max(1, list.num_points());
    t.index_distance = mean_index_distance(list);
    t0 = cpu_seconds();
    box.build(ps);
    t.box = std::min(t.box, cpu_seconds() - t0);
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const long max_particles = argc > 1 ? std::atol(argv[1]) : 1000000;
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  std::printf("Neighbour search, build + query of all particles (CPU seconds, min of %d)\n", repeats);
  std::printf("| cloud | N | order | sort s | sphere s | box s | neighbours/particle | mean index distance |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (long n : {100000L, 1000000L, 10000000L}) {
    if (n > max_particles) continue;
    for (const std::string cloud_name : {"random", "jittered lattice"}) {
      // 1e7 (on request only, ~4 GB): the two cell orders on the random cloud; the
      // unsorted search alone takes minutes there (platform.md: 103 s).
      if (n >= 10000000L && cloud_name != "random") continue;
      std::mt19937 rng(12345);
      const auto cloud = cloud_name == "random" ? random_cloud(static_cast<int>(n), rng)
                                                : jittered_lattice(static_cast<int>(n), rng);
      const double radius = std::cbrt(40.0 / (4.0 / 3.0 * M_PI * static_cast<double>(cloud.size())));
      for (Order order : {Order::Generated, Order::Shuffled, Order::XFastest, Order::Morton}) {
        if (cloud_name == "random" && order == Order::Shuffled) continue;  // already random
        if (n >= 10000000L && order == Order::Generated) continue;
        const Timing t = run(cloud, order, radius, repeats);
        std::printf("| %s | %zu | %s | %.3f | %.3f | %.3f | %.1f | %.0f |\n", cloud_name.c_str(), cloud.size(),
                    order_name(order), t.sort, t.sphere, t.box, t.mean_neighbours, t.index_distance);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
