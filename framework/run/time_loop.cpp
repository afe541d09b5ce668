#include "framework/run/time_loop.hpp"

#include <Teuchos_Array.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/discretization/discretization.hpp"
#include "framework/output/checkpoint.hpp"
#include "framework/output/finite_field_check.hpp"
#include "framework/run/fast_motion_watch.hpp"
#include "framework/run/progress.hpp"
#include "framework/run/run_output.hpp"
#include "framework/run/run_summary.hpp"
#include "framework/run/simulation.hpp"
#include "framework/run/step_control.hpp"

namespace ispg {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The fastest particle, checked against stability.max_speed: a blow-up often shows as
// runaway velocities a few steps before NaNs appear. And its Courant number |v| dt / h with
// the step just taken, checked against stability.max_courant: the step was chosen so that
// the speeds before it moved no particle more than `safety` spacings, so a particle that
// would now move several spacings sped up several-fold within one step. That is a burst,
// caught before the pressure solve that follows fails on it; the state before the step is
// then the one saved. Measured on a drop on a pad that burst: stopped at step 117 (speed 29),
// step 116 (speed 3.6) saved; without the check the solve of step 118 failed and the state
// saved was step 117's, the burst itself.
// Returns the fastest particle for the fast-motion watch.
FastestParticle check_speed(const ParticleSet& ps, double max_speed, double max_courant, double dt, long step,
                            const Communicator& comm) {
  double vmax = 0.0, courant = 0.0;
  int worst = -1, fastest_per_spacing = -1;
  for (int i = 0; i < ps.num_owned(); ++i) {
    const double v = std::max(ps.velocity()[i].norm(), ps.smoothed_velocity()[i].norm());
    if (v > vmax) vmax = v, worst = i;
    const double c = v * dt / ps.spacing()[i];
    if (c > courant) courant = c, fastest_per_spacing = i;
  }
  const double global = comm.max(vmax);
  const double global_courant = comm.max(courant);
  std::ostringstream s;
  if (global > max_speed) {
    s << "step " << step << ": particle speed " << global << " exceeds stability.max_speed " << max_speed;
    if (vmax == global && worst >= 0)
      s << " (particle " << ps.global_id()[worst] << " at " << ps.position()[worst].transpose() << ")";
    throw InstabilityError(s.str());
  }
  if (max_courant > 0 && global_courant > max_courant) {
    s << "step " << step << ": a particle's speed times the step is " << global_courant
      << " spacings, above stability.max_courant " << max_courant << " (a burst: the speed grew several-fold in one step)";
    if (courant == global_courant && fastest_per_spacing >= 0)
      s << " (particle " << ps.global_id()[fastest_per_spacing] << " at "
        << ps.position()[fastest_per_spacing].transpose() << ", speed "
        << std::max(ps.velocity()[fastest_per_spacing].norm(), ps.smoothed_velocity()[fastest_per_spacing].norm())
        << ")";
    throw InstabilityError(s.str());
  }
  return {global, vmax == global ? worst : -1};
}

}  // namespace

TimeLoop::TimeLoop(Simulation& sim, RunOutput& output, const RunOptions& options)
    : sim_(sim), output_(output), options_(options) {}

