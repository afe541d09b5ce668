#include "framework/output/particle_output.hpp"

#include <algorithm>
#include <filesystem>

#include "framework/core/error.hpp"
#include "framework/output/atomic_file.hpp"
#include "framework/output/finite_field_check.hpp"
#include "framework/output/hdf5_file.hpp"
#include "framework/output/particle_field_io.hpp"
#include "framework/output/root_task.hpp"
#include "framework/output/step_files.hpp"

namespace ispg {

namespace fs = std::filesystem;

namespace {

const char* const kSubdirectory = "particles";

std::string particle_file_name(long long step) { return step_file_name("step", step); }

/// The step numbers of the step files in `directory`, listed by rank 0 and shared.
std::vector<long long> list_step_files(const std::string& directory, const Communicator& comm) {
  std::vector<long long> steps;
  run_on_root(comm, [&] { steps = steps_in_directory(directory, "step"); });
  long long count = static_cast<long long>(steps.size());
  MPI_Bcast(&count, 1, MPI_LONG_LONG, 0, comm.raw());
  steps.resize(static_cast<std::size_t>(count));
  MPI_Bcast(steps.data(), static_cast<int>(count), MPI_LONG_LONG, 0, comm.raw());
  return steps;
}

}  // namespace

ParticleOutput::ParticleOutput(const std::string& directory, const Communicator& comm)
    : directory_(directory), comm_(comm) {
  run_on_root(comm_, [&] { fs::create_directories(fs::path(directory_) / kSubdirectory); });
}

std::string ParticleOutput::step_file(long long step) const {
  return (fs::path(directory_) / kSubdirectory / particle_file_name(step)).string();
}

std::string ParticleOutput::xdmf_file() const { return (fs::path(directory_) / "particles.xmf").string(); }

std::string ParticleOutput::write(const ParticleSet& particles, long long step, double time) {
  XdmfStep entry;
  entry.step = step;
  entry.time = time;
  entry.hdf5_file = std::string(kSubdirectory) + "/" + particle_file_name(step);
  const int position = particles.find_field("position");
  std::vector<int> fields;  // written after the position, in registry order
  for (int f = 0; f < particles.num_fields(); ++f) {
    const FieldInfo& info = particles.field_info(f);
    if (!info.output || f == position) continue;
    require_storable_field_name(info.name);
    fields.push_back(f);
    entry.fields.push_back({info.name, info.type});
  }

  try {
    check_finite_fields(particles, step, comm_);
  } catch (const InstabilityError& e) {
    throw InstabilityError(std::string(e.what()) + "; particle output for step " + std::to_string(step) +
                           " was not written");
  }

  const RowBlock block = RowBlock::from_local_counts(particles.num_owned(), comm_);
  entry.num_particles = block.global;
  const std::string path = step_file(step);
  // Written under a temporary name and renamed when complete: a crash mid-write never
  // leaves a truncated step file that looks finished.
  const std::string temporary = temporary_path_for(path);
  {
    Hdf5File file(temporary, Hdf5File::Mode::CreateTruncate, comm_);
    file.write_attribute("/", "time", time);
    file.write_attribute("/", "step", step);
    file.write_attribute("/", "num_particles", block.global);
    // Point-cell connectivity for the XDMF Polyvertex topology: particle i of the file
    // is vertex i.
    std::vector<std::int64_t> vertices(static_cast<std::size_t>(block.local));
    for (std::size_t i = 0; i < vertices.size(); ++i) vertices[i] = block.offset + static_cast<std::int64_t>(i);
    file.write_rows(kXdmfConnectivityDataset, vertices.data(), 0, block);
    file.create_group(kXdmfFieldGroup);
    std::vector<int> written = {position};
    written.insert(written.end(), fields.begin(), fields.end());
    for (const int f : written) {
      const FieldInfo& info = particles.field_info(f);
      const std::string dataset = xdmf_field_dataset(info.name);
      write_particle_field(file, dataset, particles, f, block);
      file.write_attribute(dataset, "unit", info.unit);
      file.write_attribute(dataset, "description", info.description);
    }
    file.close();
  }
  run_on_root(comm_, [&] { commit_file(temporary, path); });

  add_to_index(std::move(entry));
  write_index();
  return path;
}

void ParticleOutput::resume(long long restart_step) {
  const std::string subdirectory = (fs::path(directory_) / kSubdirectory).string();
  const std::vector<long long> found = list_step_files(subdirectory, comm_);
  steps_.clear();
  for (const long long step : found) {
    if (step > restart_step) {
      run_on_root(comm_, [&] { fs::remove(step_file(step)); });
      continue;
    }
    Hdf5File file(step_file(step), Hdf5File::Mode::ReadOnly, comm_);
    XdmfStep entry;
    entry.step = file.read_integer_attribute("/", "step");
    entry.time = file.read_double_attribute("/", "time");
    entry.num_particles = file.read_integer_attribute("/", "num_particles");
    entry.hdf5_file = std::string(kSubdirectory) + "/" + particle_file_name(step);
    for (const std::string& name : file.dataset_names(kXdmfFieldGroup)) {
      if (name == "position") continue;
      entry.fields.push_back({name, field_type_of(file.shape(xdmf_field_dataset(name)), name, file.path())});
    }
    add_to_index(std::move(entry));
  }
  write_index();
}

void ParticleOutput::add_to_index(XdmfStep entry) {
  const auto same_step = [&](const XdmfStep& s) { return s.step == entry.step; };
  steps_.erase(std::remove_if(steps_.begin(), steps_.end(), same_step), steps_.end());
  const auto later = std::upper_bound(steps_.begin(), steps_.end(), entry.step,
                                      [](long long step, const XdmfStep& s) { return step < s.step; });
  steps_.insert(later, std::move(entry));
}

void ParticleOutput::write_index() const {
  run_on_root(comm_, [&] { write_file_atomically(xdmf_file(), xdmf_document(steps_)); });
}

// --- reading ------------------------------------------------------------------------------

namespace {
std::size_t field_index(const ParticleFrame& frame, const std::string& name) {
  for (std::size_t i = 0; i < frame.field_names.size(); ++i)
    if (frame.field_names[i] == name) return i;
  std::string names;
  for (const auto& n : frame.field_names) names += (names.empty() ? "" : ", ") + n;
  throw Error("particle frame of step " + std::to_string(frame.step) + " has no field '" + name +
              "'; its fields are: " + names);
}
}  // namespace

const std::vector<double>& ParticleFrame::real(const std::string& name) const {
  const std::size_t i = field_index(*this, name);
  if (field_types[i] == FieldType::Integer) throw Error("field '" + name + "' is an integer field, not a real one");
  return real_values[i];
}

const std::vector<std::int64_t>& ParticleFrame::integer(const std::string& name) const {
  const std::size_t i = field_index(*this, name);
  if (field_types[i] != FieldType::Integer) throw Error("field '" + name + "' is a real field, not an integer one");
  return integer_values[i];
}

ParticleFrame read_particle_frame(const std::string& path, const Communicator& comm) {
  Hdf5File file(path, Hdf5File::Mode::ReadOnly, comm);
  ParticleFrame frame;
  frame.step = file.read_integer_attribute("/", "step");
  frame.time = file.read_double_attribute("/", "time");
  frame.num_particles = file.read_integer_attribute("/", "num_particles");
  const RowBlock all = RowBlock::everything(frame.num_particles);
  for (const std::string& name : file.dataset_names(kXdmfFieldGroup)) {
    const std::string dataset = xdmf_field_dataset(name);
    const FieldType type = field_type_of(file.shape(dataset), name, path);
    frame.field_names.push_back(name);
    frame.field_types.push_back(type);
    frame.real_values.emplace_back();
    frame.integer_values.emplace_back();
    const auto n = static_cast<std::size_t>(frame.num_particles);
    if (type == FieldType::Integer) {
      frame.integer_values.back().resize(n);
      file.read_rows(dataset, frame.integer_values.back().data(), 0, all);
    } else {
      const int columns = type == FieldType::Vector ? 3 : 0;
      frame.real_values.back().resize(n * (type == FieldType::Vector ? 3 : 1));
      file.read_rows(dataset, frame.real_values.back().data(), columns, all);
    }
  }
  return frame;
}

}  // namespace ispg
