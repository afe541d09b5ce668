#include "framework/neighbours/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/core/error.hpp"

namespace ispg {

namespace {

// Cell edges are made this much longer than asked for, so that rounding in
// cell_coords() can never put two points closer than the requested edge two cells
// apart (the relative rounding error there is a few ulps times the number of cells per
// axis, at most kMaxCellsPerAxis * 3.3e-16 = 3.5e-10).
constexpr double kEdgeMargin = 1e-8;
constexpr int kMaxCellsPerAxis = 1 << 20;

std::string describe(const Vec3& x) {
  std::ostringstream s;
  s << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return s.str();
}

}  // namespace

CellList::CellList(const Vec3* positions, int count, const Vec3& min_cell_edge) {
  for (int d = 0; d < 3; ++d)
    if (!(min_cell_edge[d] > 0.0) || !std::isfinite(min_cell_edge[d]))
      throw Error("CellList: the cell edge on axis " + std::to_string(d) + " is " +
                  std::to_string(min_cell_edge[d]) + "; it must be a finite positive length");
  if (count < 0) throw Error("CellList: negative point count " + std::to_string(count));

  Vec3 lower = Vec3::Constant(0.0);
  Vec3 upper = Vec3::Constant(0.0);
  if (count > 0) {
    lower = upper = positions[0];
    for (int p = 0; p < count; ++p) {
      const Vec3& x = positions[p];
      if (!x.allFinite())
        throw Error("CellList: point " + std::to_string(p) + " has a non-finite position " +
                    describe(x));
      lower = lower.cwiseMin(x);
      upper = upper.cwiseMax(x);
    }
  }
  origin_ = lower;
  const Vec3 extent = upper - lower;

  // Enough cells to cover the extent with edges >= the requested edge, but never so
  // many that empty cells dominate the memory and the build time.
  const double max_cells = 4.0 * count + 64.0;
  Vec3 edge = min_cell_edge * (1.0 + kEdgeMargin);
  for (;;) {
    double cells = 1.0;
    for (int d = 0; d < 3; ++d) {
      const double n = std::floor(extent[d] / edge[d]);
      dims_[d] = static_cast<int>(std::clamp(n, 1.0, static_cast<double>(kMaxCellsPerAxis)));
      // The edge that spreads dims_ cells over the extent, never below the minimum.
      edge_[d] = std::max(edge[d], extent[d] / dims_[d]);
      cells *= dims_[d];
    }
    if (cells <= max_cells) break;
    edge *= std::cbrt(cells / max_cells) * 1.01;
  }
  inverse_edge_ = edge_.cwiseInverse();

  // Counting sort of the points by cell.
  const int ncells = num_cells();
  std::vector<int> cell_of(count);
  cell_start_.assign(ncells + 1, 0);
  for (int p = 0; p < count; ++p) {
    const auto c = cell_coords(positions[p]);
    cell_of[p] = linear_index(c[0], c[1], c[2]);
    ++cell_start_[cell_of[p] + 1];
  }
  for (int c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_index_.resize(count);
  sorted_position_.resize(count);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int p = 0; p < count; ++p) {
    const int slot = fill[cell_of[p]]++;
    sorted_index_[slot] = p;
    sorted_position_[slot] = positions[p];
  }
}

std::array<int, 3> CellList::cell_coords(const Vec3& x) const {
  std::array<int, 3> c{};
  for (int d = 0; d < 3; ++d) {
    // Clamp in floating point first: a far-away query point must not overflow the int.
    const double t = std::floor((x[d] - origin_[d]) * inverse_edge_[d]);
    c[d] = static_cast<int>(std::clamp(t, 0.0, static_cast<double>(dims_[d] - 1)));
  }
  return c;
}

}  // namespace ispg
