#pragma once
// Recursive coordinate bisection (RCB) of the particles over the ranks.
//
// Computed collectively WITHOUT gathering the coordinates: each cut is found by
// repeatedly histogramming the particles of the part being split along its longest
// axis and Allreducing the histograms (a 64-bin search per round, so a few rounds pin
// the cut to a single particle). Every rank then holds the same cut tree, so
// owner_of(x) needs no communication. A part of n ranks is split into floor(n/2) and
// ceil(n/2) ranks with the weight divided in that ratio, so any number of parts works,
// not only powers of two.
//
// Why our own and not Zoltan2's RCB: Zoltan2 needs Tpetra-style adapters and heavy
// headers, and returns part numbers per particle, not a cut tree for owner_of() of an
// arbitrary position, which migration of moved particles and the halo need. The
// histogram search costs log2(parts) levels of a few Allreduces of 64 doubles per part.
//
// The regions are half-open: a particle exactly on a cut belongs to the part above it.
// The outer faces are at +-infinity, so every position has an owner.
#include <vector>

#include "framework/core/types.hpp"
#include "framework/parallel/bounding_box.hpp"

namespace ispg {

class Communicator;
class ParticleSet;

class Partition {
 public:
  /// One part owning everything.
  Partition();

  /// Collective over comm: the RCB of the points [0, count) of every rank into
  /// num_parts >= 1 parts, balancing the sum of `weights` (one per point; nullptr for
  /// all ones, i.e. balancing particle counts).
  static Partition compute(const Vec3* positions, int count, int num_parts, const Communicator& comm,
                           const double* weights = nullptr);
  /// Collective: the owned particles of ps into comm.size() parts, balancing counts.
  static Partition compute(const ParticleSet& ps, const Communicator& comm);

  int num_parts() const { return num_parts_; }
  /// The part whose region contains x.
  int owner_of(const Vec3& x) const;
  /// The region of a part: a half-open box [lower, upper), possibly unbounded.
  const BoundingBox& region(int part) const { return regions_.at(part); }

  /// One cut of the tree (public for inspection and tests).
  struct Node {
    int axis = -1;      ///< -1 for a leaf
    double cut = 0.0;   ///< x[axis] < cut goes to `below`, else to `above`
    int below = -1;     ///< child node indices
    int above = -1;
    int part = -1;      ///< the part of a leaf
  };
  const std::vector<Node>& nodes() const { return nodes_; }

 private:
  int num_parts_ = 1;
  std::vector<Node> nodes_;
  std::vector<BoundingBox> regions_;
};

}  // namespace ispg
