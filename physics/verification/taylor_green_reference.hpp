#pragma once
// Module "taylor_green_reference": the decaying 2D Taylor-Green vortex in a box periodic
// in x and y (validation.md, Sec. 5). With k = 2 pi / L (L the period in x and y, which
// must be equal), b = -2 nu k^2 and x, y measured from the periodic box's lower corner:
//   u = -U e^{bt} cos kx sin ky,   v = U e^{bt} sin kx cos ky,   w = 0,
//   p = -(rho U^2 / 4) e^{2bt} (cos 2kx + cos 2ky).
// It is an exact solution of the incompressible Navier-Stokes equations (the advection
// is balanced by the pressure gradient), so in the Lagrangian frame the particles carry
// it while it decays.
//
// At step 0 the module sets the particle velocities (v-hat, field `velocity`) and the
// pressure coefficients (field `pressure`) to the exact field at t = 0; the incompressible
// module reads both in its first step. Metrics, at the current time and the particles'
// current positions:
//   velocity_error_l2      relative L2 error of v-hat (volume-weighted)
//   pressure_error_l2      relative L2 error of the pressure after removing the
//                          volume-weighted mean of (p - p_exact): in a periodic box the
//                          pressure is defined up to a constant (the solver pins one
//                          particle's phi)
//   kinetic_energy_ratio   kinetic energy of the particles over the exact one (numerical
//                          dissipation shows as a ratio below 1)
//   pressure_error_l2_at_solve   the same pressure error, but against the exact pressure
//                          at the positions where the pressure step computed it (before
//                          the step's motion, Eq. 27 then Eq. 30), at the step's end time.
//                          The difference from pressure_error_l2 is the O(dt) lag of
//                          carrying Eulerian pressure values on moving particles.
#include <Teuchos_ParameterList.hpp>

#include "framework/core/types.hpp"
#include "framework/modules/module.hpp"

namespace ispg {

class TaylorGreenReference : public Module {
 public:
  static Teuchos::ParameterList valid_parameters();
  TaylorGreenReference(const Teuchos::ParameterList& params, Simulation& sim);

  /// Correct: after the pressure step, before the particles move (list the module after
  /// `incompressible`).
  std::vector<Stage> stages() const override { return {Stage::Correct}; }
  void run(Stage stage, Simulation& sim) override;
  void initialise(Simulation& sim) override;
  void add_metrics(const Simulation& sim, Metrics& metrics) const override;
  void save_state(ModuleState& state) const override { state["pressure_error_at_solve"] = pressure_error_at_solve_; }
  void load_state(const ModuleState& state) override { pressure_error_at_solve_ = state.at("pressure_error_at_solve"); }

  /// The exact velocity and pressure at x and time t (valid after initialise()).
  Vec3 exact_velocity(const Vec3& x, double t) const;
  double exact_pressure(const Vec3& x, double t) const;

 private:
  double amplitude_;          ///< U
  bool set_initial_state_;
  double density_ = 1.0;      ///< rho
  double wavenumber_ = 0.0;   ///< k = 2 pi / L
  double decay_rate_ = 0.0;   ///< b = -2 nu k^2
  Vec3 origin_ = Vec3::Zero();
  double pressure_error_at_solve_ = 0.0;  ///< of the last step
  double pressure_error_l2(const Simulation& sim, double t) const;
};

}  // namespace ispg
