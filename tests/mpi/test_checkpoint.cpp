// Checkpoint and restart at 1 and 2 ranks: the full particle state and header survive a
// write and read bit for bit, a layout mismatch is refused with the field's name, the even
// split for another rank count covers every particle once, and old checkpoints are pruned.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "framework/core/error.hpp"
#include "framework/output/checkpoint.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/particles/particle_set.hpp"

namespace fs = std::filesystem;
using namespace ispg;

namespace {

std::string fresh_directory(const std::string& name, const Communicator& comm) {
  const std::string dir =
      std::string(ISPG_BINARY_DIR) + "/test_checkpoint_np" + std::to_string(comm.size()) + "/" + name;
  if (comm.is_root()) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  comm.barrier();
  return dir;
}

/// A reproducible double for (gid, field, component) whose bits exercise the whole
/// format: ordinary values, negative zero, subnormals, huge values and a NaN payload.
double value_of(long long gid, int field, int component) {
  std::uint64_t h = static_cast<std::uint64_t>(gid) * 0x9E3779B97F4A7C15ULL +
                    static_cast<std::uint64_t>(field * 3 + component + 1) * 0xC2B2AE3D27D4EB4FULL;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 29;
  switch (h % 8) {
    case 0: return -0.0;
    case 1: return std::numeric_limits<double>::denorm_min() * static_cast<double>(h % 1000 + 1);
    case 2: return 1e300 * static_cast<double>(h % 7 + 1);
    case 3: {
      // A NaN with a payload: only a bitwise copy preserves it.
      std::uint64_t bits = 0x7FF8000000000000ULL | (h & 0xFFFFFULL);
      double nan;
      std::memcpy(&nan, &bits, sizeof nan);
      return nan;
    }
    default: {
      std::uint64_t bits = (h & 0x000FFFFFFFFFFFFFULL) | 0x3FF0000000000000ULL;  // in [1, 2)
      double v;
      std::memcpy(&v, &bits, sizeof v);
      return (h & 1) != 0 ? -v : v;
    }
  }
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Layout {
  ScalarFieldId curvature;
  VectorFieldId normal;
  IntegerFieldId phase;
  ScalarFieldId not_checkpointed;
};

Layout register_fields(ParticleSet& particles) {
  Layout l;
  l.curvature = particles.add_scalar({"curvature", FieldType::Scalar, "1/length", "", true, true});
  l.normal = particles.add_vector({"normal", FieldType::Vector, "", "", true, true});
  l.phase = particles.add_integer({"phase", FieldType::Integer, "", "", true, true});
  l.not_checkpointed = particles.add_scalar({"scratch", FieldType::Scalar, "", "", false, false});
  return l;
}

int owned_on(int rank) { return 4 + 3 * rank; }  // uneven, so the even split differs

long long total_particles(const Communicator& comm) {
  long long n = 0;
  for (int r = 0; r < comm.size(); ++r) n += owned_on(r);
  return n;
}

/// Every real field component and integer field of particle `gid` gets value_of(...).
void set_particle(ParticleSet& particles, int i, long long gid) {
  for (int f = 0; f < particles.num_fields(); ++f) {
    auto& storage = particles.storage(f);
    switch (particles.field_info(f).type) {
      case FieldType::Scalar: std::get<std::vector<double>>(storage)[i] = value_of(gid, f, 0); break;
      case FieldType::Vector:
        for (int c = 0; c < 3; ++c) std::get<std::vector<Vec3>>(storage)[i][c] = value_of(gid, f, c);
        break;
      case FieldType::Integer:
        std::get<std::vector<std::int64_t>>(storage)[i] = static_cast<std::int64_t>(gid * 7919 % 1000003) - 500000;
        break;
    }
  }
  particles.global_id()[i] = gid;
}

/// Checks every checkpointed field of local particle i against the formulas by its id.
void expect_particle(const ParticleSet& particles, int i) {
  const long long gid = particles.global_id()[i];
  for (int f = 0; f < particles.num_fields(); ++f) {
    const FieldInfo& info = particles.field_info(f);
    const auto& storage = particles.storage(f);
    if (info.name == "global_id") continue;
    if (!info.checkpoint) {
      EXPECT_EQ(std::get<std::vector<double>>(storage)[i], 0.0) << "non-checkpoint field comes back zero";
      continue;
    }
    switch (info.type) {
      case FieldType::Scalar:
        EXPECT_TRUE(same_bits(std::get<std::vector<double>>(storage)[i], value_of(gid, f, 0)))
            << info.name << " of gid " << gid;
        break;
      case FieldType::Vector:
        for (int c = 0; c < 3; ++c)
          EXPECT_TRUE(same_bits(std::get<std::vector<Vec3>>(storage)[i][c], value_of(gid, f, c)))
              << info.name << "[" << c << "] of gid " << gid;
        break;
      case FieldType::Integer:
        EXPECT_EQ(std::get<std::vector<std::int64_t>>(storage)[i],
                  static_cast<std::int64_t>(gid * 7919 % 1000003) - 500000)
            << info.name << " of gid " << gid;
        break;
    }
  }
}

/// Owned particles with ids in decreasing order and ids interleaved over ranks, plus
/// ghosts that must not be written.
ParticleSet make_state(const Communicator& comm) {
  ParticleSet particles;
  register_fields(particles);
  const int owned = owned_on(comm.rank());
  particles.resize_owned(owned);
  for (int i = 0; i < owned; ++i) set_particle(particles, i, 100 * (owned - i) + comm.rank());
  particles.resize_ghosts(3);
  for (int g = owned; g < particles.num_local(); ++g) set_particle(particles, g, -1 - g);
  return particles;
}

CheckpointHeader make_header() {
  CheckpointHeader h;
  h.time = 0.1234567890123;
  h.step = 42;
  h.dt = 1e-3 / 3.0;
  h.case_name = "dam break \"small\"";
  h.num_ranks = 99;  // ignored by write()
  h.scalars["previous_dt"] = 1.0 / 3.0;
  h.scalars["surface_tension.energy"] = -0.0;
  h.scalars["time_loop/cfl"] = 0.25;
  h.strings["module.state"] = "line one,\nline two";
  h.strings["empty"] = "";
  h.strings[std::string(70000, 'k')] = std::string(100000, 'v');  // beyond HDF5's attribute limit
  return h;
}

}  // namespace

TEST(Checkpoint, RoundTripsEveryFieldBitwiseAndTheHeader) {
  const Communicator comm;
  const std::string dir = fresh_directory("round_trip", comm);
  const ParticleSet written = make_state(comm);
  CheckpointWriter writer(dir, 3, comm);
  const CheckpointHeader header = make_header();
  const std::string path = writer.write(written, header);
  EXPECT_EQ(path, dir + "/checkpoint_000042.h5");
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  ParticleSet restored;
  register_fields(restored);
  restored.resize_owned(1);
  restored.scalar(ScalarFieldId{restored.find_field("scratch")})[0] = 5.0;  // must be cleared
  const CheckpointHeader back = read_checkpoint(path, restored, comm);
  // The last collective call comes before the first ASSERT: a rank that returned early
  // would leave the others waiting.
  const CheckpointHeader header_only = read_checkpoint_header(path, comm);
  EXPECT_EQ(header_only.step, 42);
  EXPECT_EQ(header_only.strings, header.strings);

  // Same rank count: each rank gets exactly its own slice back, in its own order.
  ASSERT_EQ(restored.num_owned(), written.num_owned());
  EXPECT_EQ(restored.num_ghost(), 0);
  for (int i = 0; i < restored.num_owned(); ++i) {
    EXPECT_EQ(restored.global_id()[i], written.global_id()[i]);
    expect_particle(restored, i);
  }

  EXPECT_EQ(back.time, header.time);
  EXPECT_EQ(back.step, header.step);
  EXPECT_EQ(back.dt, header.dt);
  EXPECT_EQ(back.case_name, header.case_name);
  EXPECT_EQ(back.num_ranks, comm.size());
  ASSERT_EQ(back.owned_counts.size(), static_cast<std::size_t>(comm.size()));
  for (int r = 0; r < comm.size(); ++r) EXPECT_EQ(back.owned_counts[static_cast<std::size_t>(r)], owned_on(r));
  ASSERT_EQ(back.scalars.size(), header.scalars.size());
  for (const auto& [name, value] : header.scalars) {
    ASSERT_EQ(back.scalars.count(name), 1u) << name;
    EXPECT_TRUE(same_bits(back.scalars.at(name), value)) << name;
  }
  EXPECT_EQ(back.strings, header.strings);
}

TEST(Checkpoint, LayoutMismatchNamesTheFields) {
  const Communicator comm;
  const std::string dir = fresh_directory("mismatch", comm);
  CheckpointWriter writer(dir, 1, comm);
  const std::string path = writer.write(make_state(comm), make_header());

  const auto expect_error_naming = [&](ParticleSet& particles, const std::string& name) {
    try {
      read_checkpoint(path, particles, comm);
      ADD_FAILURE() << "a mismatched layout was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  };
  {
    ParticleSet lacking;  // no "curvature", "normal", "phase"
    expect_error_naming(lacking, "curvature");
  }
  {
    ParticleSet extra;
    register_fields(extra);
    extra.add_scalar({"added_later", FieldType::Scalar, "", "", true, true});
    expect_error_naming(extra, "added_later");
  }
  {
    ParticleSet mistyped;
    mistyped.add_scalar({"phase", FieldType::Scalar, "", "", true, true});
    mistyped.add_scalar({"curvature", FieldType::Scalar, "", "", true, true});
    mistyped.add_vector({"normal", FieldType::Vector, "", "", true, true});
    expect_error_naming(mistyped, "phase");
  }
  {
    // A field registered without checkpoint is not expected in the file.
    ParticleSet tolerant;
    register_fields(tolerant);
    tolerant.add_scalar({"derived", FieldType::Scalar, "", "", true, false});
    EXPECT_NO_THROW(read_checkpoint(path, tolerant, comm));
  }
  ParticleSet any;
  EXPECT_THROW(read_checkpoint(dir + "/checkpoint_000001.h5", any, comm), Error);
}

TEST(Checkpoint, EvenSplitCoversEveryParticleOnce) {
  const Communicator comm;
  const std::string dir = fresh_directory("even_split", comm);
  CheckpointWriter writer(dir, 1, comm);
  const std::string path = writer.write(make_state(comm), make_header());

  ParticleSet restored;
  register_fields(restored);
  read_checkpoint(path, restored, comm, CheckpointSplit::Even);
  const long long n = total_particles(comm);
  const long long expected_here = n / comm.size() + (comm.rank() < n % comm.size() ? 1 : 0);
  EXPECT_EQ(restored.num_owned(), expected_here);
  EXPECT_EQ(comm.sum(static_cast<long long>(restored.num_owned())), n);
  for (int i = 0; i < restored.num_owned(); ++i) expect_particle(restored, i);

  // Every id exactly once over all ranks: sum of ids and sum of squares match.
  long long id_sum = 0, id_square_sum = 0, expected_sum = 0, expected_square_sum = 0;
  for (int i = 0; i < restored.num_owned(); ++i) {
    id_sum += restored.global_id()[i];
    id_square_sum += restored.global_id()[i] * restored.global_id()[i];
  }
  for (int r = 0; r < comm.size(); ++r)
    for (int i = 0; i < owned_on(r); ++i) {
      const long long gid = 100 * (owned_on(r) - i) + r;
      expected_sum += gid;
      expected_square_sum += gid * gid;
    }
  EXPECT_EQ(comm.sum(id_sum), expected_sum);
  EXPECT_EQ(comm.sum(id_square_sum), expected_square_sum);
}

TEST(Checkpoint, KeepsTheLastKAndDropsAbandonedLaterOnes) {
  const Communicator comm;
  const std::string dir = fresh_directory("retention", comm);
  const ParticleSet state = make_state(comm);
  CheckpointWriter writer(dir, 2, comm);
  CheckpointHeader header = make_header();
  for (const long long step : {10LL, 20LL, 30LL}) {
    header.step = step;
    writer.write(state, header);
  }
  comm.barrier();
  std::vector<std::string> expected = {writer.checkpoint_file(20), writer.checkpoint_file(30)};
  EXPECT_EQ(list_checkpoints(dir), expected);
  EXPECT_EQ(latest_checkpoint(dir), writer.checkpoint_file(30));

  // A restart from step 20 writes step 25: checkpoint 30 is from the abandoned run.
  header.step = 25;
  writer.write(state, header);
  comm.barrier();
  expected = {writer.checkpoint_file(20), writer.checkpoint_file(25)};
  EXPECT_EQ(list_checkpoints(dir), expected);
  EXPECT_EQ(latest_checkpoint(fresh_directory("none", comm)), "");
  EXPECT_THROW(CheckpointWriter(dir, 0, comm), Error);
}
