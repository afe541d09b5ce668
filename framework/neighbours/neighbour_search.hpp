#pragma once
// Neighbour search: for each evaluation point, the particles inside a support around it.
//
// The support has the kernels' two shapes (framework/kernels/support_shape.hpp) with
// radii a = (a_x, a_y, a_z):
//   SupportShape::Ellipsoid  |r ./ a| < 1      (a sphere of radius a when the a_i agree)
//   SupportShape::Box        |r_i| < a_i on every axis (tensor-product kernels, DX,DY,DZ)
// where r = x_particle - x_point. The boundary is EXCLUDED (strict <), the same open
// support as the kernels, so a particle exactly at distance a is not a neighbour and
// every listed neighbour has a non-zero kernel weight (without a skin). A point that is
// itself a particle lists itself (r = 0). With particles of different spacing, search
// with the largest support and let the kernel's own support test discard the rest.
//
// Rows list the neighbours in cell traversal order (deterministic for given positions,
// not sorted). Sorting every row cost about as much as the search itself, so it is left
// to sort_rows() for callers that need it.
//
// Verlet skin: NeighbourSearch searches a support enlarged by (1 + skin) and keeps the
// list (and with it the operators' sparsity pattern) until some particle has moved more
// than skin*a/2 on some axis since the build; then no pair can have come within a
// without being listed, because two particles approach each other by at most twice the
// largest displacement. The halo cutoff must be at least search_support().reach() for
// the ghosts to cover the enlarged support (see framework/parallel/halo.hpp).
#include <vector>

#include "framework/core/types.hpp"
#include "framework/neighbours/cell_list.hpp"
#include "framework/neighbours/neighbour_list.hpp"

namespace ispg {

class Communicator;
class ParticleSet;

enum class SupportShape { Ellipsoid, Box };

struct SearchSupport {
  SupportShape shape = SupportShape::Ellipsoid;
  Vec3 radius = Vec3::Ones();  ///< support radii per axis, all > 0

  static SearchSupport sphere(double r) { return {SupportShape::Ellipsoid, Vec3::Constant(r)}; }
  static SearchSupport box(const Vec3& half_widths) { return {SupportShape::Box, half_widths}; }
  SearchSupport scaled(double factor) const { return {shape, radius * factor}; }
  /// True when r = x_particle - x_point lies strictly inside the support.
  bool contains(const Vec3& r) const;
  /// The largest |r| inside the support: max a_d for an ellipsoid, |a| (the corner) for a
  /// box. The halo cutoff must be at least this (a Euclidean distance).
  double reach() const { return shape == SupportShape::Box ? radius.norm() : radius.maxCoeff(); }
};

/// Neighbours of points [0, num_points) among the points binned in `cells`, as indices
/// into the positions the CellList was built from. Any cell edge works (the stencil
/// reaches ceil(radius/edge) cells per axis); edge = radius is the fastest measured.
/// Throws ispg::Error on a non-finite point or a non-positive radius.
NeighbourList find_neighbours(const CellList& cells, const Vec3* points, int num_points,
                              const SearchSupport& support);
/// The same into `out`, reusing its memory (a rebuilt list then causes no page faults).
void find_neighbours(const CellList& cells, const Vec3* points, int num_points, const SearchSupport& support,
                     NeighbourList& out);

/// Convenience: bins all of `particles`, then searches around every one of `points`.
NeighbourList find_neighbours(const std::vector<Vec3>& particles, const std::vector<Vec3>& points,
                              const SearchSupport& support);

/// Sorts every row of `list` by ascending local index.
void sort_rows(NeighbourList& list);

/// The neighbour lists of a ParticleSet's owned particles over ALL its local particles
/// (owned and ghosts), with an optional Verlet skin.
class NeighbourSearch {
 public:
  /// skin >= 0: the search support is support.scaled(1 + skin).
  explicit NeighbourSearch(const SearchSupport& support, double skin = 0.0);

  /// Builds the list for the owned particles of ps and records their positions.
  const NeighbourList& build(const ParticleSet& ps);
  const NeighbourList& list() const { return list_; }

  /// Neighbours of arbitrary points among all local particles of ps, over the search
  /// support (independent of build()).
  NeighbourList query(const ParticleSet& ps, const std::vector<Vec3>& points) const;

  const SearchSupport& support() const { return support_; }
  /// The support actually searched: support() enlarged by the skin.
  SearchSupport search_support() const { return support_.scaled(1.0 + skin_); }
  double skin() const { return skin_; }

  /// True on this rank when the list must be rebuilt: nothing was built yet, the number
  /// of owned particles changed, or an owned particle moved by more than skin*a_d/2 on
  /// some axis d since build(). With skin = 0 it is true as soon as anything moved.
  bool needs_rebuild(const ParticleSet& ps) const;
  /// Collective over comm: true on every rank when it is true on any rank (ghosts are
  /// copies of other ranks' owned particles, so every rank must rebuild together).
  bool needs_rebuild(const ParticleSet& ps, const Communicator& comm) const;

 private:
  SearchSupport support_;
  double skin_ = 0.0;
  bool built_ = false;
  std::vector<Vec3> built_positions_;
  NeighbourList list_;
};

}  // namespace ispg
