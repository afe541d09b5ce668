#include "framework/parallel/particle_exchange.hpp"

#include <mpi.h>

#include <climits>
#include <cstring>
#include <numeric>
#include <type_traits>

#include "framework/core/error.hpp"
#include "framework/core/types.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

namespace {

std::size_t element_bytes(const ParticleSet::Storage& storage) {
  return std::visit([](const auto& v) { return sizeof(typename std::decay_t<decltype(v)>::value_type); },
                    storage);
}

static_assert(sizeof(Vec3) == 3 * sizeof(double), "records assume an unpadded Vec3");

// Raw copies of one value; a Vec3 is copied through its coefficient array.
template <class T>
void store(char* dst, const T& value) {
  if constexpr (std::is_same_v<T, Vec3>)
    std::memcpy(dst, value.data(), sizeof(double) * 3);
  else
    std::memcpy(dst, &value, sizeof(T));
}
template <class T>
void load(T& value, const char* src) {
  if constexpr (std::is_same_v<T, Vec3>)
    std::memcpy(value.data(), src, sizeof(double) * 3);
  else
    std::memcpy(&value, src, sizeof(T));
}

}  // namespace

ParticlePacker::ParticlePacker(const ParticleSet& ps, const std::vector<int>& fields) : fields_(fields) {
  std::vector<char> seen(ps.num_fields(), 0);
  for (int f : fields_) {
    if (f < 0 || f >= ps.num_fields())
      throw Error("ParticlePacker: field index " + std::to_string(f) + " does not exist; the set has " +
                  std::to_string(ps.num_fields()) + " fields");
    if (seen[f]++)
      throw Error("ParticlePacker: field '" + ps.field_info(f).name + "' is listed twice");
    offsets_.push_back(record_bytes_);
    record_bytes_ += element_bytes(ps.storage(f));
  }
}

ParticlePacker ParticlePacker::all_fields(const ParticleSet& ps) {
  std::vector<int> fields(ps.num_fields());
  std::iota(fields.begin(), fields.end(), 0);
  return ParticlePacker(ps, fields);
}

long ParticlePacker::offset_of(int field) const {
  for (std::size_t k = 0; k < fields_.size(); ++k)
    if (fields_[k] == field) return static_cast<long>(offsets_[k]);
  return -1;
}

// Field by field, so that the variant is visited once per field, not once per value.
void ParticlePacker::pack(const ParticleSet& ps, const std::vector<int>& indices, char* out) const {
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    std::visit(
        [&](const auto& v) {
          char* dst = out + offsets_[k];
          for (int i : indices) {
            store(dst, v[i]);
            dst += record_bytes_;
          }
        },
        ps.storage(fields_[k]));
  }
}

void ParticlePacker::unpack(ParticleSet& ps, int first, int count, const char* in) const {
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    std::visit(
        [&](auto& v) {
          const char* src = in + offsets_[k];
          for (int i = first; i < first + count; ++i) {
            load(v[i], src);
            src += record_bytes_;
          }
        },
        ps.storage(fields_[k]));
  }
}

void ParticlePacker::unpack_add(ParticleSet& ps, const std::vector<int>& indices, const char* in) const {
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    std::visit(
        [&](auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          const char* src = in + offsets_[k];
          for (int i : indices) {
            T value;
            load(value, src);
            v[i] += value;
            src += record_bytes_;
          }
        },
        ps.storage(fields_[k]));
  }
}

std::vector<char> exchange_records(const std::vector<char>& send, const std::vector<int>& send_counts,
                                   std::vector<int>& recv_counts, std::size_t record_bytes,
                                   const Communicator& comm) {
  const int n = comm.size();
  if (static_cast<int>(send_counts.size()) != n)
    throw Error("exchange_records: " + std::to_string(send_counts.size()) + " send counts for " +
                std::to_string(n) + " ranks");
  if (recv_counts.empty()) {
    recv_counts.assign(n, 0);
    MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm.raw());
  }
  // Displacements are counted in records (a contiguous datatype of record_bytes), which
  // keeps the int arguments of MPI_Alltoallv far from overflow.
  std::vector<int> send_displ(n, 0), recv_displ(n, 0);
  long long send_total = 0, recv_total = 0;
  for (int r = 0; r < n; ++r) {
    send_displ[r] = static_cast<int>(send_total);
    recv_displ[r] = static_cast<int>(recv_total);
    send_total += send_counts[r];
    recv_total += recv_counts[r];
  }
  if (send_total > INT_MAX || recv_total > INT_MAX)
    throw Error("exchange_records: " + std::to_string(std::max(send_total, recv_total)) +
                " particle records in one exchange exceed MPI's int counts");
  if (static_cast<std::size_t>(send_total) * record_bytes != send.size())
    throw Error("exchange_records: the send buffer holds " + std::to_string(send.size()) +
                " bytes, the counts say " + std::to_string(send_total * static_cast<long long>(record_bytes)));
  std::vector<char> recv(static_cast<std::size_t>(recv_total) * record_bytes);
  if (record_bytes == 0) return recv;
  MPI_Datatype record;
  MPI_Type_contiguous(static_cast<int>(record_bytes), MPI_BYTE, &record);
  MPI_Type_commit(&record);
  MPI_Alltoallv(send.data(), send_counts.data(), send_displ.data(), record, recv.data(), recv_counts.data(),
                recv_displ.data(), record, comm.raw());
  MPI_Type_free(&record);
  return recv;
}

}  // namespace ispg
