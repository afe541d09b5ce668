#pragma once
// Direct nodal integration (Beissel & Belytschko 1996), the paper's scheme (Sec. 3.2):
// the integration points are the particles, the weights their volumes, and the shape data
// at a point the MLS table row of that particle:  int f dV ~ sum_K V_K f(x_K).
//
// What it does not do exactly (see tests/unit/test_quadrature.cpp):
// - it is a one-point rule per particle, so on a regular lattice it is the midpoint rule:
//   exact for fields linear over each particle's cell, not for quadratics (the integral
//   of x^2 over the unit cube comes out as 1/3 - h^2/12 for spacing h);
// - it does not satisfy the integration constraint sum_K V_K grad Psi_I(x_K) =
//   boundary integral of Psi_I n on irregular particle sets, so the linear patch test of
//   the Galerkin weak form is not passed exactly there (SCNI restores it); and it
//   under-integrates, leaving zero-energy modes, which the paper's momentum-consistent
//   smoothing (Sec. 3.4) is there to control.
#include "framework/quadrature/quadrature.hpp"

namespace ispg {

class DirectNodalIntegration final : public Quadrature {
 public:
  static constexpr const char* kName = "direct_nodal";
  std::string name() const override { return kName; }
  /// Borrows input.particle_shape into the rule (no copy): the table must outlive the rule.
  void build(const QuadratureInput& input, QuadratureRule& rule) const override;
};

}  // namespace ispg
