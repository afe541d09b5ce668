#pragma once
// The time loop: step-size control, the stages of every module, stability checks,
// history, particle snapshots, checkpoints, progress, and the stop conditions (end time,
// step count, steady state). A run that becomes unstable stops with a clear message after
// saving the last good state.
#include <string>

#include "framework/run/run_options.hpp"

namespace ispg {

class Simulation;
class RunOutput;

struct RunResult {
  long steps = 0;               ///< steps taken by this invocation
  double wall_seconds = 0.0;
  std::string stop_reason;      ///< "end_time", "max_steps", "steady_state"
};

class TimeLoop {
 public:
  TimeLoop(Simulation& sim, RunOutput& output, const RunOptions& options);
  /// Runs to a stop condition. Throws InstabilityError (after saving the last good state)
  /// when the run blows up.
  RunResult run();

 private:
  Simulation& sim_;
  RunOutput& output_;
  RunOptions options_;
};

}  // namespace ispg
