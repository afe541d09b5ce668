#pragma once
// The end of the step: the velocity correction with the lumped mass (paper Sec. 3.4,
// Eq. 29) and the Lagrangian motion with the momentum-consistent update of the particle
// velocities (Sec. 3.5, Eq. 30-31).
//
//   M^lump_I (V_I - V*_I) / dt = -1/rho sum_K w_K Psi_I(x_K) grad phi^h(x_K)      (Eq. 29)
//   M^lump_I = sum_K w_K Psi_I(x_K)     (row sum of Eq. 17)
//
//   v^h_j   = sum_I Psi_I(x_j) V_I^{n+1},   x_j += dt v^h_j                      (Eq. 30)
//   v-hat_j = (1 - alpha) (v-hat_j + sum_I Psi_I(x_j) (V_I^{n+1} - V_I^n)) + alpha v^h_j   (Eq. 31)
//
// alpha (MCVISC) blends the two: 0 keeps the particle velocities and adds the increment
// only, 1 replaces them by the smoothed field (most dissipative). With V^n from M V^n = P
// (velocity_prediction.hpp) the total particle momentum after Eq. 31 equals the smoothed
// momentum sum_j w_j v^h_j for any alpha.
//
// Walls: a no-slip wall particle neither moves nor keeps a velocity; on a free-slip wall
// particle the velocity component into the wall is removed.
#include "framework/shape/shape_function_table.hpp"
#include "physics/incompressible/flow_fields.hpp"

namespace ispg {

class Simulation;
class WallsModule;

/// Eq. 29: corrects fields.velocity_coefficient (owned and ghosts) with grad phi. With
/// `remove_net` the correction forces sum to zero (remove_net_force, no walls).
void correct_velocity(Simulation& sim, const FlowFields& fields, const ShapeFunctionTable& shape,
                      const WallsModule* walls, bool remove_net);

/// Eq. 30-31: sets smoothed_velocity, updates velocity (v-hat) and moves the owned particles,
/// then keeps them out of the walls. Returns the largest |v^h| (global).
double move_particles(Simulation& sim, const FlowFields& fields, const ShapeFunctionTable& shape, double alpha,
                      bool have_projection, const WallsModule* walls);

}  // namespace ispg
