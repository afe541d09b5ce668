// Cost of free-surface detection (physics/incompressible/free_surface_detection.hpp) per
// owned particle on a jittered n^3 cube lattice (default 50^3), spherical search support
// 2.1 h, against the neighbour search that precedes it. Also prints how many particles
// were flagged against the 6 n^2 - 12 n + 8 of the outer layer.
//
//   bench_free_surface_detection [n=50] [repetitions=5]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "benchmarks/bench_support.hpp"
#include "framework/neighbours/neighbour_search.hpp"
#include "physics/incompressible/free_surface_detection.hpp"

using ispg::bench::seconds_since;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 50;
  const int repetitions = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const double h = 1.0 / n;
  std::mt19937 rng(7);
  const std::vector<ispg::Vec3> x = ispg::bench::jittered_cube_lattice(n, 0.1, rng);
  const std::vector<double> spacing(x.size(), h);

  double best_search = 1e300, best_detect = 1e300;
  ispg::NeighbourList list;
  ispg::FreeSurfaceResult result;
  for (int r = 0; r < repetitions; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    list = ispg::find_neighbours(x, x, ispg::SearchSupport::sphere(2.1 * h));
    best_search = std::min(best_search, seconds_since(t0));
    t0 = std::chrono::steady_clock::now();
    result = ispg::detect_free_surface(x, spacing, list);
    best_detect = std::min(best_detect, seconds_since(t0));
  }
  const double per = 1e6 / static_cast<double>(x.size());
  std::printf("particles %zu, neighbours per particle %.1f\n", x.size(),
              static_cast<double>(list.num_entries()) / static_cast<double>(x.size()));
  std::printf("neighbour search   %.4f s  (%.3f us/particle), best of %d\n", best_search, best_search * per,
              repetitions);
  std::printf("free-surface detect %.4f s  (%.3f us/particle), best of %d\n", best_detect, best_detect * per,
              repetitions);
  std::printf("flagged %d, outer layer %d\n", result.num_surface, 6 * n * n - 12 * n + 8);
  return 0;
}
