#include "framework/output/checkpoint.hpp"

#include <filesystem>
#include <numeric>

#include "framework/core/error.hpp"
#include "framework/output/atomic_file.hpp"
#include "framework/output/hdf5_file.hpp"
#include "framework/output/particle_field_io.hpp"
#include "framework/output/root_task.hpp"
#include "framework/output/step_files.hpp"

namespace ispg {

namespace fs = std::filesystem;

namespace {

const char* const kPrefix = "checkpoint";
const char* const kFormat = "ispg checkpoint";
// Bump when the layout changes; read_checkpoint refuses versions it does not know.
const long long kFormatVersion = 1;

/// A field as stored: its name and type.
struct StoredField {
  std::string name;
  FieldType type;
};

std::vector<StoredField> checkpoint_fields(const ParticleSet& particles) {
  std::vector<StoredField> fields;
  for (int f = 0; f < particles.num_fields(); ++f) {
    const FieldInfo& info = particles.field_info(f);
    if (info.checkpoint) fields.push_back({info.name, info.type});
  }
  return fields;
}

/// Throws unless the file's fields and the set's checkpoint fields agree in names and
/// types, listing every difference so one failed restart shows all of them.
void require_same_fields(const std::vector<StoredField>& in_file, const std::vector<StoredField>& registered,
                         const std::string& path) {
  std::string missing, extra, mistyped;
  const auto append = [](std::string& list, const std::string& item) { list += (list.empty() ? "" : ", ") + item; };
  for (const StoredField& f : in_file) {
    const StoredField* match = nullptr;
    for (const StoredField& r : registered)
      if (r.name == f.name) match = &r;
    if (match == nullptr)
      append(missing, "'" + f.name + "' (" + field_type_name(f.type) + ")");
    else if (match->type != f.type)
      append(mistyped, "'" + f.name + "' is " + field_type_name(f.type) + " in the checkpoint but registered as " +
                           field_type_name(match->type));
  }
  for (const StoredField& r : registered) {
    bool found = false;
    for (const StoredField& f : in_file) found = found || f.name == r.name;
    if (!found) append(extra, "'" + r.name + "' (" + field_type_name(r.type) + ")");
  }
  if (missing.empty() && extra.empty() && mistyped.empty()) return;
  std::string message = "checkpoint '" + path + "' does not match the registered particle fields:";
  if (!missing.empty()) message += " in the checkpoint but not registered: " + missing + ";";
  if (!extra.empty()) message += " registered (with checkpoint=true) but not in the checkpoint: " + extra + ";";
  if (!mistyped.empty()) message += " different type: " + mistyped + ";";
  message += " register the same fields (are the same modules enabled as in the run that wrote it?)";
  throw Error(message);
}

std::vector<StoredField> fields_in_file(const Hdf5File& file) {
  std::vector<StoredField> fields;
  for (const std::string& name : file.dataset_names("/fields"))
    fields.push_back({name, field_type_of(file.shape("/fields/" + name), name, file.path())});
  return fields;
}

CheckpointHeader read_header(const Hdf5File& file) {
  const std::string& path = file.path();
  if (!file.has_attribute("/", "format") || file.read_string_attribute("/", "format") != kFormat)
    throw Error("'" + path + "' is not an ISPG checkpoint (no attribute format = \"" + kFormat + "\")");
  const long long version = file.read_integer_attribute("/", "format_version");
  if (version != kFormatVersion)
    throw Error("checkpoint '" + path + "' has format version " + std::to_string(version) +
                "; this build reads version " + std::to_string(kFormatVersion));
  CheckpointHeader header;
  header.time = file.read_double_attribute("/", "time");
  header.step = file.read_integer_attribute("/", "step");
  header.dt = file.read_double_attribute("/", "dt");
  header.case_name = file.read_string_attribute("/", "case_name");
  header.num_ranks = static_cast<int>(file.read_integer_attribute("/", "num_ranks"));
  for (const std::int64_t n : file.read_replicated_integers("/owned_counts")) header.owned_counts.push_back(n);
  if (static_cast<int>(header.owned_counts.size()) != header.num_ranks)
    throw Error("checkpoint '" + path + "' is inconsistent: " + std::to_string(header.owned_counts.size()) +
                " owned counts for " + std::to_string(header.num_ranks) + " ranks");
  const auto scalar_names = file.read_strings("/extra/scalar_names");
  const auto scalar_values = file.read_replicated_doubles("/extra/scalar_values");
  const auto string_names = file.read_strings("/extra/string_names");
  const auto string_values = file.read_strings("/extra/string_values");
  if (scalar_names.size() != scalar_values.size() || string_names.size() != string_values.size())
    throw Error("checkpoint '" + path + "' is inconsistent: extra names and values differ in number");
  for (std::size_t i = 0; i < scalar_names.size(); ++i) header.scalars[scalar_names[i]] = scalar_values[i];
  for (std::size_t i = 0; i < string_names.size(); ++i) header.strings[string_names[i]] = string_values[i];
  return header;
}

/// This rank's rows of the file: its written slice, or an even contiguous split.
RowBlock rows_to_read(const CheckpointHeader& header, CheckpointSplit split, const Communicator& comm) {
  const long long total = std::accumulate(header.owned_counts.begin(), header.owned_counts.end(), 0LL);
  RowBlock block;
  block.global = total;
  if (split == CheckpointSplit::AsWritten && header.num_ranks == comm.size()) {
    block.local = header.owned_counts[static_cast<std::size_t>(comm.rank())];
    for (int r = 0; r < comm.rank(); ++r) block.offset += header.owned_counts[static_cast<std::size_t>(r)];
    return block;
  }
  const long long base = total / comm.size();
  const long long remainder = total % comm.size();
  const long long rank = comm.rank();
  block.local = base + (rank < remainder ? 1 : 0);
  block.offset = rank * base + std::min(rank, remainder);
  return block;
}

}  // namespace

// --- writing ------------------------------------------------------------------------------

CheckpointWriter::CheckpointWriter(const std::string& directory, int keep_last, const Communicator& comm)
    : directory_(directory), keep_last_(keep_last), comm_(comm) {
  if (keep_last < 1)
    throw Error("checkpoint: keep_last is " + std::to_string(keep_last) + "; it must be at least 1");
  run_on_root(comm_, [&] { fs::create_directories(directory_); });
}

std::string CheckpointWriter::checkpoint_file(long long step) const {
  return (fs::path(directory_) / step_file_name(kPrefix, step)).string();
}

std::string CheckpointWriter::write(const ParticleSet& particles, const CheckpointHeader& header) {
  const RowBlock block = RowBlock::from_local_counts(particles.num_owned(), comm_);
  const std::vector<long long> owned_counts = comm_.all_gather(static_cast<long long>(particles.num_owned()));
  for (int f = 0; f < particles.num_fields(); ++f)
    if (particles.field_info(f).checkpoint) require_storable_field_name(particles.field_info(f).name);

  const std::string path = checkpoint_file(header.step);
  const std::string temporary = temporary_path_for(path);
  {
    Hdf5File file(temporary, Hdf5File::Mode::CreateTruncate, comm_);
    file.write_attribute("/", "format", std::string(kFormat));
    file.write_attribute("/", "format_version", kFormatVersion);
    file.write_attribute("/", "time", header.time);
    file.write_attribute("/", "step", header.step);
    file.write_attribute("/", "dt", header.dt);
    file.write_attribute("/", "case_name", header.case_name);
    file.write_attribute("/", "num_ranks", static_cast<long long>(comm_.size()));
    file.write_replicated("/owned_counts", std::vector<std::int64_t>(owned_counts.begin(), owned_counts.end()));

    file.create_group("/fields");
    for (int f = 0; f < particles.num_fields(); ++f) {
      const FieldInfo& info = particles.field_info(f);
      if (!info.checkpoint) continue;
      const std::string dataset = "/fields/" + info.name;
      write_particle_field(file, dataset, particles, f, block);
      file.write_attribute(dataset, "type", std::string(field_type_name(info.type)));
    }

    // Extra values as parallel name and value lists: any key is allowed and there is
    // no size limit, unlike HDF5 attributes.
    file.create_group("/extra");
    std::vector<std::string> names, texts;
    std::vector<double> values;
    for (const auto& [name, value] : header.scalars) {
      names.push_back(name);
      values.push_back(value);
    }
    file.write_strings("/extra/scalar_names", names);
    file.write_replicated("/extra/scalar_values", values);
    names.clear();
    for (const auto& [name, text] : header.strings) {
      names.push_back(name);
      texts.push_back(text);
    }
    file.write_strings("/extra/string_names", names);
    file.write_strings("/extra/string_values", texts);
    file.close();
  }
  run_on_root(comm_, [&] { commit_file(temporary, path); });
  prune(header.step);
  return path;
}

void CheckpointWriter::prune(long long newest_step) const {
  run_on_root(comm_, [&] {
    std::vector<long long> kept;
    for (const long long step : steps_in_directory(directory_, kPrefix)) {
      if (step > newest_step)
        fs::remove(checkpoint_file(step));  // from an abandoned continuation
      else
        kept.push_back(step);
    }
    const std::size_t keep = static_cast<std::size_t>(keep_last_);
    for (std::size_t i = 0; i + keep < kept.size(); ++i) fs::remove(checkpoint_file(kept[i]));
    // Temporaries left by a crash while writing are never complete checkpoints.
    for (const auto& entry : fs::directory_iterator(directory_)) {
      const std::string name = entry.path().filename().string();
      const std::string suffix = ".h5.tmp";
      if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
          step_of_file_name(name.substr(0, name.size() - 4), kPrefix) >= 0)
        fs::remove(entry.path());
    }
  });
}

