#include "framework/neighbours/moving_point_neighbours.hpp"

#include "framework/core/error.hpp"
#include "framework/neighbours/neighbour_search.hpp"

namespace ispg {

MovingPointNeighbours::MovingPointNeighbours(const CellList& cells, const std::vector<Vec3>& origin, double support,
                                             double margin_fraction)
    : cells_(cells), origin_(origin), margin_(margin_fraction * support), reach_(support + margin_),
      moved_row_(origin.size(), -1) {
  if (!(support > 0) || !(margin_fraction >= 0))
    throw Error("moving point neighbours: the support must be > 0 and the margin >= 0");
  list_ = find_neighbours(cells, origin.data(), static_cast<int>(origin.size()), SearchSupport::sphere(reach_));
}

void MovingPointNeighbours::follow(const std::vector<Vec3>& y, const std::vector<int>& points) {
  std::vector<Vec3> at;
  std::vector<int> who;
  for (int p : points)
    if ((y[p] - origin_[p]).norm() > margin_) {
      at.push_back(y[p]);
      who.push_back(p);
    }
  if (at.empty()) return;
  // A moved point's new row is searched around y over the same enlarged reach, so that it
  // too holds while the point stays within the margin of y; it replaces any earlier one.
  const NeighbourList extra = find_neighbours(cells_, at.data(), static_cast<int>(at.size()), SearchSupport::sphere(reach_));
  for (std::size_t i = 0; i < who.size(); ++i) {
    const int k = static_cast<int>(i);
    moved_row_[who[i]] = static_cast<int>(moved_.size());
    moved_.emplace_back(extra.neighbours.begin() + extra.begin(k), extra.neighbours.begin() + extra.end(k));
    origin_[who[i]] = at[i];
  }
}

std::pair<const LocalIndex*, const LocalIndex*> MovingPointNeighbours::row(int p) const {
  if (moved_row_[p] >= 0) {
    const std::vector<LocalIndex>& r = moved_[moved_row_[p]];
    return {r.data(), r.data() + r.size()};
  }
  return {list_.neighbours.data() + list_.begin(p), list_.neighbours.data() + list_.end(p)};
}

}  // namespace ispg
