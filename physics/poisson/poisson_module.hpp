#pragma once
// Module "poisson": solves lap u = f on the particle cloud by MLS collocation, for a
// manufactured solution, and reports the error against the exact u. It exercises the
// whole discretization path (distribution, halo, neighbours, shape functions with second
// derivatives, distributed assembly, the solver factory) and is the verification case of
// the Laplacian that the pressure equation (Eq. 24-26) uses.
//
// Rows (collocation at the particles, as Eq. 24-25 do for phi):
//   interior particle I:  sum_J lap Psi_J(x_I) u_J = f(x_I)
//   boundary particle I:  sum_J Psi_J(x_I) u_J = u_exact(x_I)      (Dirichlet)
// A boundary particle is one within boundary_layer spacings of the cloud's bounding box.
#include <Teuchos_ParameterList.hpp>

#include "framework/modules/module.hpp"
#include "framework/particles/particle_set.hpp"
#include "framework/shape/basis.hpp"

namespace ispg {

class PoissonModule : public Module {
 public:
  static Teuchos::ParameterList valid_parameters();
  PoissonModule(const Teuchos::ParameterList& params, Simulation& sim);

  std::vector<Stage> stages() const override { return {Stage::BeginStep}; }
  void run(Stage stage, Simulation& sim) override;
  bool at_steady_state(const Simulation&) const override { return solved_; }
  void add_metrics(const Simulation& sim, Metrics& metrics) const override;

 private:
  void solve(Simulation& sim);

  std::string solution_kind_;
  double wavenumber_;
  Basis basis_;
  double boundary_layer_;
  std::string solver_name_;
  ScalarFieldId u_, exact_, error_;
  bool solved_ = false;
  double l2_error_ = 0.0, max_error_ = 0.0;
  int iterations_ = 0;
  double residual_ = 0.0;
  long long boundary_count_ = 0;
};

}  // namespace ispg
