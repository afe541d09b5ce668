#pragma once
// Moving particle data between ranks: pack chosen fields of chosen particles into
// fixed-size byte records (one per particle), exchange the records with MPI_Alltoallv,
// unpack them. Works generically over ParticleSet::storage(), so fields that modules add
// travel without any code here knowing them. Used by migration and the halo.
#include <cstddef>
#include <vector>

namespace ispg {

class Communicator;
class ParticleSet;

class ParticlePacker {
 public:
  /// Records of the fields `fields` (field indices of ps, each at most once).
  ParticlePacker(const ParticleSet& ps, const std::vector<int>& fields);
  /// Records of every field of ps.
  static ParticlePacker all_fields(const ParticleSet& ps);

  std::size_t record_bytes() const { return record_bytes_; }
  const std::vector<int>& fields() const { return fields_; }
  /// Byte offset of `field` inside a record, or -1 when it is not packed.
  long offset_of(int field) const;

  /// Writes the records of local particles `indices` of ps, in that order, to `out`
  /// (indices.size() * record_bytes() bytes).
  void pack(const ParticleSet& ps, const std::vector<int>& indices, char* out) const;
  /// Copies `count` records into local particles first, first+1, ... of ps.
  void unpack(ParticleSet& ps, int first, int count, const char* in) const;
  /// Adds record k to local particle indices[k] of ps (scatter-add; repeated indices sum).
  void unpack_add(ParticleSet& ps, const std::vector<int>& indices, const char* in) const;

 private:
  std::vector<int> fields_;
  std::vector<std::size_t> offsets_;
  std::size_t record_bytes_ = 0;
};

/// Collective: sends send_counts[r] records (record_bytes each, stored rank by rank in
/// `send`) to every rank r and returns the received records, rank by rank. recv_counts
/// is filled by an MPI_Alltoall of the counts when it is empty on entry, else it must
/// hold the known counts.
std::vector<char> exchange_records(const std::vector<char>& send, const std::vector<int>& send_counts,
                                   std::vector<int>& recv_counts, std::size_t record_bytes,
                                   const Communicator& comm);

}  // namespace ispg
