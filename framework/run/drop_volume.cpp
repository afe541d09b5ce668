#include "framework/run/drop_volume.hpp"

#include <cmath>

#include "framework/core/constants.hpp"
#include "framework/run/simulation.hpp"

namespace ispg {

DropVolume drop_volume(const Simulation& sim) {
  const auto& ps = sim.particles();
  Vec3 moment = Vec3::Zero();
  double v = 0;
  for (int p = 0; p < ps.num_owned(); ++p) {
    moment += ps.volume()[p] * ps.position()[p];
    v += ps.volume()[p];
  }
  DropVolume d;
  d.volume = sim.comm().sum(v);
  d.centroid = Vec3(sim.comm().sum(moment.x()), sim.comm().sum(moment.y()), sim.comm().sum(moment.z())) / d.volume;
  d.radius = std::cbrt(3 * d.volume / (4 * kPi));
  return d;
}

}  // namespace ispg
