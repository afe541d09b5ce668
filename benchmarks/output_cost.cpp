// Output layer cost: seconds and MB/s for one particle-output step (HDF5 + XDMF index,
// including the NaN check), the NaN check alone, one checkpoint write and one checkpoint
// read, for the built-in fields (3 vectors, 4 scalars, 2 integers) at 1e5 and 1e6
// particles in total, split evenly over the ranks. Median of 3 repetitions.
//
//   mpiexec -n <ranks> bench_output_cost [directory]   (default: ./bench_output_cost.d)
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "framework/output/checkpoint.hpp"
#include "framework/output/finite_field_check.hpp"
#include "framework/output/particle_output.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/parallel/runtime.hpp"
#include "framework/particles/particle_set.hpp"

namespace {

using ispg::Communicator;
using ispg::ParticleSet;

void fill(ParticleSet& particles, long long total, const Communicator& comm) {
  const long long base = total / comm.size();
  const long long first = base * comm.rank();
  const int owned = static_cast<int>(comm.rank() == comm.size() - 1 ? total - first : base);
  particles.resize_owned(owned);
  for (int i = 0; i < owned; ++i) {
    const long long gid = first + i;
    const double s = static_cast<double>(gid) * 1e-6;
    particles.global_id()[i] = gid;
    particles.position()[i] = ispg::Vec3(s, 2 * s, 3 * s);
    particles.velocity()[i] = ispg::Vec3(1 - s, s, 0.5);
    particles.smoothed_velocity()[i] = particles.velocity()[i];
    particles.pressure()[i] = 1e5 * s;
    particles.volume()[i] = 1e-9;
    particles.mass()[i] = 1e-6;
    particles.spacing()[i] = 1e-3;
    particles.flags()[i] = gid % 3;
  }
}

/// Median wall time over ranks' maximum of `repetitions` runs of `task`.
double median_seconds(const Communicator& comm, int repetitions, const std::function<void()>& task) {
  std::vector<double> times;
  for (int r = 0; r < repetitions; ++r) {
    comm.barrier();
    const double start = MPI_Wtime();
    task();
    times.push_back(comm.max(MPI_Wtime() - start));
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

/// Bytes of the owned particles' fields that have `output` (or `checkpoint`) set.
double field_bytes(const ParticleSet& particles, long long total, bool checkpoint) {
  double per_particle = 0;
  for (int f = 0; f < particles.num_fields(); ++f) {
    const ispg::FieldInfo& info = particles.field_info(f);
    if (!(checkpoint ? info.checkpoint : info.output)) continue;
    per_particle += info.type == ispg::FieldType::Vector ? 24 : 8;
  }
  return per_particle * static_cast<double>(total);
}

}  // namespace

int main(int argc, char** argv) {
  ispg::Runtime runtime(&argc, &argv);
  const Communicator comm;
  const std::string directory = argc > 1 ? argv[1] : "bench_output_cost.d";
  if (comm.is_root()) {
    std::filesystem::remove_all(directory);
    std::filesystem::create_directories(directory);
    std::printf("ranks %d, directory %s\n", comm.size(), directory.c_str());
    std::printf("%10s %-22s %10s %10s\n", "particles", "operation", "seconds", "MB/s");
  }
  comm.barrier();
  for (const long long total : {100000LL, 1000000LL}) {
    ParticleSet particles;
    fill(particles, total, comm);
    ispg::ParticleOutput output(directory + "/out", comm);
    ispg::CheckpointWriter writer(directory + "/checkpoints", 1, comm);
    ispg::CheckpointHeader header;
    long long step = 0;
    const double output_bytes = field_bytes(particles, total, false);
    const double checkpoint_bytes = field_bytes(particles, total, true);

    const double t_check = median_seconds(comm, 3, [&] { ispg::check_finite_fields(particles, 0, comm); });
    const double t_output = median_seconds(comm, 3, [&] { output.write(particles, ++step, 0.0); });
    std::string path;
    const double t_write = median_seconds(comm, 3, [&] {
      header.step = ++step;
      path = writer.write(particles, header);
    });
    ParticleSet restored;
    const double t_read = median_seconds(comm, 3, [&] { ispg::read_checkpoint(path, restored, comm); });

    if (comm.is_root()) {
      const auto row = [&](const char* what, double seconds, double bytes) {
        std::printf("%10lld %-22s %10.4f %10.1f\n", total, what, seconds, bytes / seconds / 1e6);
      };
      row("finite-value check", t_check, checkpoint_bytes);
      row("particle output step", t_output, output_bytes);
      row("checkpoint write", t_write, checkpoint_bytes);
      row("checkpoint read", t_read, checkpoint_bytes);
    }
  }
  return 0;
}