RunResult TimeLoop::run() {
  const auto& p = sim_.parameters();
  const auto& time = p.sublist("time");
  const auto& out = p.sublist("output");
  const auto& stab = p.sublist("stability");
  const Communicator& comm = sim_.comm();

  const double end_time = time.get<double>("end_time");
  const long max_steps = options_.max_steps >= 0 ? options_.max_steps : time.get<int>("max_steps");
  const double min_dt = time.get<double>("min_dt");
  const bool stop_at_steady = time.get<bool>("stop_at_steady_state");
  const auto control = make_step_control(time);
  const double output_interval = out.get<double>("interval");
  const int history_every = out.get<int>("history_every");
  const int checkpoint_every = out.get<int>("checkpoint_every");
  const double checkpoint_wall = out.get<double>("checkpoint_wall_seconds");
  const int check_every = stab.get<int>("check_every");
  const double max_speed = stab.get<double>("max_speed");
  const double max_courant = stab.get<double>("max_courant");
  FastMotionWatch fast_motion(stab.get<double>("max_speed_ratio"), stab.get<int>("max_fast_steps"));
  const std::string progress_mode = options_.progress.empty() ? out.get<std::string>("progress") : options_.progress;
  ProgressReporter progress(parse_progress_mode(progress_mode, comm.is_root()), end_time, max_steps,
                            out.get<double>("log_interval"), std::cout);

  const bool restarted = !options_.restart_file.empty();
  const long first_step = sim_.step_;
  const double initial_volume = sim_.total_volume();

  for (auto& slot : sim_.modules_) slot.module->initialise(sim_);

  // History columns are fixed at the start: the built-in ones, then every metric.
  sim_.refresh_metrics();
  std::vector<std::string> columns = {"step", "dt", "kinetic_energy", "total_volume", "solver_iterations"};
  for (const auto& m : sim_.metrics().all())
    if (m.in_history) columns.push_back(m.name);
  output_.open_history(columns, restarted ? std::optional<double>(sim_.time_) : std::nullopt);
  auto history_row = [&](double dt, int iterations) {
    std::vector<double> row = {double(sim_.step_), dt, sim_.kinetic_energy(), sim_.total_volume(), double(iterations)};
    sim_.refresh_metrics();
    for (std::size_t c = 5; c < columns.size(); ++c) {
      const Metric* m = sim_.metrics().find(columns[c]);
      row.push_back(m ? m->value : std::numeric_limits<double>::quiet_NaN());
    }
    output_.write_history(sim_.time_, row);
  };

  long last_output_step = -1;
  auto write_particles = [&]() {
    output_.write_particles(sim_.particles_, sim_.step_, sim_.time_);
    last_output_step = sim_.step_;
  };
  if (restarted) {
    output_.resume(sim_.step_);
    last_output_step = sim_.step_;
  } else {
    check_finite_fields(sim_.particles_, sim_.step_, comm);
    write_particles();
    history_row(0.0, 0);
  }

  const auto t0 = Clock::now();
  auto last_checkpoint = Clock::now();
  double next_output = output_interval > 0 ? (std::floor(sim_.time_ / output_interval + 1e-9) + 1) * output_interval
                                           : std::numeric_limits<double>::infinity();
  double dt = sim_.previous_dt_ > 0 ? sim_.previous_dt_ : time.get<double>("dt") / time.get<double>("growth");
  if (time.get<std::string>("step_control") == "fixed") dt = time.get<double>("dt");

  // The last good state, restored and saved if a step blows up.
  ParticleSet last_good = sim_.particles_;
  CheckpointHeader last_good_header = sim_.checkpoint_header();
  RunResult result;
  const double time_eps = 1e-12 * std::max(1.0, std::abs(end_time));

  try {
    while (true) {
      if (sim_.time_ >= end_time - time_eps) { result.stop_reason = "end_time"; break; }
      if (sim_.step_ >= max_steps) { result.stop_reason = "max_steps"; break; }

      double limit = std::numeric_limits<double>::infinity();
      for (const auto& slot : sim_.modules_) limit = std::min(limit, slot.module->max_time_step(sim_));
      dt = control->next(dt, limit, end_time - sim_.time_);
      if (!(dt >= min_dt))
        throw InstabilityError("step " + std::to_string(sim_.step_) + ": the time step " + std::to_string(dt) +
                               " fell below time.min_dt = " + std::to_string(min_dt) +
                               " (the modules' stability limit is " + std::to_string(limit) + ")");
      sim_.dt_ = dt;
      sim_.solves_this_step_.clear();

      try {
        for (Stage stage : kAllStages)
          for (auto& slot : sim_.modules_) {
            const auto stages = slot.module->stages();
            if (std::find(stages.begin(), stages.end(), stage) == stages.end()) continue;
            const auto s0 = Clock::now();
            slot.module->run(stage, sim_);
            slot.seconds += seconds_since(s0);
          }
        if (sim_.particles_moved_) {
          sim_.discretization_->update(sim_.particles_);
          sim_.particles_moved_ = false;
        }
      } catch (const InstabilityError&) {
        throw;
      } catch (const InputError&) {
        throw;
      } catch (const Error& e) {
        // A numerical failure inside a step (a singular moment matrix once particles have
        // scattered, a degenerate row) is the state going bad: stop as for a blow-up, with
        // the last good state saved.
        throw InstabilityError("step " + std::to_string(sim_.step_ + 1) + " failed: " + e.what());
      }

      sim_.time_ += dt;
      sim_.previous_dt_ = dt;
      ++sim_.step_;
      ++result.steps;

      if (sim_.step_ % check_every == 0) {
        check_finite_fields(sim_.particles_, sim_.step_, comm);
        const FastestParticle fastest = check_speed(sim_.particles_, max_speed, max_courant, dt, sim_.step_, comm);
        fast_motion.observe(sim_.particles_, sim_.step_, fastest, particle_speed_scale(sim_));
      }
      int iterations = 0;
      for (const auto& r : sim_.solves_this_step_) iterations += r.iterations;
      if (sim_.step_ % history_every == 0) history_row(dt, iterations);
      if (sim_.time_ >= next_output - time_eps) {
        write_particles();
        while (next_output <= sim_.time_ + time_eps) next_output += output_interval;
      }
      const bool steady = stop_at_steady && std::all_of(sim_.modules_.begin(), sim_.modules_.end(),
                              [&](const ModuleSlot& s) { return s.module->at_steady_state(sim_); });
      // Checkpoint on the step count or on wall time (decided on rank 0, so all agree).
      const bool wall_due = comm.max(seconds_since(last_checkpoint) >= checkpoint_wall ? 1 : 0) == 1;
      const bool step_due = checkpoint_every > 0 && sim_.step_ % checkpoint_every == 0;
      if (step_due || wall_due) {
        output_.write_checkpoint(sim_.particles_, sim_.checkpoint_header());
        last_checkpoint = Clock::now();
      }
      // The reused preconditioners and the neighbour lists (built at earlier positions, in
      // an earlier particle order) are state the checkpoint does not hold: rebuilt here as a
      // restart rebuilds them. Not at the wall-time checkpoints, whose steps depend on the
      // machine's speed: a restart from one agrees with the uninterrupted run to round-off.
      if (step_due) sim_.rebuild_as_restarted();
      std::string extra;
      if (iterations > 0) extra = std::to_string(iterations) + " solver its";
      progress.update(sim_.time_, sim_.step_, dt, extra);
      // A state inside a fast-motion episode is not saved as good: if the episode ends the
      // run, the state before it is (fast_motion_watch.hpp).
      if (!fast_motion.in_episode()) {
        last_good = sim_.particles_;
        last_good_header = sim_.checkpoint_header();
      }
      if (steady) { result.stop_reason = "steady_state"; break; }
    }
  } catch (const InstabilityError& e) {
    progress.finish(sim_.time_, sim_.step_);
    std::string saved;
    try {
      saved = output_.write_checkpoint(last_good, last_good_header);
      output_.write_particles(last_good, last_good_header.step, last_good_header.time);
    } catch (const std::exception& inner) {
      saved = std::string("(saving failed: ") + inner.what() + ")";
    }
    result.wall_seconds = seconds_since(t0);
    output_.write_summary(make_run_summary(sim_, result, initial_volume, "unstable", e.what()));
    throw InstabilityError(std::string(e.what()) + "\nThe last good state (step " +
                           std::to_string(last_good_header.step) + ", t = " +
                           std::to_string(last_good_header.time) + ") was saved" +
                           (saved.empty() ? std::string(" nowhere (--no-output)") : " to " + saved));
  }
  progress.finish(sim_.time_, sim_.step_);
  result.wall_seconds = seconds_since(t0);
  if (last_output_step != sim_.step_) write_particles();
  if (sim_.step_ != first_step) output_.write_checkpoint(sim_.particles_, sim_.checkpoint_header());
  output_.write_summary(make_run_summary(sim_, result, initial_volume, "completed", ""));
  return result;
}

}  // namespace ispg
