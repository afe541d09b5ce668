#include "framework/run/run_output.hpp"

#include <filesystem>

#include "framework/output/checkpoint.hpp"
#include "framework/output/history_writer.hpp"
#include "framework/output/particle_output.hpp"
#include "framework/output/summary_writer.hpp"

namespace ispg {

RunOutput::RunOutput(const std::string& directory, bool disabled, int checkpoint_keep, const Communicator& comm)
    : enabled_(!disabled && !directory.empty()), directory_(directory), comm_(comm),
      checkpoint_keep_(checkpoint_keep) {
  if (!enabled_) return;
  if (comm_.is_root()) std::filesystem::create_directories(directory_);
  comm_.barrier();
  particles_ = std::make_unique<ParticleOutput>(directory_, comm_);
  checkpoints_ = std::make_unique<CheckpointWriter>(directory_ + "/checkpoints", checkpoint_keep_, comm_);
}

RunOutput::~RunOutput() = default;

void RunOutput::resume(long long step) {
  if (enabled_) particles_->resume(step);
}

void RunOutput::write_particles(const ParticleSet& particles, long long step, double time) {
  if (enabled_) particles_->write(particles, step, time);
}

std::string RunOutput::write_checkpoint(const ParticleSet& particles, const CheckpointHeader& header) {
  return enabled_ ? checkpoints_->write(particles, header) : std::string();
}

void RunOutput::open_history(const std::vector<std::string>& columns, std::optional<double> restart_time) {
  if (enabled_) history_ = std::make_unique<HistoryWriter>(directory_ + "/history.csv", columns, comm_, restart_time);
}

void RunOutput::write_history(double time, const std::vector<double>& values) {
  if (history_) history_->write_row(time, values);
}

void RunOutput::write_summary(const JsonValue& summary) {
  if (!enabled_) return;
  SummaryWriter w(directory_ + "/summary.json", comm_);
  w.root() = summary;
  w.write();
}

}  // namespace ispg
