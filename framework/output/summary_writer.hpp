#pragma once
// summary.json: the machine-readable outcome of a run (case, ranks, steps, final time,
// wall time, and sections that modules and verification cases add), rewritten whenever
// the caller wants it current -- typically at checkpoints and at the end of the run.
#include <string>

#include "framework/output/json.hpp"
#include "framework/parallel/communicator.hpp"

namespace ispg {

class SummaryWriter {
 public:
  SummaryWriter(std::string path, const Communicator& comm);

  /// The whole summary, an object whose keys keep the order they were added in.
  JsonValue& root() { return root_; }
  const JsonValue& root() const { return root_; }
  /// root()[name], made an empty object if it does not exist yet.
  JsonValue& section(const std::string& name);

  /// Writes the summary (rank 0, atomically: temporary file then rename); collective,
  /// and a failure throws ispg::Error on every rank. Values must be the same on every
  /// rank; rank 0's are written.
  void write() const;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  Communicator comm_;
  JsonValue root_ = JsonValue::object();
};

}  // namespace ispg
