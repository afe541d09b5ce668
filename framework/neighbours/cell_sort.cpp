#include "framework/neighbours/cell_sort.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "framework/neighbours/cell_list.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

namespace {

// Spreads the low 21 bits of v so that two zero bits follow each of them.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// CellList keeps at most 2^20 cells per axis, so 21 bits per axis suffice.
std::uint64_t morton_key(int i, int j, int k) {
  return spread_bits(static_cast<std::uint64_t>(i)) | spread_bits(static_cast<std::uint64_t>(j)) << 1 |
         spread_bits(static_cast<std::uint64_t>(k)) << 2;
}

}  // namespace

std::vector<int> cell_sort_order(const Vec3* positions, int count, double cell_edge, CellOrder order) {
  const CellList cells(positions, count, Vec3::Constant(cell_edge));
  if (order == CellOrder::XFastest) return cells.sorted_index();

  // Morton: order the non-empty cells by key, then concatenate their particle ranges.
  const auto& start = cells.cell_start();
  const auto& dims = cells.dims();
  std::vector<std::pair<std::uint64_t, int>> keyed;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const int c = cells.linear_index(i, j, k);
        if (start[c + 1] > start[c]) keyed.emplace_back(morton_key(i, j, k), c);
      }
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> result;
  result.reserve(count);
  const auto& index = cells.sorted_index();
  for (const auto& kc : keyed)
    result.insert(result.end(), index.begin() + start[kc.second], index.begin() + start[kc.second + 1]);
  return result;
}

std::vector<int> cell_sort_order(const ParticleSet& ps, double cell_edge, CellOrder order) {
  return cell_sort_order(ps.position().data(), ps.num_owned(), cell_edge, order);
}

}  // namespace ispg
