#include "framework/parallel/partition.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "framework/core/error.hpp"
#include "framework/parallel/collective_error.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

namespace {

constexpr int kBins = 64;
constexpr int kMaxRounds = 40;
const double kInf = std::numeric_limits<double>::infinity();

// A node of the tree that still has to be split, with the state of its cut search.
struct Split {
  int node = 0;
  int first_part = 0;
  int num_parts = 1;
  BoundingBox region;
  int axis = 0;
  double target = 0.0;        // weight wanted below the cut
  double lo = 0.0, hi = 0.0;  // search interval [lo, hi) (closed at hi while closed_hi)
  bool closed_hi = true;
  double below = 0.0;         // weight of the node's points below lo
  double bin_weight = 0.0;    // weight inside [lo, hi)
  bool searching = true;
  double cut = 0.0;
};

// Any value inside the region on `axis`, for a part without points.
double some_point_of(const BoundingBox& region, int axis) {
  const double a = region.lower[axis], b = region.upper[axis];
  if (std::isfinite(a) && std::isfinite(b)) return 0.5 * (a + b);
  if (std::isfinite(a)) return a + 1.0;
  if (std::isfinite(b)) return b - 1.0;
  return 0.0;
}

void allreduce(std::vector<double>& v, MPI_Op op, const Communicator& comm) {
  if (!v.empty())
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, op, comm.raw());
}

}  // namespace

Partition::Partition() : nodes_(1), regions_{BoundingBox::everything()} { nodes_[0].part = 0; }

Partition Partition::compute(const ParticleSet& ps, const Communicator& comm) {
  return compute(ps.position().data(), ps.num_owned(), comm.size(), comm);
}

