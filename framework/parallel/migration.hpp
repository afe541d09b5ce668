#pragma once
// Migration: moving owned particles to the rank that owns their position.
//
// Every field of the ParticleSet travels (generic over ParticleSet::storage()), global
// ids included, so a particle keeps its identity. Particles that stay keep their order
// at the front; arrivals are appended in the order of their source rank. Ghosts are
// dropped: rebuild the halo afterwards. On periodic axes wrap first
// (PeriodicBox::wrap_owned), so that every position has its owner inside the box.
//
// A typical redistribution:
//   box.wrap_owned(ps);
//   const Partition partition = Partition::compute(ps, comm);   // or keep an old one
//   migrate(ps, partition, comm);
//   Halo halo = Halo::build(ps, cutoff, box, comm);
#include <vector>

namespace ispg {

class Communicator;
class ParticleSet;
class Partition;

/// Collective: sends owned particle i to rank destination[i] (one entry per owned
/// particle, each in [0, comm.size())). Returns the number of particles that left.
int migrate(ParticleSet& ps, const std::vector<int>& destination, const Communicator& comm);

/// Collective: migrate() to partition.owner_of(position); needs num_parts() == comm.size().
int migrate(ParticleSet& ps, const Partition& partition, const Communicator& comm);

}  // namespace ispg
