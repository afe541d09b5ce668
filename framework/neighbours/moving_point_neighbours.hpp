#pragma once
// Neighbour rows for evaluation points that move a little between evaluations (the Newton
// steps of a level-set search, say): searched once over the support plus a margin, and kept
// while each point stays within the margin of where its row was searched; a point that has
// moved farther is searched again on its own, around where it is. Every particle within the
// support of a point's current position is in its row either way (the row lists some beyond
// it, which the caller's kernel support test discards), so sums over the rows are those of a
// fresh search at every evaluation. The rows are in cell traversal order, like
// find_neighbours' (neighbour_search.hpp).
#include <utility>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/neighbours/cell_list.hpp"
#include "framework/neighbours/neighbour_list.hpp"

namespace ispg {

class MovingPointNeighbours {
 public:
  /// Rows of the points `origin` among the particles binned in `cells` (kept by reference:
  /// it must outlive this object) for a spherical support of radius `support`, searched over
  /// support (1 + margin_fraction).
  MovingPointNeighbours(const CellList& cells, const std::vector<Vec3>& origin, double support,
                        double margin_fraction);

  /// Makes the rows of `points` hold at their positions y[p] (searches the moved ones again).
  void follow(const std::vector<Vec3>& y, const std::vector<int>& points);

  /// Point p's row, as [first, last) of particle indices.
  std::pair<const LocalIndex*, const LocalIndex*> row(int p) const;

  /// How many points have been searched again since the construction.
  int searched_again() const { return static_cast<int>(moved_.size()); }

 private:
  const CellList& cells_;
  std::vector<Vec3> origin_;  ///< where each point's row was searched
  double margin_, reach_;     ///< reach_ = support + margin_
  NeighbourList list_;
  std::vector<int> moved_row_;  ///< index into moved_, or -1
  std::vector<std::vector<LocalIndex>> moved_;
};

}  // namespace ispg