Partition Partition::compute(const Vec3* x, int count, int num_parts, const Communicator& comm,
                             const double* weights) {
  if (num_parts < 1)
    throw Error("Partition::compute: asked for " + std::to_string(num_parts) +
                " parts; the number of parts must be at least 1");
  std::string problem;
  for (int i = 0; i < count && problem.empty(); ++i)
    if (!x[i].allFinite() || (weights && !(weights[i] >= 0.0 && std::isfinite(weights[i]))))
      problem = "Partition::compute: point " + std::to_string(i) +
                " has a non-finite position or a weight that is not finite and >= 0";
  throw_if_any_rank(problem, comm);
  auto weight = [weights](int i) { return weights ? weights[i] : 1.0; };

  Partition p;
  p.num_parts_ = num_parts;
  p.nodes_.assign(1, Node{});
  p.regions_.assign(num_parts, BoundingBox{});
  std::vector<int> node_of(count, 0);
  std::vector<Split> level;
  auto add = [&p, &level](int node, int first, int n, const BoundingBox& region) {
    if (n == 1) {
      p.nodes_[node].part = first;
      p.regions_[first] = region;
    } else {
      Split s;
      s.node = node;
      s.first_part = first;
      s.num_parts = n;
      s.region = region;
      level.push_back(s);
    }
  };
  add(0, 0, num_parts, BoundingBox::everything());

  while (!level.empty()) {
    const int A = static_cast<int>(level.size());
    std::vector<int> slot_of_node(p.nodes_.size(), -1);
    for (int a = 0; a < A; ++a) slot_of_node[level[a].node] = a;

    // Extent and weight of each node's points; max is reduced as min of the negation.
    std::vector<double> extent(6 * static_cast<std::size_t>(A), kInf), total(2 * static_cast<std::size_t>(A), 0.0);
    for (int i = 0; i < count; ++i) {
      const int a = slot_of_node[node_of[i]];
      if (a < 0) continue;
      for (int d = 0; d < 3; ++d) {
        extent[6 * a + d] = std::min(extent[6 * a + d], x[i][d]);
        extent[6 * a + 3 + d] = std::min(extent[6 * a + 3 + d], -x[i][d]);
      }
      total[2 * a] += weight(i);
      total[2 * a + 1] += 1.0;
    }
    allreduce(extent, MPI_MIN, comm);
    allreduce(total, MPI_SUM, comm);
    for (int a = 0; a < A; ++a) {
      Split& s = level[a];
      if (total[2 * a + 1] == 0.0) {  // no points: any cut inside the region
        s.searching = false;
        s.cut = some_point_of(s.region, 0);
        continue;
      }
      double longest = -1.0;
      for (int d = 0; d < 3; ++d) {
        const double e = -extent[6 * a + 3 + d] - extent[6 * a + d];
        if (e > longest) {
          longest = e;
          s.axis = d;
        }
      }
      s.lo = extent[6 * a + s.axis];
      s.hi = -extent[6 * a + 3 + s.axis];
      s.target = total[2 * a] * (s.num_parts / 2) / s.num_parts;
      s.bin_weight = total[2 * a];
    }

    // Narrow each search interval to the histogram bin that holds the target weight.
    std::vector<double> edges(static_cast<std::size_t>(A) * (kBins + 1));
    for (int round = 0; round < kMaxRounds; ++round) {
      bool any = false;
      for (int a = 0; a < A; ++a) {
        any = any || level[a].searching;
        for (int b = 0; b <= kBins; ++b)
          edges[a * (kBins + 1) + b] = level[a].lo + (level[a].hi - level[a].lo) * b / kBins;
        edges[a * (kBins + 1) + kBins] = level[a].hi;  // exactly, whatever the rounding above
      }
      if (!any) break;
      std::vector<double> hist(2 * static_cast<std::size_t>(A) * kBins, 0.0);  // weights, then counts
      for (int i = 0; i < count; ++i) {
        const int a = slot_of_node[node_of[i]];
        if (a < 0 || !level[a].searching) continue;
        const Split& s = level[a];
        const double xi = x[i][s.axis];
        if (xi < s.lo || xi > s.hi || (xi == s.hi && !s.closed_hi)) continue;
        const double* e = &edges[a * (kBins + 1)];
        const int b = std::clamp(static_cast<int>(std::upper_bound(e + 1, e + kBins, xi) - (e + 1)), 0, kBins - 1);
        hist[(2 * a) * kBins + b] += weight(i);
        hist[(2 * a + 1) * kBins + b] += 1.0;
      }
      allreduce(hist, MPI_SUM, comm);
      for (int a = 0; a < A; ++a) {
        Split& s = level[a];
        if (!s.searching) continue;
        const double* w = &hist[(2 * a) * kBins];
        const double* n = &hist[(2 * a + 1) * kBins];
        int k = -1;
        double cum = s.below;
        for (int b = 0; b < kBins && k < 0; ++b) {
          if (cum + w[b] >= s.target)
            k = b;
          else
            cum += w[b];
        }
        if (k < 0) {  // rounding left the target above the total: take the last bin
          k = kBins - 1;
          cum -= w[k];
        }
        const double* e = &edges[a * (kBins + 1)];
        s.closed_hi = s.closed_hi && k == kBins - 1;
        s.lo = e[k];
        s.hi = e[k + 1];
        s.below = cum;
        s.bin_weight = w[k];
        const double width_floor = 1e-13 * std::max({1.0, std::abs(s.lo), std::abs(s.hi)});
        const bool exact = s.below == s.target || s.below + s.bin_weight == s.target;
        if (n[k] <= 1.0 || exact || s.hi - s.lo <= width_floor || round == kMaxRounds - 1) {
          s.searching = false;
          // The bin's points all go above (cut at lo) or all below (cut at hi).
          s.cut = (s.target - s.below <= s.below + s.bin_weight - s.target) ? s.lo : s.hi;
          if (s.cut == s.hi && s.closed_hi) s.cut = std::nextafter(s.hi, kInf);
        }
      }
    }

    // Move each cut to the middle of the gap between the points on either side of it,
    // so that lattice planes are not cut through and small motions do not flip owners.
    std::vector<double> gap(2 * static_cast<std::size_t>(A), kInf);  // -max below, min above
    for (int i = 0; i < count; ++i) {
      const int a = slot_of_node[node_of[i]];
      if (a < 0) continue;
      const double xi = x[i][level[a].axis];
      if (xi < level[a].cut)
        gap[2 * a] = std::min(gap[2 * a], -xi);
      else
        gap[2 * a + 1] = std::min(gap[2 * a + 1], xi);
    }
    allreduce(gap, MPI_MIN, comm);
    // Weighted sums may round differently on different ranks; rank 0's cuts are the tree.
    std::vector<double> cuts(2 * static_cast<std::size_t>(A));
    for (int a = 0; a < A; ++a) {
      const double below = -gap[2 * a], above = gap[2 * a + 1];
      double cut = level[a].cut;
      if (std::isfinite(below) && std::isfinite(above)) {
        cut = 0.5 * (below + above);
        if (!(cut > below)) cut = above;
      }
      cuts[2 * a] = level[a].axis;
      cuts[2 * a + 1] = cut;
    }
    MPI_Bcast(cuts.data(), static_cast<int>(cuts.size()), MPI_DOUBLE, 0, comm.raw());

    std::vector<Split> current;
    current.swap(level);
    for (int a = 0; a < A; ++a) {
      const Split& s = current[a];
      const int axis = static_cast<int>(cuts[2 * a]);
      const double cut = cuts[2 * a + 1];
      const int below_node = static_cast<int>(p.nodes_.size());
      p.nodes_.resize(p.nodes_.size() + 2);
      Node& node = p.nodes_[s.node];
      node.axis = axis;
      node.cut = cut;
      node.below = below_node;
      node.above = below_node + 1;
      BoundingBox below_region = s.region, above_region = s.region;
      below_region.upper[axis] = cut;
      above_region.lower[axis] = cut;
      const int n_below = s.num_parts / 2;
      add(below_node, s.first_part, n_below, below_region);
      add(below_node + 1, s.first_part + n_below, s.num_parts - n_below, above_region);
    }
    for (int i = 0; i < count; ++i) {
      const Node& node = p.nodes_[node_of[i]];
      if (node.axis >= 0) node_of[i] = x[i][node.axis] < node.cut ? node.below : node.above;
    }
  }
  return p;
}

int Partition::owner_of(const Vec3& x) const {
  int n = 0;
  while (nodes_[n].axis >= 0) n = x[nodes_[n].axis] < nodes_[n].cut ? nodes_[n].below : nodes_[n].above;
  return nodes_[n].part;
}

}  // namespace ispg
