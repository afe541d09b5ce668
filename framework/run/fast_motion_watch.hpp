#pragma once
// Watches the fastest particle against the modules' particle-scale speed (Module::
// particle_speed_scale; surface tension: the phase speed of the shortest capillary wave the
// particles resolve). A particle faster than stability.max_speed_ratio times that scale
// moves as no flow of the particles' own scale does; if the largest speed stays above it
// for more than stability.max_fast_steps consecutive checks the run has gone violent and
// is stopped, the last state before the episode began being the one saved.
//
// Why an episode and not one step: on tutorial 01 at 11 per edge and 60 degrees a
// first-layer particle reached 10.9 mm/ms (2.5 times the 4.39 mm/ms of the shortest
// capillary wave) at step 395, the speed stayed above the scale for 4 steps, fell below
// 1 mm/ms within 30, and the cap ended at 8 ms within 0.2% of the spherical cap. At 21 per
// edge (radius_scaling: square_root) a first layer near the contact line moved at 6-27
// mm/ms (the scale 6.07) from step 2209 until the run was stopped by hand at step 2230, at
// pressures 80-100 times the Laplace pressure, each step within the Courant check
// (time_loop.cpp). The drops' own flow stays below a third of the scale (0.10-0.33 at 11 per
// edge, 90 to 150 degrees).
#include <string>

#include "framework/particles/particle_set.hpp"

namespace ispg {

class Simulation;

/// The largest particle-scale speed any module states, and which module; 0 if none does.
struct ParticleSpeedScale {
  double value = 0.0;
  std::string module;
};
ParticleSpeedScale particle_speed_scale(const Simulation& sim);

/// The largest particle speed over all ranks (the time loop's speed check finds it), and
/// the fastest particle's index on the rank that owns it (-1 on the others).
struct FastestParticle {
  double speed = 0.0;
  int local_index = -1;
};

class FastMotionWatch {
 public:
  /// ratio 0 switches the watch off.
  FastMotionWatch(double max_speed_ratio, int max_fast_steps)
      : ratio_(max_speed_ratio), max_steps_(max_fast_steps) {}

  /// Called after each checked step; throws InstabilityError when an episode has lasted
  /// too long (every rank calls it with the same speed, so all throw together).
  void observe(const ParticleSet& ps, long step, const FastestParticle& fastest, const ParticleSpeedScale& scale);
  /// True while the largest speed is above the limit: the state is not a good one to save.
  bool in_episode() const { return fast_steps_ > 0; }

 private:
  double ratio_;
  int max_steps_;
  int fast_steps_ = 0;
  long first_fast_step_ = -1;
  double peak_ = 0.0;
};

}  // namespace ispg
