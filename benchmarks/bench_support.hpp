#pragma once
// What the benchmark programs share: a wall-clock timer and the jittered cube lattice they
// time on.
#include <chrono>
#include <random>
#include <vector>

#include "framework/core/types.hpp"

namespace ispg::bench {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The cell centres of an n^3 lattice of spacing 1/n filling the unit cube, x fastest, each
/// moved by a uniform random amount in [-jitter, jitter] spacings along each axis (drawn
/// from rng in that order).
inline std::vector<Vec3> jittered_cube_lattice(int n, double jitter, std::mt19937& rng) {
  const double h = 1.0 / n;
  std::uniform_real_distribution<double> offset(-jitter * h, jitter * h);
  std::vector<Vec3> x;
  x.reserve(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        x.emplace_back((i + 0.5) * h + offset(rng), (j + 0.5) * h + offset(rng), (k + 0.5) * h + offset(rng));
  return x;
}

}  // namespace ispg::bench
