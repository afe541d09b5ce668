#pragma once
// Cell sorting: the permutation that orders particles by the grid cell containing them.
//
// Particles that are close in space then sit close in memory, which is what makes the
// neighbour search and every operator loop over neighbours fast (platform.md measured a
// 6x gain at 1e6 particles). Apply the permutation to the owned particles with
// ParticleSet::permute_owned(order) every k steps (k is the caller's parameter);
// permute_owned drops the ghosts, so rebuild the halo and the neighbour lists after it.
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

class ParticleSet;

/// How the cells are ordered. Within a cell particles keep their relative order.
enum class CellOrder {
  XFastest,  ///< cell index i + nx*(j + ny*k): z-planes far apart in memory
  Morton,    ///< Z-order curve of the cell coordinates: neighbours close on all axes
};

/// order[i] = index of the point that goes to position i: points [0, count) sorted by
/// the cell (edge >= cell_edge, over their bounding box) that contains them.
std::vector<int> cell_sort_order(const Vec3* positions, int count, double cell_edge, CellOrder order);

/// The same for the owned particles of ps; the result is ps.permute_owned()'s argument.
/// A cell edge near the search radius gives cells of a few tens of particles.
std::vector<int> cell_sort_order(const ParticleSet& ps, double cell_edge,
                                 CellOrder order = CellOrder::Morton);

}  // namespace ispg
