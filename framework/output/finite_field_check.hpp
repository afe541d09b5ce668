#pragma once
// Detects NaN and infinity in the particle state before it is written, so that a blown-up
// run stops with a message that says where it blew up instead of writing garbage.
#include "framework/parallel/communicator.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

/// Checks every real (scalar and vector) field of the owned particles; collective. If
/// any value on any rank is NaN or infinite, throws ispg::InstabilityError on every rank,
/// naming the field (and component), the particle's global id and position, the step,
/// and the number of non-finite values on all ranks.
void check_finite_fields(const ParticleSet& particles, long long step, const Communicator& comm);

}  // namespace ispg
