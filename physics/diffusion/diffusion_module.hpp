#pragma once
// Module "diffusion": transient heat conduction dT/dt = kappa lap T on the particle cloud,
// backward Euler in time, MLS collocation in space:
//   sum_J [Psi_J(x_I) - dt kappa lap Psi_J(x_I)] T_J^{n+1} = sum_J Psi_J(x_I) T_J^n.
// With particles at rest the matrix keeps its graph and values while dt does, so the
// solver's preconditioner is reused from step to step.
//
// The initial field is the periodic mode T = A sin(k x) sin(k y) sin(k z), k = 2 pi m / L
// (L the period of the x axis), whose exact decay exp(-3 kappa k^2 t) is the reference of
// the metric diffusion_amplitude. It is a small time-dependent case for the framework's
// own checks (restart reproduces the uninterrupted run; periodic halo; solver reuse).
#include <Teuchos_ParameterList.hpp>

#include "framework/linalg/distributed_matrix.hpp"
#include "framework/modules/module.hpp"
#include "framework/particles/particle_set.hpp"
#include "framework/shape/basis.hpp"

namespace ispg {

class DiffusionModule : public Module {
 public:
  static Teuchos::ParameterList valid_parameters();
  DiffusionModule(const Teuchos::ParameterList& params, Simulation& sim);
  ~DiffusionModule() override;

  std::vector<Stage> stages() const override { return {Stage::Predict}; }
  void initialise(Simulation& sim) override;
  void run(Stage stage, Simulation& sim) override;
  bool at_steady_state(const Simulation& sim) const override;
  void add_metrics(const Simulation& sim, Metrics& metrics) const override;

 private:
  double exact_amplitude(double t) const;
  double measured_amplitude(const Simulation& sim) const;

  double diffusivity_;
  double amplitude_;
  double mode_;
  Basis basis_;
  std::string solver_name_;
  double steady_rate_;
  double k_ = 0.0;
  ScalarFieldId temperature_;
  std::unique_ptr<DistributedMatrix> matrix_;
  long pattern_version_ = -1;
  double matrix_dt_ = -1.0;
  double last_rate_ = 1e300;
};

}  // namespace ispg
