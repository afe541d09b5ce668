#include "framework/run/run_summary.hpp"

#include <cmath>

#include "framework/core/build_info.hpp"
#include "framework/parallel/threads.hpp"
#include "framework/run/simulation.hpp"
#include "framework/run/time_loop.hpp"

namespace ispg {

JsonValue make_run_summary(Simulation& sim, const RunResult& result, double initial_volume,
                           const std::string& status, const std::string& message) {
  JsonValue s = JsonValue::object();
  const auto& c = sim.parameters().sublist("case");
  s["case"] = sim.case_name();
  s["description"] = c.get<std::string>("description");
  s["status"] = status;
  if (!message.empty()) s["message"] = message;
  s["stop_reason"] = result.stop_reason;
  s["version"] = version_string();
  s["git_commit"] = git_commit();
  s["particles"] = sim.global_particle_count();
  s["ranks"] = sim.comm().size();
  s["threads_per_rank"] = threads_per_rank();
  s["steps"] = sim.step();
  s["steps_this_run"] = result.steps;
  s["simulated_time"] = sim.time();
  s["wall_seconds"] = result.wall_seconds;
  const double particle_steps = double(sim.global_particle_count()) * double(std::max(1L, result.steps));
  s["seconds_per_particle_step"] = result.wall_seconds / particle_steps;

  JsonValue modules = JsonValue::array();
  for (const auto& slot : sim.modules()) {
    JsonValue m = JsonValue::object();
    m["name"] = slot.name;
    // Wall time differs between ranks; the slowest rank is what the run waited for.
    m["seconds"] = sim.comm().max(slot.seconds);
    modules.push_back(m);
  }
  s["modules"] = modules;

  JsonValue solvers = JsonValue::object();
  for (const auto& [name, t] : sim.solver_totals()) {
    JsonValue e = JsonValue::object();
    e["solves"] = t.solves;
    e["iterations"] = t.iterations;
    e["max_iterations"] = t.max_iterations;
    e["mean_iterations"] = t.solves > 0 ? double(t.iterations) / double(t.solves) : 0.0;
    e["max_relative_residual"] = t.max_relative_residual;
    e["not_converged"] = t.not_converged;
    e["seconds"] = t.seconds;
    solvers[name] = e;
  }
  s["solvers"] = solvers;

  const double volume = sim.total_volume();
  JsonValue vol = JsonValue::object();
  vol["initial"] = initial_volume;
  vol["final"] = volume;
  vol["relative_drift"] = initial_volume > 0 ? (volume - initial_volume) / initial_volume : 0.0;
  s["volume"] = vol;
  s["kinetic_energy"] = sim.kinetic_energy();

  JsonValue metrics = JsonValue::object();
  for (const auto& m : sim.refresh_metrics().all()) {
    JsonValue e = JsonValue::object();
    e["value"] = m.value;
    if (!m.unit.empty()) e["unit"] = m.unit;
    if (!m.description.empty()) e["description"] = m.description;
    if (m.reference) {
      e["reference"] = *m.reference;
      e["relative_error"] = *m.relative_error();
      if (!m.reference_source.empty()) e["reference_source"] = m.reference_source;
    }
    metrics[m.name] = e;
  }
  s["metrics"] = metrics;
  return s;
}

}  // namespace ispg
