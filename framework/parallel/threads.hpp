#pragma once
// Threads within one rank. The loops that run on one rank only (the colour curvature of
// geometry/surface/colour_curvature.cpp: surface tension refuses more ranks) share their
// points among OpenMP threads; OMP_NUM_THREADS sets how many (OpenMP's default: one per
// core). Everything else runs on one thread per rank.

namespace ispg {

/// The number of threads a parallel loop of this rank uses (1 without OpenMP).
int threads_per_rank();

}  // namespace ispg
