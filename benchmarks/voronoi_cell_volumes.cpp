// Cost of the Voronoi cell volumes (geometry/cells/voronoi_cell_volumes.hpp: the density
// measure `density_measure: voronoi` and the metric `voronoi_volume` of module
// incompressible) per particle on a jittered n^3 cube lattice (default 20^3), against the
// neighbour search of a linear-basis support (1.5 h) on the same points. Also prints how many
// cells were bounded against the (n - 2)^3 inside the hull, and their mean volume over h^3.
//
//   bench_voronoi_cell_volumes [n=20] [repetitions=5]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "benchmarks/bench_support.hpp"
#include "framework/neighbours/neighbour_search.hpp"
#include "geometry/cells/voronoi_cell_volumes.hpp"

using ispg::bench::seconds_since;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::max(3, std::atoi(argv[1])) : 20;
  const int repetitions = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const double h = 1.0 / n;
  std::mt19937 rng(7);
  const std::vector<ispg::Vec3> x = ispg::bench::jittered_cube_lattice(n, 0.1, rng);

  double best_search = 1e300, best_cells = 1e300;
  std::vector<double> cells;
  for (int r = 0; r < repetitions; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    const ispg::NeighbourList list = ispg::find_neighbours(x, x, ispg::SearchSupport::sphere(1.5 * h));
    best_search = std::min(best_search, seconds_since(t0));
    t0 = std::chrono::steady_clock::now();
    cells = ispg::voronoi_cell_volumes(x, static_cast<int>(x.size()), 2.0 * h);
    best_cells = std::min(best_cells, seconds_since(t0));
  }
  int bounded = 0;
  double sum = 0;
  for (const double v : cells)
    if (v > 0) {
      ++bounded;
      sum += v;
    }
  const double per = 1e6 / static_cast<double>(x.size());
  std::printf("particles %zu\n", x.size());
  std::printf("neighbour search (1.5 h) %.4f s  (%.3f us/particle), best of %d\n", best_search, best_search * per,
              repetitions);
  std::printf("Voronoi cell volumes     %.4f s  (%.3f us/particle), best of %d\n", best_cells, best_cells * per,
              repetitions);
  std::printf("bounded cells %d (inside the hull %d), mean volume / h^3 %.6f\n", bounded, (n - 2) * (n - 2) * (n - 2),
              bounded > 0 ? sum / bounded / (h * h * h) : 0.0);
  return 0;
}