std::vector<std::string> list_checkpoints(const std::string& directory) {
  std::vector<std::string> paths;
  for (const long long step : steps_in_directory(directory, kPrefix))
    paths.push_back((fs::path(directory) / step_file_name(kPrefix, step)).string());
  return paths;
}

std::string latest_checkpoint(const std::string& directory) {
  const std::vector<std::string> paths = list_checkpoints(directory);
  return paths.empty() ? std::string() : paths.back();
}

// --- reading ------------------------------------------------------------------------------

CheckpointHeader read_checkpoint_header(const std::string& path, const Communicator& comm) {
  Hdf5File file(path, Hdf5File::Mode::ReadOnly, comm);
  return read_header(file);
}

CheckpointHeader read_checkpoint(const std::string& path, ParticleSet& particles, const Communicator& comm,
                                 CheckpointSplit split) {
  Hdf5File file(path, Hdf5File::Mode::ReadOnly, comm);
  CheckpointHeader header = read_header(file);
  require_same_fields(fields_in_file(file), checkpoint_fields(particles), path);

  const RowBlock block = rows_to_read(header, split, comm);
  // Start from zero so fields that are not checkpointed do not keep stale values.
  particles.resize_owned(0);
  particles.resize_owned(static_cast<int>(block.local));
  for (int f = 0; f < particles.num_fields(); ++f) {
    const FieldInfo& info = particles.field_info(f);
    if (info.checkpoint) read_particle_field(file, "/fields/" + info.name, particles, f, block);
  }
  return header;
}

}  // namespace ispg
