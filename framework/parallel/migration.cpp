#include "framework/parallel/migration.hpp"

#include <string>

#include "framework/core/error.hpp"
#include "framework/parallel/collective_error.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/parallel/particle_exchange.hpp"
#include "framework/parallel/partition.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

int migrate(ParticleSet& ps, const std::vector<int>& destination, const Communicator& comm) {
  const int owned = ps.num_owned();
  std::string problem;
  if (static_cast<int>(destination.size()) != owned)
    problem = "migrate: " + std::to_string(destination.size()) + " destinations for " +
              std::to_string(owned) + " owned particles";
  for (int i = 0; i < owned && problem.empty(); ++i)
    if (destination[i] < 0 || destination[i] >= comm.size())
      problem = "migrate: owned particle " + std::to_string(i) + " (global id " +
                std::to_string(ps.global_id()[i]) + ") has destination rank " +
                std::to_string(destination[i]) + "; valid ranks are 0.." + std::to_string(comm.size() - 1);
  throw_if_any_rank(problem, comm);
  const int me = comm.rank();
  std::vector<int> send_counts(comm.size(), 0);
  for (int i = 0; i < owned; ++i)
    if (destination[i] != me) ++send_counts[destination[i]];
  // Leaving particles grouped by destination rank, in their local order.
  std::vector<int> offsets(comm.size() + 1, 0);
  for (int r = 0; r < comm.size(); ++r) offsets[r + 1] = offsets[r] + send_counts[r];
  std::vector<int> leaving(offsets.back());
  std::vector<char> keep(owned, 1);
  for (int i = 0; i < owned; ++i) {
    if (destination[i] == me) continue;
    leaving[offsets[destination[i]]++] = i;
    keep[i] = 0;
  }
  const ParticlePacker packer = ParticlePacker::all_fields(ps);
  std::vector<char> send(leaving.size() * packer.record_bytes());
  packer.pack(ps, leaving, send.data());
  std::vector<int> recv_counts;
  const std::vector<char> recv = exchange_records(send, send_counts, recv_counts, packer.record_bytes(), comm);
  int arrived = 0;
  for (int c : recv_counts) arrived += c;

  ps.compact_owned(keep);
  const int stayed = ps.num_owned();
  ps.resize_owned(stayed + arrived);
  packer.unpack(ps, stayed, arrived, recv.data());
  return static_cast<int>(leaving.size());
}

int migrate(ParticleSet& ps, const Partition& partition, const Communicator& comm) {
  if (partition.num_parts() != comm.size())
    throw Error("migrate: the partition has " + std::to_string(partition.num_parts()) +
                " parts for " + std::to_string(comm.size()) + " ranks; compute it with num_parts = comm.size()");
  std::vector<int> destination(ps.num_owned());
  for (int i = 0; i < ps.num_owned(); ++i) destination[i] = partition.owner_of(ps.position()[i]);
  return migrate(ps, destination, comm);
}

}  // namespace ispg
