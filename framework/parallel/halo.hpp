#pragma once
// The ghost halo: read-only copies of particles that the owned particles' supports reach.
//
// Halo::build appends to a ParticleSet (after its owned particles, ParticleSet::
// resize_ghosts) every particle within `cutoff` of this rank's region -- the bounding
// box of its owned particles -- that this rank does not own as it is:
//   - particles owned by other ranks, and
//   - periodic images: copies of any rank's particles (this rank's own included) shifted
//     by whole periods on the periodic axes of a PeriodicBox, with the SAME global id.
// "Within cutoff" is: squared distance to the closed box < cutoff^2. Other ranks' boxes
// are exchanged (an Allgather of 6 numbers per rank) and each rank sends what falls
// within cutoff of each box: simple, and correct for any partition, RCB or not.
//
// The Halo keeps the exchange plan, so update() refreshes chosen fields of the ghosts
// (positions of periodic images get their shift) and reverse_add() sums ghost values
// back into their owners (scatter operations), both without rebuilding. A rebuild is
// needed after migration, permute_owned or compact_owned (they drop the ghosts) and once
// particles have moved so far that the ghosts no longer cover the supports: build with
// cutoff >= NeighbourSearch::search_support().reach() (for a box support that is the
// corner distance |a|, not max a_d), rebuild when NeighbourSearch::needs_rebuild(ps, comm).
//
// Ghost order: by source rank, then in the source's owned order, with a particle's
// images after each other in PeriodicBox::image_shifts() order.
#include <mpi.h>

#include <vector>

#include "framework/core/types.hpp"

namespace ispg {

class Communicator;
class ParticleSet;
class PeriodicBox;

class Halo {
 public:
  Halo() = default;

  /// Collective: drops the ghosts of ps and builds the halo described above. Needs
  /// 0 < cutoff <= every period and the owned particles inside the box on periodic axes
  /// (PeriodicBox::wrap_owned); throws ispg::Error on every rank otherwise.
  static Halo build(ParticleSet& ps, double cutoff, const PeriodicBox& box, const Communicator& comm);

  /// Collective (over build()'s communicator): copies `fields` (field indices of ps) of
  /// every ghost from its owner's current values; the "position" field is shifted for
  /// periodic images.
  void update(ParticleSet& ps, const std::vector<int>& fields) const;
  /// Collective (over build()'s communicator): adds the ghosts' values of `fields` to
  /// their owners' values (a particle with several ghosts receives their sum); the
  /// ghosts keep their values. The position field is refused.
  void reverse_add(ParticleSet& ps, const std::vector<int>& fields) const;

  double cutoff() const { return cutoff_; }
  int num_ghosts() const { return num_ghosts_; }
  /// The number of owned particles the plan was built for.
  int num_owned() const { return num_owned_; }
  /// How many ghost copies of this rank's owned particles other ranks (and this one, for
  /// periodic images) hold.
  int num_sent() const { return static_cast<int>(send_index_.size()); }

 private:
  void check_layout(const ParticleSet& ps, const char* who) const;

  MPI_Comm comm_ = MPI_COMM_NULL;  ///< the communicator of build(); null before it
  double cutoff_ = 0.0;
  int num_owned_ = 0;
  int num_ghosts_ = 0;
  std::vector<int> send_index_;   ///< owned particle of each sent copy, grouped by rank
  std::vector<Vec3> send_shift_;  ///< its image shift (zero for plain copies)
  std::vector<int> send_counts_;  ///< copies sent to each rank
  std::vector<int> recv_counts_;  ///< ghosts received from each rank
};

}  // namespace ispg
