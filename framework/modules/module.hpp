#pragma once
// The physics-module interface. A module declares its parameters (a static
// valid_parameters() registered in physics/registry.cpp), adds the particle fields it
// needs when it is created, and hooks into named stages of the time step. Modules a case
// does not list are neither constructed nor run.
#include <Teuchos_ParameterList.hpp>

#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/modules/metrics.hpp"
#include "framework/modules/stage.hpp"

namespace ispg {

class Simulation;

/// Scalars a module needs to continue after a restart (checkpoint header entries).
using ModuleState = std::map<std::string, double>;

class Module {
 public:
  virtual ~Module() = default;

  /// The stages in which run() is called.
  virtual std::vector<Stage> stages() const = 0;
  virtual void run(Stage stage, Simulation& sim) = 0;

  /// Called once after all modules are created and the particles are distributed,
  /// before the first step (also after a restart).
  virtual void initialise(Simulation& /*sim*/) {}
  /// The largest stable step for what this module treats explicitly (CFL, capillary,
  /// viscous limits); infinity if none.
  virtual double max_time_step(const Simulation& /*sim*/) const {
    return std::numeric_limits<double>::infinity();
  }
  /// The fastest motion this module's physics drives at the particle scale (surface
  /// tension: the phase speed of the shortest capillary wave the particles resolve); 0 if
  /// it states none. A particle much faster than the largest such speed is not physics:
  /// the time loop stops the run (stability.max_speed_ratio).
  virtual double particle_speed_scale(const Simulation& /*sim*/) const { return 0.0; }
  /// True when this module considers its part of the problem at rest / converged. The
  /// run stops early when time.stop_at_steady_state is set and every module says so.
  virtual bool at_steady_state(const Simulation& /*sim*/) const { return true; }
  /// Adds the module's metrics (written to history.csv and summary.json).
  virtual void add_metrics(const Simulation& /*sim*/, Metrics& /*metrics*/) const {}
  /// Scalars that must survive a checkpoint/restart.
  virtual void save_state(ModuleState& /*state*/) const {}
  virtual void load_state(const ModuleState& /*state*/) {}
};

/// One entry of the module registry.
struct ModuleFactory {
  std::string name;     ///< key under `modules:` in a case file
  std::string summary;  ///< one sentence for `ispg --help`
  Teuchos::ParameterList (*valid_parameters)();
  std::unique_ptr<Module> (*create)(const Teuchos::ParameterList& params, Simulation& sim);
};

/// The modules a program can construct, in registration order. The `ispg` program uses
/// the physics library's list (physics/registry.hpp); tests may add modules of their own.
using ModuleRegistry = std::vector<ModuleFactory>;
/// The registry entry of that name, or nullptr.
const ModuleFactory* find_module(const ModuleRegistry& registry, const std::string& name);

/// Helper for registry lines: creates a module of type M from its parameters.
template <class M>
std::unique_ptr<Module> create_module(const Teuchos::ParameterList& params, Simulation& sim) {
  return std::make_unique<M>(params, sim);
}

}  // namespace ispg
