#pragma once
// A uniform grid of cells over a set of points (a cell-linked list stored as CSR).
//
// The points are binned by a counting sort, so building is O(N + number of cells), and
// each cell's points are stored contiguously together with a copy of their positions:
// a query touches memory in cell order even when the points themselves are unsorted
// (platform.md: data locality matters more than the search algorithm). Cells are
// numbered x-fastest, so the three cells (i-1..i+1, j, k) of one row of a 3x3x3 stencil
// are one contiguous range of the sorted arrays.
//
// With cell edges e_d and a search radius a_d, every point within the radius of a query
// point lies within ceil(a_d / e_d) cells of the query point's cell on axis d (the
// 27 cells around it when e >= a).
#include <array>
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

class CellList {
 public:
  /// Bins points [0, count) of `positions` into cells whose edge on axis d is at least
  /// min_cell_edge[d] (> 0). The grid spans the points' bounding box. Edges are enlarged
  /// when needed to keep the number of cells at most about 4*count + 64 (sparse or
  /// widely spread clouds); queries adapt their stencil to the actual cell_edge(), so
  /// this never changes a result. Throws ispg::Error on
  /// a non-finite position or a non-positive edge.
  CellList(const Vec3* positions, int count, const Vec3& min_cell_edge);

  int num_points() const { return static_cast<int>(sorted_index_.size()); }
  int num_cells() const { return dims_[0] * dims_[1] * dims_[2]; }
  const std::array<int, 3>& dims() const { return dims_; }
  const Vec3& origin() const { return origin_; }
  const Vec3& cell_edge() const { return edge_; }

  /// Cell coordinates of x, clamped to the grid. Points outside the grid map to the
  /// nearest boundary cell, which keeps stencil queries correct for them: a point more
  /// than one cell outside has no neighbour in the grid, and the distance test rejects
  /// the candidates of the boundary cell.
  std::array<int, 3> cell_coords(const Vec3& x) const;
  int linear_index(int i, int j, int k) const { return i + dims_[0] * (j + dims_[1] * k); }

  /// Points of cell c are entries [cell_start()[c], cell_start()[c+1]) of sorted_index()
  /// (their indices in the input) and sorted_position() (copies of their positions).
  const std::vector<int>& cell_start() const { return cell_start_; }
  const std::vector<int>& sorted_index() const { return sorted_index_; }
  const std::vector<Vec3>& sorted_position() const { return sorted_position_; }

 private:
  Vec3 origin_ = Vec3::Zero();
  Vec3 edge_ = Vec3::Ones();
  Vec3 inverse_edge_ = Vec3::Ones();
  std::array<int, 3> dims_{{1, 1, 1}};
  std::vector<int> cell_start_;
  std::vector<int> sorted_index_;
  std::vector<Vec3> sorted_position_;
};

}  // namespace ispg
