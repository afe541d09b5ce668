#pragma once
// The state of one run, as the physics modules see it: the particles, the material, the
// discretization (neighbours, shape functions, halo), the linear solvers, the clock and
// the metrics. The time loop (time_loop.hpp) drives it; modules read and write it in
// their stages.
#include <Teuchos_ParameterList.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/linalg/solve_report.hpp"
#include "framework/modules/metrics.hpp"
#include "framework/modules/module.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/particles/particle_set.hpp"

namespace ispg {

class Discretization;
struct CheckpointHeader;
class LinearSolver;

struct Material {
  double density = 1.0;
  double viscosity = 0.0;        ///< dynamic viscosity
  double surface_tension = 0.0;
  double kinematic_viscosity() const { return viscosity / density; }
};

/// What the solves of one named solver added up to over a run (for summary.json).
struct SolverTotals {
  long solves = 0;
  long iterations = 0;
  int max_iterations = 0;
  double max_relative_residual = 0.0;
  long not_converged = 0;
  double seconds = 0.0;
};

/// A module with its name and the wall time spent in it.
struct ModuleSlot {
  std::string name;
  std::unique_ptr<Module> module;
  double seconds = 0.0;
};

class Simulation {
 public:
  /// `case_params` must already be validated against case_valid_parameters(). Creates the
  /// particles of the scene, distributes them, and constructs the modules the case lists
  /// (in the order listed); nothing else is constructed. With a restart checkpoint the
  /// particles, the clock and the modules' state come from it instead of the scene.
  Simulation(const Teuchos::ParameterList& case_params, const Communicator& comm,
             const ModuleRegistry& registry, const std::string& restart_checkpoint = "");
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const Communicator& comm() const { return comm_; }
  const Teuchos::ParameterList& parameters() const { return params_; }
  const std::string& case_name() const { return case_name_; }
  const Material& material() const { return material_; }

  ParticleSet& particles() { return particles_; }
  const ParticleSet& particles() const { return particles_; }
  long long global_particle_count() const;

  Discretization& discretization() { return *discretization_; }
  const Discretization& discretization() const { return *discretization_; }

  /// The solver configured under solvers.<name>, created on first use and kept, so
  /// preconditioners can be reused between steps. Keys the case does not give take
  /// `module_defaults` (a module knows, e.g., that its matrix is not symmetric), then the
  /// solver layer's defaults.
  LinearSolver& solver(const std::string& name,
                       const Teuchos::ParameterList& module_defaults = Teuchos::ParameterList());
  /// What a restart from a checkpoint of the current state rebuilds, rebuilt here: every
  /// solver's preconditioner is dropped (MueLu keeps its first setup's aggregates) and the
  /// discretization rebuilt as after a restart (neighbour lists, cell sort). The time loop
  /// calls it after each step-count checkpoint, so a run restarted from that checkpoint
  /// repeats the uninterrupted run bit for bit (tests/mpi/test_restart.cpp).
  void rebuild_as_restarted();
  /// Modules report every solve here; the time loop logs it and sums iterations per step.
  void record_solve(const SolveReport& report);
  const std::vector<SolveReport>& solves_this_step() const { return solves_this_step_; }
  /// Totals per solver over this invocation, keyed by SolveReport::solver.
  const std::map<std::string, SolverTotals>& solver_totals() const { return solver_totals_; }

  // --- clock ----------------------------------------------------------------------
  double time() const { return time_; }
  /// The step the last run of the loop took (the next adaptive step grows from it).
  double previous_dt() const { return previous_dt_; }
  /// The step being taken (valid during the stages).
  double dt() const { return dt_; }
  long step() const { return step_; }

  std::vector<ModuleSlot>& modules() { return modules_; }
  const std::vector<ModuleSlot>& modules() const { return modules_; }
  /// Modules that move particles call this; the discretization is brought up to date
  /// (halo, neighbours, shape functions) before the next step.
  void particles_moved() { particles_moved_ = true; }

  /// The module of that name if the case lists it, else nullptr.
  Module* find_module(const std::string& name);

  /// Recomputes the metrics of every module (for history and summary).
  const Metrics& refresh_metrics();
  const Metrics& metrics() const { return metrics_; }

  /// The clock and the modules' state, for a checkpoint.
  CheckpointHeader checkpoint_header() const;

  /// Total kinetic energy 1/2 sum m |v|^2 and total volume of the owned particles (global).
  double kinetic_energy() const;
  double total_volume() const;

 private:
  friend class TimeLoop;

  void create_particles();
  void restore(const std::string& checkpoint);
  void create_modules(const ModuleRegistry& registry);

  Communicator comm_;
  Teuchos::ParameterList params_;
  std::string case_name_;
  Material material_;
  ParticleSet particles_;
  std::unique_ptr<Discretization> discretization_;
  std::vector<ModuleSlot> modules_;
  std::map<std::string, std::unique_ptr<LinearSolver>> solvers_;
  std::vector<SolveReport> solves_this_step_;
  std::map<std::string, SolverTotals> solver_totals_;
  Metrics metrics_;
  double time_ = 0.0;
  double dt_ = 0.0;
  double previous_dt_ = 0.0;
  long step_ = 0;
  bool particles_moved_ = false;
};

}  // namespace ispg
