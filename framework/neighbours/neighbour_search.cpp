#include "framework/neighbours/neighbour_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

namespace {

std::string describe(const Vec3& x) {
  std::ostringstream s;
  s << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return s.str();
}

void check_support(const SearchSupport& support, const char* who) {
  for (int d = 0; d < 3; ++d)
    if (!(support.radius[d] > 0.0) || !std::isfinite(support.radius[d]))
      throw Error(std::string(who) + ": support radius on axis " + std::to_string(d) + " is " +
                  std::to_string(support.radius[d]) + "; it must be a finite positive length");
}

// Cells of edge radius/2 (a 5x5x5 stencil) test 15.6 r^3 of candidates instead of
// 27 r^3, yet measured 5-30% slower than cells of edge r at 1e5 and 1e6 particles
// (benchmarks/neighbour_search.cpp): 25 short ranges cost more loop overhead than the
// distance tests they save.
constexpr double kCellsPerRadius = 1.0;

bool is_sphere(const SearchSupport& support) {
  return support.shape == SupportShape::Ellipsoid && support.radius.x() == support.radius.y() &&
         support.radius.x() == support.radius.z();
}

// How many cells the stencil reaches out on each axis so that it covers the radius.
// CellList makes its edges a relative 1e-8 longer than asked for, so a list built with
// edge = radius/m gives m here; the 1e-9 leaves room for the rounding of cell_coords()
// (at most 3.5e-10 of a cell, see cell_list.cpp).
std::array<int, 3> stencil_reach(const CellList& cells, const SearchSupport& support) {
  std::array<int, 3> reach{};
  for (int d = 0; d < 3; ++d)
    reach[d] = std::max(1, static_cast<int>(std::ceil(support.radius[d] / cells.cell_edge()[d] * (1.0 + 1e-9))));
  return reach;
}

// Rows after which the neighbour array is reserved from their mean length.
constexpr int kSampleRows = 1000;

// The candidate loop, specialised per shape so that the membership test is inlined.
// `inside(r)` decides membership of r = x_particle - x_point. Candidates are written
// without a branch (the test result advances the write position), because with about
// one candidate in six accepted a branch would be mispredicted often.
template <class Inside>
void search(const CellList& cells, const Vec3* points, int num_points, const std::array<int, 3>& reach,
            Inside inside, NeighbourList& list) {
  // clear() keeps the capacity: a rebuilt list reuses its memory (no page faults).
  list.offsets.clear();
  list.offsets.push_back(0);
  list.neighbours.clear();
  list.offsets.reserve(static_cast<std::size_t>(num_points) + 1);
  const auto& dims = cells.dims();
  const auto& start = cells.cell_start();
  const auto& index = cells.sorted_index();
  const auto& position = cells.sorted_position();
  std::vector<int> row;
  for (int p = 0; p < num_points; ++p) {
    const Vec3 q = points[p];
    if (!q.allFinite())
      throw Error("find_neighbours: evaluation point " + std::to_string(p) +
                  " has a non-finite position " + describe(q));
    const auto c = cells.cell_coords(q);
    const int i0 = std::max(c[0] - reach[0], 0), i1 = std::min(c[0] + reach[0], dims[0] - 1);
    const int j0 = std::max(c[1] - reach[1], 0), j1 = std::min(c[1] + reach[1], dims[1] - 1);
    const int k0 = std::max(c[2] - reach[2], 0), k1 = std::min(c[2] + reach[2], dims[2] - 1);
    std::size_t candidates = 0;
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j)
        candidates += static_cast<std::size_t>(start[cells.linear_index(i1, j, k) + 1] -
                                               start[cells.linear_index(i0, j, k)]);
    if (row.size() < candidates) row.resize(2 * candidates);
    int found = 0;
    for (int k = k0; k <= k1; ++k) {
      for (int j = j0; j <= j1; ++j) {
        // Cells i0..i1 of this row are consecutive in x-fastest numbering.
        const int s_end = start[cells.linear_index(i1, j, k) + 1];
        for (int s = start[cells.linear_index(i0, j, k)]; s < s_end; ++s) {
          row[found] = index[s];
          found += inside(position[s] - q) ? 1 : 0;
        }
      }
    }
    list.neighbours.insert(list.neighbours.end(), row.begin(), row.begin() + found);
    list.offsets.push_back(static_cast<int>(list.neighbours.size()));
    // Reserve once from the first rows' mean, instead of repeated regrowth of a list
    // that reaches tens of millions of entries.
    if (p == kSampleRows && num_points > 2 * kSampleRows)
      list.neighbours.reserve(static_cast<std::size_t>(1.1 * static_cast<double>(list.neighbours.size()) /
                                                       (p + 1) * num_points));
  }
}

}  // namespace

