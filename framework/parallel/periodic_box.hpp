#pragma once
// Periodic boundaries: per-axis flags and periods of an axis-aligned domain.
//
// On a periodic axis d the domain is [lower_d, upper_d) and a particle leaving through one
// face re-enters through the other (wrap_owned, applied before migration). The halo adds
// periodic images of particles within the cutoff of a periodic face: copies shifted by
// +-length(d), with the same global id (framework/parallel/halo.hpp).
#include <array>
#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

class ParticleSet;

class PeriodicBox {
 public:
  /// No periodic axis.
  PeriodicBox() = default;
  /// Periodic on the axes d with periodic[d]; there upper[d] - lower[d] must be a finite
  /// positive period (throws ispg::Error otherwise). Other axes ignore lower and upper.
  PeriodicBox(const Vec3& lower, const Vec3& upper, const std::array<bool, 3>& periodic);

  bool periodic(int axis) const { return periodic_[axis]; }
  bool any_periodic() const { return periodic_[0] || periodic_[1] || periodic_[2]; }
  const Vec3& lower() const { return lower_; }
  const Vec3& upper() const { return upper_; }
  /// The period on a periodic axis (0 on the others).
  double length(int axis) const { return periodic_[axis] ? upper_[axis] - lower_[axis] : 0.0; }

  /// x moved by whole periods into [lower, upper) on the periodic axes.
  Vec3 wrap(const Vec3& x) const;
  /// Wraps the positions of the owned particles of ps. Throws ispg::Error, naming the
  /// particle, on a non-finite position.
  void wrap_owned(ParticleSet& ps) const;
  /// True when x lies in [lower, upper) on every periodic axis.
  bool inside(const Vec3& x) const;
  /// The separation r moved by whole periods to its shortest image (|r_d| <= length/2).
  Vec3 minimum_image(const Vec3& r) const;
  /// The image shifts n .* length with n_d in {-1, 0, 1} on periodic axes and 0 on the
  /// others; the zero shift comes first. 1, 3, 9 or 27 shifts.
  std::vector<Vec3> image_shifts() const;

 private:
  Vec3 lower_ = Vec3::Zero();
  Vec3 upper_ = Vec3::Zero();
  std::array<bool, 3> periodic_{{false, false, false}};
};

}  // namespace ispg
