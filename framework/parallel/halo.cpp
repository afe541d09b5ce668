#include "framework/parallel/halo.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/parallel/bounding_box.hpp"
#include "framework/parallel/collective_error.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/parallel/particle_exchange.hpp"
#include "framework/parallel/periodic_box.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

namespace {

std::string describe(const Vec3& x) {
  std::ostringstream s;
  s << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return s.str();
}

// Why the halo cannot be built on this rank, or "" when it can.
std::string check_input(const ParticleSet& ps, double cutoff, const PeriodicBox& box) {
  if (!(cutoff > 0.0) || !std::isfinite(cutoff))
    return "Halo::build: cutoff " + std::to_string(cutoff) + " must be a finite positive length";
  for (int d = 0; d < 3; ++d)
    if (box.periodic(d) && cutoff > box.length(d))
      return "Halo::build: cutoff " + std::to_string(cutoff) + " exceeds the period " +
             std::to_string(box.length(d)) + " of axis " + std::to_string(d) +
             "; images beyond the nearest period are not generated";
  for (int i = 0; i < ps.num_owned(); ++i)
    if (!ps.position()[i].allFinite() || !box.inside(ps.position()[i]))
      return "Halo::build: owned particle " + std::to_string(i) + " (global id " +
             std::to_string(ps.global_id()[i]) + ") at " + describe(ps.position()[i]) +
             " lies outside the periodic box [" + describe(box.lower()) + ", " + describe(box.upper()) +
             "); call PeriodicBox::wrap_owned before migration and Halo::build";
  return "";
}

}  // namespace

Halo Halo::build(ParticleSet& ps, double cutoff, const PeriodicBox& box, const Communicator& comm) {
  throw_if_any_rank(check_input(ps, cutoff, box), comm);
  ps.clear_ghosts();
  Halo halo;
  halo.comm_ = comm.raw();
  halo.cutoff_ = cutoff;
  halo.num_owned_ = ps.num_owned();

  // Every rank's region: the bounding box of its owned particles.
  BoundingBox mine;
  const auto& x = ps.position();
  for (int i = 0; i < ps.num_owned(); ++i) mine.expand(x[i]);
  const std::vector<double> all = comm.all_gather(
      std::vector<double>{mine.lower.x(), mine.lower.y(), mine.lower.z(), mine.upper.x(), mine.upper.y(), mine.upper.z()});
  std::vector<BoundingBox> regions(comm.size());
  for (int r = 0; r < comm.size(); ++r) {
    regions[r].lower = Vec3(all[6 * r], all[6 * r + 1], all[6 * r + 2]);
    regions[r].upper = Vec3(all[6 * r + 3], all[6 * r + 4], all[6 * r + 5]);
  }

  // An image shifted by +L on axis d lies above the upper face by (x_d - lower_d), so it
  // can be within the cutoff of a region only when x is within the cutoff of the lower
  // face; likewise for -L and the upper face. This keeps most particles at one shift.
  const std::vector<Vec3> shifts = box.image_shifts();
  auto may_need = [&box, cutoff](const Vec3& p, const Vec3& shift) {
    for (int d = 0; d < 3; ++d) {
      if (shift[d] > 0.0 && !(p[d] - box.lower()[d] < cutoff)) return false;
      if (shift[d] < 0.0 && !(box.upper()[d] - p[d] < cutoff)) return false;
    }
    return true;
  };
  const double cutoff2 = cutoff * cutoff;
  halo.send_counts_.assign(comm.size(), 0);
  for (int r = 0; r < comm.size(); ++r) {
    if (regions[r].empty()) continue;
    for (int i = 0; i < ps.num_owned(); ++i) {
      for (std::size_t s = 0; s < shifts.size(); ++s) {
        if (s == 0 && r == comm.rank()) continue;  // the particle itself
        if (s > 0 && !may_need(x[i], shifts[s])) continue;
        if (regions[r].squared_distance(x[i] + shifts[s]) < cutoff2) {
          halo.send_index_.push_back(i);
          halo.send_shift_.push_back(shifts[s]);
          ++halo.send_counts_[r];
        }
      }
    }
  }

  // Full copies of every field; images get their shifted position.
  const ParticlePacker packer = ParticlePacker::all_fields(ps);
  std::vector<char> send(halo.send_index_.size() * packer.record_bytes());
  packer.pack(ps, halo.send_index_, send.data());
  const long position_offset = packer.offset_of(ps.find_field("position"));
  for (std::size_t k = 0; k < halo.send_index_.size(); ++k) {
    if (halo.send_shift_[k].isZero(0.0)) continue;
    const Vec3 shifted = x[halo.send_index_[k]] + halo.send_shift_[k];
    std::memcpy(send.data() + k * packer.record_bytes() + position_offset, shifted.data(), sizeof(double) * 3);
  }
  const std::vector<char> recv = exchange_records(send, halo.send_counts_, halo.recv_counts_,
                                                  packer.record_bytes(), comm);
  for (int c : halo.recv_counts_) halo.num_ghosts_ += c;
  ps.resize_ghosts(halo.num_ghosts_);
  packer.unpack(ps, ps.num_owned(), halo.num_ghosts_, recv.data());
  return halo;
}

