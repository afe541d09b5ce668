#pragma once
// Progress of a long run: a one-line bar (simulated time, steps per second, ETA) when
// standard output is a terminal, plain log lines at a wall-clock interval otherwise.
// Only rank 0 prints.
#include <chrono>
#include <ostream>
#include <string>

namespace ispg {

enum class ProgressMode { Bar, Log, None };

/// "auto" picks Bar on a terminal and Log otherwise.
ProgressMode parse_progress_mode(const std::string& mode, bool is_root);

class ProgressReporter {
 public:
  ProgressReporter(ProgressMode mode, double end_time, long max_steps, double log_interval_s,
                   std::ostream& out);
  /// Called after every step; prints when due. `extra` is appended (e.g. solver iterations).
  void update(double time, long step, double dt, const std::string& extra = "");
  /// Ends the bar's line.
  void finish(double time, long step);

 private:
  std::string line(double time, long step, double dt, const std::string& extra) const;

  ProgressMode mode_;
  double end_time_;
  long max_steps_;
  double log_interval_;
  std::ostream& out_;
  std::chrono::steady_clock::time_point start_, last_print_;
  double start_time_ = -1;
  double last_dt_ = 0.0;
  long start_step_ = -1;
  bool printed_bar_ = false;
};

}  // namespace ispg
