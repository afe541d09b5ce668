#pragma once
// Checkpoint and restart: the full state of a run in one HDF5 file,
//   <directory>/checkpoint_<step>.h5
// written collectively by all ranks. It holds every field with FieldInfo::checkpoint of
// the owned particles (global ids included: they are a field like any other), stored
// rank after rank, and a header with the time, step, time step, case name, the rank count
// and per-rank owned counts of the writing run, and named extra values that modules and
// the time loop need to continue exactly (previous time step, module state).
//
// A checkpoint is written under a temporary name and renamed when complete, so a crash
// while writing leaves the previous checkpoints intact and never a broken one.
#include <map>
#include <string>
#include <vector>

#include "framework/parallel/communicator.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

struct CheckpointHeader {
  double time = 0.0;
  long long step = 0;
  double dt = 0.0;
  std::string case_name;
  /// Rank count and owned particles per rank of the writing run. write() fills them in
  /// from the communicator and the particle set; the values passed in are ignored.
  int num_ranks = 0;
  std::vector<long long> owned_counts;
  /// Extra state by name; must be the same on every rank (rank 0's values are stored).
  std::map<std::string, double> scalars;
  std::map<std::string, std::string> strings;
};

class CheckpointWriter {
 public:
  /// Checkpoints go to `directory` (created if needed; collective). After each write
  /// only the `keep_last` most recent checkpoints (by step) are kept; keep_last >= 1.
  CheckpointWriter(const std::string& directory, int keep_last, const Communicator& comm);

  /// Writes the owned particles' checkpoint fields and `header` as checkpoint
  /// `header.step`; collective. Checkpoints in the directory with a later step belong to
  /// a run that was abandoned by restarting from an earlier one, and are deleted; of the
  /// rest the oldest beyond keep_last are deleted. Returns the checkpoint's path.
  std::string write(const ParticleSet& particles, const CheckpointHeader& header);

  std::string checkpoint_file(long long step) const;

 private:
  void prune(long long newest_step) const;

  std::string directory_;
  int keep_last_;
  Communicator comm_;
};

/// Paths of the checkpoints in `directory`, oldest step first (not collective).
std::vector<std::string> list_checkpoints(const std::string& directory);
/// Path of the checkpoint with the highest step in `directory`, or "" if there is none.
std::string latest_checkpoint(const std::string& directory);

/// How read_checkpoint distributes the particles over the ranks of the reading run.
enum class CheckpointSplit {
  /// Each rank gets exactly the slice it wrote if the rank count is the same as the
  /// writing run's (so a restart reproduces the uninterrupted run bit for bit);
  /// otherwise as Even.
  AsWritten,
  /// Contiguous blocks of (nearly) equal size in file order, whatever the writing run
  /// was; the caller repartitions and migrates afterwards.
  Even,
};

/// The header of a checkpoint; collective.
CheckpointHeader read_checkpoint_header(const std::string& path, const Communicator& comm);

/// Reads a checkpoint into `particles`, which must have exactly the checkpoint fields of
/// the file registered (same names and types; fields without FieldInfo::checkpoint are
/// not compared and come back zero). Throws ispg::Error listing the missing, extra and
/// mistyped fields otherwise. Replaces the owned particles and drops ghosts; collective.
CheckpointHeader read_checkpoint(const std::string& path, ParticleSet& particles, const Communicator& comm,
                                 CheckpointSplit split = CheckpointSplit::AsWritten);

}  // namespace ispg
