#pragma once
// Module "poiseuille_reference": compares the start-up of body-force-driven plane
// Poiseuille flow with its series solution. Two no-slip plates at s = s0 and s = s0 + L
// (s the coordinate along `wall_normal`), a constant body force F along the other axis of
// the gravity module's acceleration (the streamwise axis), fluid at rest at t = 0:
//
//   u(s, t) = F y (L - y) / (2 nu)
//             - sum_{n>=0} 4 F L^2 / (nu pi^3 k^3) sin(k pi y / L) exp(-k^2 pi^2 nu t / L^2),
//   k = 2n + 1, y = s - s0, nu = mu / rho,
//
// (the separation-of-variables solution of u_t = nu u_yy + F, u(0) = u(L) = 0, u(y, 0) = 0;
// validation.md Sec. 5). The other two velocity components are zero. Metrics, at the
// current time, over the owned particles, volume-weighted:
//   velocity_error_l2           ||u_hat - u|| / ||u||, u_hat the particle velocities (v-hat)
//   smoothed_velocity_error_l2  the same for the smoothed velocity v^h (Eq. 30)
//   cross_velocity_l2           ||(v, w)|| / ||u||: the velocity across the flow
//   bulk_velocity               the mean streamwise particle velocity, with the exact mean
//                               over the same particles as its reference
//   exact_centre_velocity       u(L/2, t), to read the history against
// At t = 0 the exact profile is zero; the errors are then taken relative to the steady
// profile's norm instead (the fluid is at rest, so they are 0 for a correct start).
#include <Teuchos_ParameterList.hpp>

#include <vector>

#include "framework/modules/module.hpp"

namespace ispg {

class PoiseuilleReference : public Module {
 public:
  static Teuchos::ParameterList valid_parameters();
  PoiseuilleReference(const Teuchos::ParameterList& params, Simulation& sim);

  std::vector<Stage> stages() const override { return {}; }
  void run(Stage, Simulation&) override {}
  void initialise(Simulation& sim) override;
  void add_metrics(const Simulation& sim, Metrics& metrics) const override;

  /// The series solution u(y, t) for 0 <= y <= L (y from the lower plate).
  double exact_velocity(double y, double t) const;
  /// The steady profile F y (L - y) / (2 nu).
  double steady_velocity(double y) const;

 private:
  /// Amplitudes 4 F L^2 / (nu pi^3 k^3) exp(-k^2 pi^2 nu t / L^2), k = 1, 3, 5, ..., up to
  /// the first one below 1e-16 of the steady centre velocity (none at t <= 0, where the
  /// series sums to the steady profile and u = 0 exactly).
  std::vector<double> mode_amplitudes(double t) const;
  /// u(y) from the amplitudes of one time.
  double velocity_from_modes(double y, const std::vector<double>& amplitudes) const;

  double lower_wall_;
  double gap_;
  int normal_axis_;
  int flow_axis_ = 0;
  double force_ = 0.0;
  double nu_ = 0.0;
};

}  // namespace ispg
