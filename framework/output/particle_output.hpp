#pragma once
// Particle output for visualisation: one HDF5 file per output step,
//   <directory>/particles/step_<step>.h5
// written collectively by all ranks (each rank writes its owned particles as one
// contiguous block of rows, in rank order), and one XDMF index per run,
//   <directory>/particles.xmf
// that ParaView opens as a time series. The index is rewritten (atomically) after every
// step, so it is valid and complete up to the last finished step even if the run
// crashes later.
//
// A step file holds one dataset per field with FieldInfo::output set ("position" always),
// "/fields/<name>": scalar fields N float64, vector fields N x 3 float64, integer fields
// N int64, each with attributes "unit" and "description"; the point-cell connectivity
// "/connectivity" (0 .. N-1, for the XDMF topology); and attributes "time", "step" and
// "num_particles" on the root group. Rows are in rank order, so a particle's row changes
// with the partition: identify particles by the "global_id" field.
#include <string>
#include <vector>

#include "framework/output/xdmf_index.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

class ParticleOutput {
 public:
  /// Creates <directory>/particles/ (collective). Existing step files are left alone
  /// until resume() or write() touches them.
  ParticleOutput(const std::string& directory, const Communicator& comm);

  /// Writes the owned particles of `particles` as step `step` at time `time` and
  /// rewrites the XDMF index; collective. Before anything is written, every real field
  /// of the owned particles is checked: a NaN or infinity throws ispg::InstabilityError
  /// (on every rank) naming the field, particle and step, and no file is written for
  /// this step. Writing a step again replaces it. Returns the step file's path.
  std::string write(const ParticleSet& particles, long long step, double time);

  /// For a restart from step `restart_step`: rebuilds the index from the step files
  /// already in the directory with step <= restart_step, deletes the step files after it
  /// (they belong to the abandoned continuation of the earlier run), and rewrites the
  /// XDMF index; collective.
  void resume(long long restart_step);

  std::string step_file(long long step) const;
  std::string xdmf_file() const;
  /// The steps in the index, in step order.
  const std::vector<XdmfStep>& steps() const { return steps_; }

 private:
  void add_to_index(XdmfStep entry);
  void write_index() const;

  std::string directory_;
  Communicator comm_;
  std::vector<XdmfStep> steps_;
};

/// The contents of one step file, read whole on every rank (for tests and tools;
/// collective over `comm`).
struct ParticleFrame {
  long long step = 0;
  double time = 0.0;
  long long num_particles = 0;
  std::vector<std::string> field_names;  ///< in the order they were written
  std::vector<FieldType> field_types;
  /// Values of field `name`: scalar (N), vector (N x 3, row-major) or integer (N).
  const std::vector<double>& real(const std::string& name) const;
  const std::vector<std::int64_t>& integer(const std::string& name) const;

  std::vector<std::vector<double>> real_values;        ///< per field; empty for integer fields
  std::vector<std::vector<std::int64_t>> integer_values;  ///< per field; empty for real fields
};

ParticleFrame read_particle_frame(const std::string& path, const Communicator& comm);

}  // namespace ispg
