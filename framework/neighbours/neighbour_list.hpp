#pragma once
// Neighbour lists in compressed-row form. Row p lists the local indices of the particles
// (owned or ghost) within the search radius of evaluation point p, the point itself
// included when it is a particle. Shape-function tables use the same layout.
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

struct NeighbourList {
  std::vector<int> offsets{0};         ///< size num_points()+1
  std::vector<LocalIndex> neighbours;  ///< local particle indices

  int num_points() const { return static_cast<int>(offsets.size()) - 1; }
  int begin(int p) const { return offsets[p]; }
  int end(int p) const { return offsets[p + 1]; }
  int count(int p) const { return offsets[p + 1] - offsets[p]; }
  std::size_t num_entries() const { return neighbours.size(); }
};

}  // namespace ispg