bool SearchSupport::contains(const Vec3& r) const {
  switch (shape) {
    case SupportShape::Box:
      return std::abs(r.x()) < radius.x() && std::abs(r.y()) < radius.y() &&
             std::abs(r.z()) < radius.z();
    case SupportShape::Ellipsoid:
      // |r|^2 < a^2 for a sphere is exact for exactly representable distances, so a
      // lattice point at exactly the radius is reliably excluded.
      if (radius.x() == radius.y() && radius.x() == radius.z())
        return r.squaredNorm() < radius.x() * radius.x();
      return r.cwiseQuotient(radius).squaredNorm() < 1.0;
  }
  return false;
}

void find_neighbours(const CellList& cells, const Vec3* points, int num_points, const SearchSupport& support,
                     NeighbourList& out) {
  check_support(support, "find_neighbours");
  const auto reach = stencil_reach(cells, support);
  if (support.shape == SupportShape::Box) {
    const Vec3 a = support.radius;
    search(
        cells, points, num_points, reach,
        [a](const Vec3& r) {
          // & rather than && : no branches in the candidate loop.
          return (std::abs(r.x()) < a.x()) & (std::abs(r.y()) < a.y()) & (std::abs(r.z()) < a.z());
        },
        out);
  } else if (is_sphere(support)) {
    const double a2 = support.radius.x() * support.radius.x();
    search(cells, points, num_points, reach, [a2](const Vec3& r) { return r.squaredNorm() < a2; }, out);
  } else {
    const SearchSupport s = support;
    search(cells, points, num_points, reach, [s](const Vec3& r) { return s.contains(r); }, out);
  }
}

NeighbourList find_neighbours(const CellList& cells, const Vec3* points, int num_points,
                              const SearchSupport& support) {
  NeighbourList list;
  find_neighbours(cells, points, num_points, support, list);
  return list;
}

NeighbourList find_neighbours(const std::vector<Vec3>& particles, const std::vector<Vec3>& points,
                              const SearchSupport& support) {
  check_support(support, "find_neighbours");
  const CellList cells(particles.data(), static_cast<int>(particles.size()),
                       support.radius / kCellsPerRadius);
  return find_neighbours(cells, points.data(), static_cast<int>(points.size()), support);
}

NeighbourSearch::NeighbourSearch(const SearchSupport& support, double skin)
    : support_(support), skin_(skin) {
  check_support(support, "NeighbourSearch");
  if (!(skin >= 0.0) || !std::isfinite(skin))
    throw Error("NeighbourSearch: skin is " + std::to_string(skin) +
                "; it must be a finite fraction >= 0 of the support (typically 0.1-0.3)");
}

const NeighbourList& NeighbourSearch::build(const ParticleSet& ps) {
  const auto& x = ps.position();
  const SearchSupport searched = search_support();
  const CellList cells(x.data(), ps.num_local(), searched.radius / kCellsPerRadius);
  find_neighbours(cells, x.data(), ps.num_owned(), searched, list_);
  built_positions_.assign(x.begin(), x.begin() + ps.num_owned());
  built_ = true;
  return list_;
}

NeighbourList NeighbourSearch::query(const ParticleSet& ps, const std::vector<Vec3>& points) const {
  const auto& x = ps.position();
  const SearchSupport searched = search_support();
  const CellList cells(x.data(), ps.num_local(), searched.radius / kCellsPerRadius);
  return find_neighbours(cells, points.data(), static_cast<int>(points.size()), searched);
}

bool NeighbourSearch::needs_rebuild(const ParticleSet& ps) const {
  if (!built_ || static_cast<int>(built_positions_.size()) != ps.num_owned()) return true;
  // Two particles approach each other by at most twice the largest displacement, so
  // the list stays complete while every displacement is within half the skin.
  const Vec3 allowed = support_.radius * (0.5 * skin_);
  const auto& x = ps.position();
  for (int i = 0; i < ps.num_owned(); ++i) {
    const Vec3 moved = (x[i] - built_positions_[i]).cwiseAbs();
    // Comparisons are written so that a NaN displacement also asks for a rebuild.
    if (skin_ == 0.0) {
      if (!(moved.squaredNorm() == 0.0)) return true;
    } else if (support_.shape == SupportShape::Ellipsoid) {
      // |r ./ a| is a norm, so it changes by at most |displacement ./ a| per particle.
      if (!(moved.cwiseQuotient(allowed).squaredNorm() <= 1.0)) return true;
    } else if (!(moved.array() <= allowed.array()).all()) {
      return true;
    }
  }
  return false;
}

void sort_rows(NeighbourList& list) {
  for (int p = 0; p < list.num_points(); ++p)
    std::sort(list.neighbours.begin() + list.begin(p), list.neighbours.begin() + list.end(p));
}

bool NeighbourSearch::needs_rebuild(const ParticleSet& ps, const Communicator& comm) const {
  return comm.any(needs_rebuild(ps));
}

}  // namespace ispg