void Halo::check_layout(const ParticleSet& ps, const char* who) const {
  if (comm_ == MPI_COMM_NULL)
    throw Error(std::string(who) + ": the halo was never built; call Halo::build first");
  std::string problem;
  if (ps.num_owned() != num_owned_ || ps.num_ghost() != num_ghosts_)
    problem = std::string(who) + ": the particle set has " + std::to_string(ps.num_owned()) + " owned and " +
              std::to_string(ps.num_ghost()) + " ghost particles, the halo was built for " +
              std::to_string(num_owned_) + " and " + std::to_string(num_ghosts_) +
              "; rebuild it after migration, permute_owned or compact_owned";
  throw_if_any_rank(problem, Communicator(comm_));
}

void Halo::update(ParticleSet& ps, const std::vector<int>& fields) const {
  check_layout(ps, "Halo::update");
  const Communicator comm(comm_);
  const ParticlePacker packer(ps, fields);
  std::vector<char> send(send_index_.size() * packer.record_bytes());
  packer.pack(ps, send_index_, send.data());
  const long position_offset = packer.offset_of(ps.find_field("position"));
  if (position_offset >= 0) {
    for (std::size_t k = 0; k < send_index_.size(); ++k) {
      if (send_shift_[k].isZero(0.0)) continue;
      const Vec3 shifted = ps.position()[send_index_[k]] + send_shift_[k];
      std::memcpy(send.data() + k * packer.record_bytes() + position_offset, shifted.data(), sizeof(double) * 3);
    }
  }
  std::vector<int> recv_counts = recv_counts_;
  const std::vector<char> recv = exchange_records(send, send_counts_, recv_counts, packer.record_bytes(), comm);
  packer.unpack(ps, ps.num_owned(), num_ghosts_, recv.data());
}

void Halo::reverse_add(ParticleSet& ps, const std::vector<int>& fields) const {
  check_layout(ps, "Halo::reverse_add");
  const int position = ps.find_field("position");
  for (int f : fields)
    if (f == position)
      throw Error("Halo::reverse_add: summing ghost positions into their owners is meaningless; "
                  "pass the fields that hold contributions (scalar, vector or integer sums)");
  const Communicator comm(comm_);
  const ParticlePacker packer(ps, fields);
  std::vector<int> ghosts(num_ghosts_);
  for (int g = 0; g < num_ghosts_; ++g) ghosts[g] = ps.num_owned() + g;
  std::vector<char> send(ghosts.size() * packer.record_bytes());
  packer.pack(ps, ghosts, send.data());
  // The reverse of the forward plan: ghosts go back to their sources, which receive
  // them in the order they sent them.
  std::vector<int> recv_counts = send_counts_;
  const std::vector<char> recv = exchange_records(send, recv_counts_, recv_counts, packer.record_bytes(), comm);
  packer.unpack_add(ps, send_index_, recv.data());
}

}  // namespace ispg
