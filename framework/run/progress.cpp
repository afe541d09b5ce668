#include "framework/run/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ispg {

ProgressMode parse_progress_mode(const std::string& mode, bool is_root) {
  if (!is_root || mode == "none") return ProgressMode::None;
  if (mode == "bar") return ProgressMode::Bar;
  if (mode == "log") return ProgressMode::Log;
  // mpiexec may hand rank 0 a pseudo-terminal even when its own output goes to a file,
  // so a terminal also needs a TERM that can redraw, and CI logs always get plain lines.
  const char* term = std::getenv("TERM");
  const bool redraws = term && std::string(term) != "dumb" && !std::getenv("CI");
  return isatty(STDOUT_FILENO) && redraws ? ProgressMode::Bar : ProgressMode::Log;
}

ProgressReporter::ProgressReporter(ProgressMode mode, double end_time, long max_steps,
                                   double log_interval_s, std::ostream& out)
    : mode_(mode), end_time_(end_time), max_steps_(max_steps), log_interval_(log_interval_s), out_(out) {
  start_ = last_print_ = std::chrono::steady_clock::now();
}

namespace {
std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%02ld:%02ld", s / 60, s % 60);
  return buf;
}
}  // namespace

std::string ProgressReporter::line(double time, long step, double dt, const std::string& extra) const {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double steps_per_s = wall > 0 ? (step - start_step_) / wall : 0.0;
  // Fraction done: the further of time and step count.
  double frac = end_time_ > 0 ? time / end_time_ : 0.0;
  if (max_steps_ > 0 && max_steps_ < 1000000000) frac = std::max(frac, double(step) / max_steps_);
  frac = std::clamp(frac, 0.0, 1.0);
  const double start_frac = end_time_ > 0 ? start_time_ / end_time_ : 0.0;
  const double rate = wall > 0 ? (frac - start_frac) / wall : 0.0;
  const double eta = rate > 0 ? (1.0 - frac) / rate : -1.0;
  char buf[256];
  std::snprintf(buf, sizeof buf, "t = %.6g / %.6g  step %ld  dt %.3g  %.1f steps/s  elapsed %s  ETA %s",
                time, end_time_, step, dt, steps_per_s, clock_text(wall).c_str(), clock_text(eta).c_str());
  std::string s = buf;
  if (mode_ == ProgressMode::Bar) {
    const int width = 24;
    const int filled = static_cast<int>(frac * width);
    s = "[" + std::string(filled, '#') + std::string(width - filled, '.') + "] " +
        std::to_string(static_cast<int>(frac * 100)) + "%  " + s;
  }
  if (!extra.empty()) s += "  " + extra;
  return s;
}

void ProgressReporter::update(double time, long step, double dt, const std::string& extra) {
  if (mode_ == ProgressMode::None) return;
  last_dt_ = dt;
  if (start_step_ < 0) {
    start_step_ = step - 1;
    start_time_ = time - dt;
  }
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (mode_ == ProgressMode::Bar) {
    if (since < 0.2) return;
    out_ << "\r" << line(time, step, dt, extra) << "\x1b[K" << std::flush;
    printed_bar_ = true;
  } else {
    if (since < log_interval_) return;
    out_ << line(time, step, dt, extra) << std::endl;
  }
  last_print_ = now;
}

void ProgressReporter::finish(double time, long step) {
  if (mode_ == ProgressMode::None) return;
  if (mode_ == ProgressMode::Bar) {
    if (printed_bar_) out_ << "\r" << line(time, step, last_dt_, "") << "\x1b[K\n" << std::flush;
  }
}

}  // namespace ispg
