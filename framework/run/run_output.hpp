#pragma once
// Everything a run writes, in one place: particle snapshots (HDF5 + one XDMF index),
// checkpoints, history.csv and summary.json in the run's output folder. With --no-output
// every call is a no-op, so the time loop does not branch on it.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/output/json.hpp"
#include "framework/parallel/communicator.hpp"

namespace ispg {

class ParticleSet;
class ParticleOutput;
class CheckpointWriter;
class HistoryWriter;
struct CheckpointHeader;

class RunOutput {
 public:
  /// `directory` empty or `disabled`: nothing is written.
  RunOutput(const std::string& directory, bool disabled, int checkpoint_keep, const Communicator& comm);
  ~RunOutput();

  bool enabled() const { return enabled_; }
  const std::string& directory() const { return directory_; }

  /// For a restart from `step`/`time`: drops later particle snapshots from the index.
  void resume(long long step);
  void write_particles(const ParticleSet& particles, long long step, double time);
  /// Returns the checkpoint's path ("" when disabled).
  std::string write_checkpoint(const ParticleSet& particles, const CheckpointHeader& header);
  /// Opens history.csv with these columns (continuing it after a restart).
  void open_history(const std::vector<std::string>& columns, std::optional<double> restart_time);
  void write_history(double time, const std::vector<double>& values);
  void write_summary(const JsonValue& summary);

 private:
  bool enabled_;
  std::string directory_;
  Communicator comm_;
  int checkpoint_keep_;
  std::unique_ptr<ParticleOutput> particles_;
  std::unique_ptr<CheckpointWriter> checkpoints_;
  std::unique_ptr<HistoryWriter> history_;
};

}  // namespace ispg
