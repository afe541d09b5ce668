#pragma once
// The liquid's total volume, centroid and volume radius R = (3 V / (4 pi))^(1/3), summed
// over the owned particles of all ranks: what the drop verification modules measure about,
// and the centre the spin removal of the flow turns about (framework, not physics: both use it).
#include "framework/core/types.hpp"

namespace ispg {

class Simulation;

struct DropVolume {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  double radius = 0.0;  ///< of a sphere of the same volume
};

/// Collective.
DropVolume drop_volume(const Simulation& sim);

}  // namespace ispg
