#pragma once
// Cell sorting: the permutation that orders particles by the grid cell containing them.
//
// Particles that are close in space then sit close in memory, which is what makes the
// neighbour search and every operator loop over neighbours fast (the neighbour search
// benchmark: 3x faster at 1e6 random particles; platform.md: 6x). Apply the permutation to the owned particles with
// ParticleSet::permute_owned(order) every k steps (k is the caller's parameter);
// permute_owned drops the ghosts, so rebuild the halo and the neighbour lists after it.
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

class ParticleSet;

/// How the cells are ordered. Within a cell particles keep their relative order.
/// benchmarks/neighbour_search.cpp measured both the same for the search at 1e5, 1e6
/// and 1e7 particles (within 5%, both 3x faster than unsorted at 1e6); x-fastest sorts
/// 5-10% faster, so it is the default.
enum class CellOrder {
  XFastest,  ///< cell index i + nx*(j + ny*k)
  Morton,    ///< Z-order curve of the cell coordinates
};

/// order[i] = index of the point that goes to position i: points [0, count) sorted by
/// the cell (edge >= cell_edge, over their bounding box) that contains them.
std::vector<int> cell_sort_order(const Vec3* positions, int count, double cell_edge, CellOrder order);

/// The same for the owned particles of ps; the result is ps.permute_owned()'s argument.
/// A cell edge near the search radius gives cells of a few tens of particles.
std::vector<int> cell_sort_order(const ParticleSet& ps, double cell_edge,
                                 CellOrder order = CellOrder::XFastest);

}  // namespace ispg
