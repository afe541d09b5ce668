#include "framework/run/fast_motion_watch.hpp"

#include <algorithm>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/run/simulation.hpp"

namespace ispg {

ParticleSpeedScale particle_speed_scale(const Simulation& sim) {
  ParticleSpeedScale s;
  for (const auto& slot : sim.modules()) {
    const double v = slot.module->particle_speed_scale(sim);
    if (v > s.value) s = {v, slot.name};
  }
  return s;
}

void FastMotionWatch::observe(const ParticleSet& ps, long step, const FastestParticle& fastest,
                              const ParticleSpeedScale& scale) {
  if (!(ratio_ > 0) || !(scale.value > 0)) return;
  const double global = fastest.speed;
  if (!(global > ratio_ * scale.value)) {
    fast_steps_ = 0;
    return;
  }
  if (fast_steps_ == 0) first_fast_step_ = step, peak_ = 0.0;
  ++fast_steps_;
  peak_ = std::max(peak_, global);
  if (fast_steps_ <= max_steps_) return;
  std::ostringstream s;
  s << "step " << step << ": the largest particle speed has stayed above stability.max_speed_ratio " << ratio_
    << " times the fastest motion the physics drives at the particle scale (" << scale.value << ", module "
    << scale.module << ") for " << fast_steps_ << " checked steps since step " << first_fast_step_
    << ", more than stability.max_fast_steps " << max_steps_ << " (peak " << peak_ << ", now " << global;
  if (fastest.local_index >= 0)
    s << " at particle " << ps.global_id()[fastest.local_index] << ", " << ps.position()[fastest.local_index].transpose();
  s << "): the run has gone violent";
  throw InstabilityError(s.str());
}

}  // namespace ispg
