// Particle output (HDF5 step files + XDMF index), history.csv and summary.json at 1 and 2
// ranks. Every value is a formula of the particle's global id and the step, so the
// files can be checked particle by particle whatever rank wrote which particle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/output/history_writer.hpp"
#include "framework/output/json.hpp"
#include "framework/output/particle_output.hpp"
#include "framework/output/summary_writer.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/particles/particle_set.hpp"

namespace fs = std::filesystem;
using namespace ispg;

namespace {

/// A fresh directory per test and rank count (np1 and np2 may run at the same time).
std::string fresh_directory(const std::string& name, const Communicator& comm) {
  const std::string dir = std::string(ISPG_BINARY_DIR) + "/test_output_np" + std::to_string(comm.size()) + "/" + name;
  if (comm.is_root()) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  comm.barrier();
  return dir;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int count_occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// The expected values of particle `gid` at output step `step`.
Vec3 position_of(long long gid, long long step) {
  return Vec3(0.001 * gid, 0.002 * gid + step, -0.5 * gid) / 3.0;
}
Vec3 velocity_of(long long gid, long long step) { return Vec3(std::sin(gid + step), std::cos(gid), 1.0 / (gid + 1)); }
double pressure_of(long long gid, long long step) { return std::exp(-0.01 * gid) + 0.1 * step; }
double temperature_of(long long gid, long long step) { return 300.0 + gid / 7.0 - step; }
Vec3 normal_of(long long gid, long long /*step*/) { return Vec3(gid, -gid, 1).normalized(); }
std::int64_t phase_of(long long gid, long long step) { return (gid * 31 + step) % 5 - 2; }

struct TestFields {
  ScalarFieldId temperature;
  VectorFieldId normal;
  IntegerFieldId phase;
  ScalarFieldId scratch;  // output = false: must not be written
};

TestFields register_fields(ParticleSet& particles) {
  TestFields f;
  f.temperature = particles.add_scalar({"temperature", FieldType::Scalar, "K", "test scalar", true, true});
  f.normal = particles.add_vector({"normal", FieldType::Vector, "", "test vector", true, true});
  f.phase = particles.add_integer({"phase", FieldType::Integer, "", "test integer", true, true});
  f.scratch = particles.add_scalar({"scratch", FieldType::Scalar, "", "not written", false, false});
  return f;
}

/// Rank r owns `owned_per_rank(r)` particles whose global ids are spread over ranks and
/// stored in decreasing order, so file order differs from id order. Two ghosts hold
/// NaN everywhere: they must be neither written nor reported as an instability.
void fill(ParticleSet& particles, const TestFields& f, long long step, const Communicator& comm,
          const std::vector<int>& owned_per_rank) {
  const int owned = owned_per_rank[static_cast<std::size_t>(comm.rank())];
  particles.resize_owned(owned);
  for (int i = 0; i < owned; ++i) {
    const long long gid = 1000 + 10 * (owned - 1 - i) + comm.rank();
    particles.global_id()[i] = gid;
    particles.position()[i] = position_of(gid, step);
    particles.velocity()[i] = velocity_of(gid, step);
    particles.smoothed_velocity()[i] = 2.0 * velocity_of(gid, step);
    particles.pressure()[i] = pressure_of(gid, step);
    particles.volume()[i] = 1e-3;
    particles.mass()[i] = 1e-3 * (1 + gid % 3);
    particles.spacing()[i] = 0.1;
    particles.flags()[i] = gid % 2 == 0 ? std::int64_t{kFreeSurface} : std::int64_t{0};
    particles.scalar(f.temperature)[i] = temperature_of(gid, step);
    particles.vector(f.normal)[i] = normal_of(gid, step);
    particles.integer(f.phase)[i] = phase_of(gid, step);
    particles.scalar(f.scratch)[i] = -1.0;
  }
  particles.resize_ghosts(2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int g = owned; g < particles.num_local(); ++g) {
    particles.position()[g] = Vec3::Constant(nan);
    particles.pressure()[g] = nan;
    particles.global_id()[g] = -1;
  }
}

std::vector<int> default_counts(const Communicator& comm) {
  std::vector<int> counts;
  for (int r = 0; r < comm.size(); ++r) counts.push_back(3 + 2 * r);  // uneven on purpose
  return counts;
}

long long total(const std::vector<int>& counts) {
  long long n = 0;
  for (const int c : counts) n += c;
  return n;
}

Vec3 row3(const std::vector<double>& values, std::size_t row) {
  return Vec3(values[3 * row], values[3 * row + 1], values[3 * row + 2]);
}

/// Checks every value of a frame against the formulas, by global id.
void expect_frame_matches(const ParticleFrame& frame, long long step, long long expected_particles) {
  ASSERT_EQ(frame.num_particles, expected_particles);
  EXPECT_EQ(frame.step, step);
  const auto& gid = frame.integer("global_id");
  const auto& position = frame.real("position");
  const auto& velocity = frame.real("velocity");
  const auto& smoothed = frame.real("smoothed_velocity");
  const auto& pressure = frame.real("pressure");
  const auto& mass = frame.real("mass");
  const auto& flags = frame.integer("flags");
  const auto& temperature = frame.real("temperature");
  const auto& normal = frame.real("normal");
  const auto& phase = frame.integer("phase");
  std::map<long long, int> seen;
  for (std::size_t i = 0; i < static_cast<std::size_t>(frame.num_particles); ++i) {
    const long long g = gid[i];
    ++seen[g];
    // Exact equality: the files store the doubles bit for bit.
    EXPECT_EQ(row3(position, i), position_of(g, step)) << "gid " << g;
    EXPECT_EQ(row3(velocity, i), velocity_of(g, step)) << "gid " << g;
    EXPECT_EQ(row3(smoothed, i), 2.0 * velocity_of(g, step)) << "gid " << g;
    EXPECT_EQ(pressure[i], pressure_of(g, step)) << "gid " << g;
    EXPECT_EQ(mass[i], 1e-3 * (1 + g % 3)) << "gid " << g;
    EXPECT_EQ(flags[i], g % 2 == 0 ? std::int64_t{kFreeSurface} : std::int64_t{0}) << "gid " << g;
    EXPECT_EQ(temperature[i], temperature_of(g, step)) << "gid " << g;
    EXPECT_EQ(row3(normal, i), normal_of(g, step)) << "gid " << g;
    EXPECT_EQ(phase[i], phase_of(g, step)) << "gid " << g;
  }
  EXPECT_EQ(static_cast<long long>(seen.size()), expected_particles) << "every particle exactly once";
  for (const auto& [g, n] : seen) EXPECT_EQ(n, 1) << "gid " << g;
}

/// A minimal well-formedness check: every tag is closed in the right order, attribute
/// quotes are balanced, and there is one root element. Returns "" when well formed.
std::string xml_structure_error(const std::string& xml) {
  std::vector<std::string> open;
  int roots = 0;
  std::size_t at = 0;
  while ((at = xml.find('<', at)) != std::string::npos) {
    const std::size_t end = xml.find('>', at);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(at);
    const std::string tag = xml.substr(at + 1, end - at - 1);
    at = end + 1;
    if (count_occurrences(tag, "\"") % 2 != 0) return "unbalanced quotes in <" + tag + ">";
    if (tag.front() == '?' || tag.front() == '!') continue;
    if (tag.front() == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return "unexpected </" + name + ">";
      open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (open.empty()) ++roots;
    if (tag.back() != '/') open.push_back(name);
  }
  if (!open.empty()) return "unclosed <" + open.back() + ">";
  if (roots != 1) return std::to_string(roots) + " root elements";
  return "";
}

}  // namespace

TEST(ParticleOutput, WritesEveryOwnedValueAndAnXdmfIndexForThreeSteps) {
  const Communicator comm;
  const std::string dir = fresh_directory("three_steps", comm);
  ParticleSet particles;
  const TestFields fields = register_fields(particles);
  const std::vector<int> counts = default_counts(comm);
  ParticleOutput output(dir, comm);
  const std::vector<long long> steps = {0, 10, 20};
  for (const long long step : steps) {
    fill(particles, fields, step, comm, counts);
    const std::string path = output.write(particles, step, 0.01 * step);
    EXPECT_EQ(path, dir + "/particles/step_" + std::string(step == 0 ? "000000" : step == 10 ? "000010" : "000020") +
                        ".h5");
  }
  for (const long long step : steps) {
    const ParticleFrame frame = read_particle_frame(output.step_file(step), comm);
    EXPECT_EQ(frame.time, 0.01 * step);
    expect_frame_matches(frame, step, total(counts));
    // Fields with output = false are not in the file.
    for (const std::string& name : frame.field_names) {
      EXPECT_NE(name, "scratch");
      EXPECT_NE(name, "spacing");
    }
    EXPECT_FALSE(fs::exists(output.step_file(step) + ".tmp"));
  }

  const std::string xml = read_text(dir + "/particles.xmf");
  EXPECT_EQ(xml_structure_error(xml), "");
  // One temporal collection holding three uniform grids of all particles.
  EXPECT_EQ(count_occurrences(xml, "<Grid "), 4);
  EXPECT_EQ(count_occurrences(xml, "CollectionType=\"Temporal\""), 1);
  EXPECT_EQ(count_occurrences(xml, "NumberOfElements=\"" + std::to_string(total(counts)) + "\""), 3);
  EXPECT_EQ(count_occurrences(xml, "TopologyType=\"Polyvertex\""), 3);
  EXPECT_EQ(count_occurrences(xml, "<Time Value=\"0.10000000000000001\"/>"), 1);
  EXPECT_EQ(count_occurrences(xml, "particles/step_000020.h5:/fields/position"), 1);
  EXPECT_EQ(count_occurrences(xml, "<Attribute Name=\"normal\" AttributeType=\"Vector\""), 3);
  EXPECT_EQ(count_occurrences(xml, "<Attribute Name=\"temperature\" AttributeType=\"Scalar\""), 3);
  EXPECT_EQ(count_occurrences(xml, "<Attribute Name=\"phase\" AttributeType=\"Scalar\""), 3);
  EXPECT_EQ(count_occurrences(xml, "Name=\"scratch\""), 0);
  EXPECT_EQ(count_occurrences(xml, "Name=\"position\""), 0) << "position is the geometry, not an attribute";
  EXPECT_EQ(count_occurrences(xml, "NumberType=\"Int\" Precision=\"8\""), 3 * 4)
      << "connectivity, flags, global_id, phase";
  EXPECT_EQ(count_occurrences(xml, "particles/step_000020.h5:/connectivity"), 1);
}

TEST(ParticleOutput, NonFiniteValueThrowsInstabilityAndWritesNothing) {
  const Communicator comm;
  const std::string dir = fresh_directory("nan", comm);
  ParticleSet particles;
  const TestFields fields = register_fields(particles);
  const std::vector<int> counts = default_counts(comm);
  ParticleOutput output(dir, comm);
  fill(particles, fields, 0, comm, counts);
  output.write(particles, 0, 0.0);

  // A NaN pressure on the last rank only: every rank must throw the same error.
  fill(particles, fields, 5, comm, counts);
  const int bad_rank = comm.size() - 1;
  const int bad_index = 1;
  long long bad_gid = 0;
  if (comm.rank() == bad_rank) {
    particles.pressure()[bad_index] = std::numeric_limits<double>::quiet_NaN();
    bad_gid = particles.global_id()[bad_index];
  }
  bad_gid = comm.sum(bad_gid);
  try {
    output.write(particles, 5, 0.5);
    ADD_FAILURE() << "a NaN pressure was written";
  } catch (const InstabilityError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'pressure'"), std::string::npos) << message;
    EXPECT_NE(message.find("global id " + std::to_string(bad_gid)), std::string::npos) << message;
    EXPECT_NE(message.find("step 5"), std::string::npos) << message;
    EXPECT_NE(message.find("position ("), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(output.step_file(5)));
  EXPECT_FALSE(fs::exists(output.step_file(5) + ".tmp"));

  // An infinite vector component is caught too, in a field that is not even written.
  fill(particles, fields, 6, comm, counts);
  particles.scalar(fields.scratch)[0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(output.write(particles, 6, 0.6), InstabilityError);
  fill(particles, fields, 6, comm, counts);
  if (comm.is_root()) particles.vector(fields.normal)[0][2] = -std::numeric_limits<double>::infinity();
  EXPECT_THROW(output.write(particles, 6, 0.6), InstabilityError);
  EXPECT_FALSE(fs::exists(output.step_file(6)));

  // The index still lists only the good step.
  const std::string xml = read_text(dir + "/particles.xmf");
  EXPECT_EQ(xml_structure_error(xml), "");
  EXPECT_EQ(count_occurrences(xml, "<Grid "), 2);
  ASSERT_EQ(output.steps().size(), 1u);
}

TEST(ParticleOutput, RankWithoutParticlesTakesPartInTheCollectiveWrite) {
  const Communicator comm;
  const std::string dir = fresh_directory("empty_rank", comm);
  ParticleSet particles;
  const TestFields fields = register_fields(particles);
  std::vector<int> counts(static_cast<std::size_t>(comm.size()), 0);
  counts[0] = 4;  // all particles on rank 0, none elsewhere
  fill(particles, fields, 3, comm, counts);
  ParticleOutput output(dir, comm);
  output.write(particles, 3, 0.25);
  expect_frame_matches(read_particle_frame(output.step_file(3), comm), 3, 4);
}

TEST(ParticleOutput, ResumeKeepsStepsUpToTheRestartAndDropsLaterOnes) {
  const Communicator comm;
  const std::string dir = fresh_directory("resume", comm);
  ParticleSet particles;
  const TestFields fields = register_fields(particles);
  const std::vector<int> counts = default_counts(comm);
  {
    ParticleOutput first_run(dir, comm);
    for (const long long step : {0LL, 10LL, 20LL}) {
      fill(particles, fields, step, comm, counts);
      first_run.write(particles, step, 0.01 * step);
    }
  }
  ParticleOutput restarted(dir, comm);
  restarted.resume(10);
  // EXPECT, not ASSERT, before further collective calls: a rank that returned early
  // would leave the others waiting in the next one.
  EXPECT_EQ(restarted.steps().size(), 2u);
  if (restarted.steps().size() == 2u) {
    EXPECT_EQ(restarted.steps()[1].step, 10);
    EXPECT_EQ(restarted.steps()[1].time, 0.01 * 10);
    EXPECT_EQ(restarted.steps()[1].num_particles, total(counts));
    EXPECT_EQ(restarted.steps()[1].fields.size(), 10u) << "every written field but the position";
  }
  EXPECT_FALSE(fs::exists(restarted.step_file(20)));
  fill(particles, fields, 15, comm, counts);
  restarted.write(particles, 15, 0.15);
  const std::string xml = read_text(dir + "/particles.xmf");
  EXPECT_EQ(xml_structure_error(xml), "");
  EXPECT_EQ(count_occurrences(xml, "<Grid "), 4);
  EXPECT_EQ(count_occurrences(xml, "step_000020"), 0);
  EXPECT_LT(xml.find("step_000010.h5"), xml.find("step_000015.h5")) << "grids in step order";
}

TEST(ParticleOutput, UnstorableFieldNameIsRejected) {
  const Communicator comm;
  const std::string dir = fresh_directory("bad_name", comm);
  ParticleSet particles;
  particles.add_scalar({"surface/curvature", FieldType::Scalar, "", "", true, true});
  ParticleOutput output(dir, comm);
  try {
    output.write(particles, 0, 0.0);
    ADD_FAILURE() << "a field name with '/' was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("surface/curvature"), std::string::npos) << e.what();
  }
}

// --- history.csv -----------------------------------------------------------------------

namespace {
std::vector<std::vector<double>> read_csv_rows(const std::string& path, std::string& header) {
  std::ifstream in(path);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) row.push_back(std::strtod(field.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}
double energy_at(double t) { return 1.0 / 3.0 + std::exp(t); }  // needs all 17 digits
}  // namespace

TEST(HistoryWriter, WritesFullPrecisionRowsAndContinuesAfterARestart) {
  const Communicator comm;
  const std::string path = fresh_directory("history", comm) + "/history.csv";
  {
    HistoryWriter history(path, {"kinetic_energy", "volume"}, comm);
    for (int i = 0; i < 4; ++i) history.write_row(0.1 * i, {energy_at(0.1 * i), 2.0 + i});
    // Flushed per line: the rows are on disk while the writer is still open.
    comm.barrier();
    std::string header;
    const auto rows = read_csv_rows(path, header);
    EXPECT_EQ(header, "time,kinetic_energy,volume");
    // EXPECT, not ASSERT, before further collective calls (see above).
    EXPECT_EQ(rows.size(), 4u);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      EXPECT_EQ(rows[i].size(), 3u);
      if (rows[i].size() < 2) continue;
      EXPECT_EQ(rows[i][0], 0.1 * static_cast<double>(i));
      EXPECT_EQ(rows[i][1], energy_at(0.1 * static_cast<double>(i))) << "17 significant digits round-trip";
    }
    EXPECT_THROW(history.write_row(1.0, {1.0}), Error);
  }
  comm.barrier();  // every rank has read the file before rank 0 changes it
  // A row cut short by a crash (no line break) must be dropped on restart.
  if (comm.is_root()) std::ofstream(path, std::ios::app) << "0.35,1.2";
  comm.barrier();
  {
    // Restart from t = 0.15: rows at 0 and 0.1 stay, 0.2 and 0.3 are rewritten.
    HistoryWriter history(path, {"kinetic_energy", "volume"}, comm, 0.15);
    history.write_row(0.2, {-1.0, -2.0});
  }
  comm.barrier();
  std::string header;
  const auto rows = read_csv_rows(path, header);
  EXPECT_EQ(header, "time,kinetic_energy,volume");
  EXPECT_EQ(rows.size(), 3u);
  if (rows.size() == 3u && rows[1].size() == 3u && rows[2].size() == 3u) {
    EXPECT_EQ(rows[0][0], 0.0);
    EXPECT_EQ(rows[1][0], 0.1);
    EXPECT_EQ(rows[1][1], energy_at(0.1));
    EXPECT_EQ(rows[2][0], 0.2);
    EXPECT_EQ(rows[2][1], -1.0);
  }
  comm.barrier();

  // A restart with other columns must not mix them into the old file.
  try {
    HistoryWriter other(path, {"kinetic_energy", "mass"}, comm, 0.1);
    ADD_FAILURE() << "a history with other columns was continued";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("time,kinetic_energy,volume"), std::string::npos) << e.what();
  }
  EXPECT_THROW(HistoryWriter(path + ".2", {"a,b"}, comm), Error);
  EXPECT_THROW(HistoryWriter(path + ".3", {"time"}, comm), Error);
}

TEST(SummaryWriter, RootWritesAJsonFileEveryRankCanReadBack) {
  const Communicator comm;
  const std::string path = fresh_directory("summary", comm) + "/summary.json";
  SummaryWriter summary(path, comm);
  summary.root()["case"] = "dam break";
  summary.root()["ranks"] = comm.size();
  summary.section("volume")["relative_error"] = 1.0 / 3.0;
  summary.section("volume")["diverged"] = std::numeric_limits<double>::quiet_NaN();
  summary.write();
  comm.barrier();
  const JsonValue back = read_json_file(path);
  EXPECT_EQ(back.at("case").as_string(), "dam break");
  EXPECT_EQ(back.at("ranks").as_number(), comm.size());
  EXPECT_EQ(back.at("volume").at("relative_error").as_number(), 1.0 / 3.0);
  EXPECT_TRUE(back.at("volume").at("diverged").is_null());
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  summary.root()["ranks"] = "not a section";
  EXPECT_THROW(summary.section("ranks"), Error);
}
