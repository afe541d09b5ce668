#include "framework/output/finite_field_check.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "framework/core/error.hpp"

namespace ispg {

namespace {

std::string format_double(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string describe_particle(const ParticleSet& particles, int i) {
  const Vec3& x = particles.position()[i];
  return "particle global id " + std::to_string(particles.global_id()[i]) + " at position (" + format_double(x[0]) +
         ", " + format_double(x[1]) + ", " + format_double(x[2]) + ")";
}

/// Counts the non-finite values of this rank and describes the first one found.
long long scan_rank(const ParticleSet& particles, std::string& first) {
  long long count = 0;
  const int owned = particles.num_owned();
  for (int f = 0; f < particles.num_fields(); ++f) {
    const FieldInfo& info = particles.field_info(f);
    if (info.type == FieldType::Scalar) {
      const auto& values = std::get<std::vector<double>>(particles.storage(f));
      for (int i = 0; i < owned; ++i) {
        if (std::isfinite(values[i])) continue;
        if (count++ == 0)
          first = "field '" + info.name + "' of " + describe_particle(particles, i) + " is " + format_double(values[i]);
      }
    } else if (info.type == FieldType::Vector) {
      const auto& values = std::get<std::vector<Vec3>>(particles.storage(f));
      for (int i = 0; i < owned; ++i) {
        for (int c = 0; c < 3; ++c) {
          if (std::isfinite(values[i][c])) continue;
          if (count++ == 0)
            first = "component " + std::to_string(c) + " of field '" + info.name + "' of " +
                    describe_particle(particles, i) + " is " + format_double(values[i][c]);
        }
      }
    }
  }
  return count;
}

}  // namespace

void check_finite_fields(const ParticleSet& particles, long long step, const Communicator& comm) {
  std::string first;
  const long long local_count = scan_rank(particles, first);
  const long long total = comm.sum(local_count);
  if (total == 0) return;
  // Report the first bad value of the lowest rank that has one, identically on all ranks.
  const int reporter = comm.min(local_count > 0 ? comm.rank() : comm.size());
  long long length = static_cast<long long>(first.size());
  MPI_Bcast(&length, 1, MPI_LONG_LONG, reporter, comm.raw());
  first.resize(static_cast<std::size_t>(length));
  MPI_Bcast(first.data(), static_cast<int>(length), MPI_CHAR, reporter, comm.raw());
  throw InstabilityError("non-finite particle state at step " + std::to_string(step) + ": " + first + " (rank " +
                         std::to_string(reporter) + "; " + std::to_string(total) +
                         " non-finite values on all ranks)");
}

}  // namespace ispg
