#pragma once
// The end of the step: the velocity correction with the lumped mass (paper Sec. 3.4,
// Eq. 29) and the Lagrangian motion with the momentum-consistent update of the particle
// velocities (Sec. 3.5, Eq. 30-31).
//
//   M^lump_I (V_I - V*_I) / dt = -1/rho sum_K w_K Psi_I(x_K) grad phi^h(x_K)      (Eq. 29)
//   M^lump_I = sum_K w_K Psi_I(x_K)     (row sum of Eq. 17)
//
//   u_j     = sum_I Psi_I(x_j) V_I^{n+1}
//   v^s_j   = S[u]_j,   x_j += dt v^s_j                                            (Eq. 30)
//   v-hat_j = (1 - alpha) (v-hat_j + S[u - u^n]_j) + alpha v^s_j                  (Eq. 31)
//
// The paper's psi_I of Eq. 30-31 is a smoothing function distinct from the Psi_I of the
// Galerkin system. With direct nodal integration M is square, so M V^n = P makes
// u^n = v-hat^n exactly: with psi = Psi, Eq. 31 would return u for every alpha and no
// smoothing would take place (measured: alpha had no effect on the Taylor-Green errors).
// Here psi is the MLS interpolation followed by a momentum-conserving kernel smoothing S
// (the module's velocity_smoothing; 0 = none): S[u]_j = u_j + eps sum_I w_I W_jI (u_I - u_j)
// with symmetric pair weights, so sum_j w_j S[u]_j = sum_j w_j u_j and constants are kept.
// alpha (MCVISC) then blends: 0 keeps the particle velocities and adds the smoothed
// increment (least dissipation), 1 replaces them by the smoothed field. The total
// particle momentum after Eq. 31 equals sum_j w_j u_j for any alpha and smoothing.
//
// Walls: a no-slip wall particle neither moves nor keeps a velocity; on a free-slip wall
// particle the velocity component into the wall is removed.
#include <functional>
#include <vector>

#include "framework/shape/shape_function_table.hpp"
#include "physics/incompressible/flow_fields.hpp"

namespace ispg {

class Simulation;
class WallsModule;

/// Eq. 29: corrects fields.velocity_coefficient (owned and ghosts) with grad phi. The
/// correction forces' net part along `net_force_directions` is removed (remove_net_force).
/// `phi_gradient` (optional, per owned particle): grad phi at the particles when phi is
/// not represented by `shape` alone (the ghost nodes of surface_ghost_nodes.hpp).
void correct_velocity(Simulation& sim, const FlowFields& fields, const ShapeFunctionTable& shape,
                      const WallsModule* walls, const Mat3& net_force_directions,
                      const std::vector<Vec3>* phi_gradient = nullptr);

/// The particle shift of move_particles (particle_shift below).
struct ParticleShiftSettings {
  double strength = 0.0;       ///< A; 0 = no shift
  bool wall_images = false;    ///< C near a wall includes the mirror images of the neighbours
  bool correct_fields = false; ///< the shifted particle takes the fields of its new point
  /// R of the close-pair term: each neighbour's kernel gradient is weighted by
  /// 1 + R (W(r) / W(h))^4 (the form of Sun et al. 2017, delta+-SPH), so that a pair closer
  /// than the spacing is pushed apart harder than the kernel's gradient alone does (it
  /// vanishes as r -> 0); 0 = off.
  double pair_repulsion = 0.0;
  /// A wall particle keeps the part of its shift away from the walls too (only the part
  /// into them is removed), so that a crowded wall layer can shed particles into the fluid;
  /// false: only the part along the walls.
  bool leave_walls = false;
  /// A particle under the free surface (not on it, with free-surface neighbours) keeps only
  /// the part of its shift across the mean normal of those neighbours. Why: grad C is
  /// one-sided within a support of the surface and points into the liquid, so the full
  /// shift pushes the layers under the surface outwards, while the surface particles
  /// themselves only move along it; the layers pack against the surface (Lind et al. 2012
  /// shift tangentially in the whole free-surface region, not only on its particles).
  bool tangential_near_surface = false;
  /// Applied to the shifts before the particles move (the module's shift_projection: the
  /// shift made divergence-free); empty = none.
  std::function<void(std::vector<Vec3>& shift)> projection;
};

/// Eq. 30-31: sets smoothed_velocity, updates velocity (v-hat) and moves the owned particles,
/// then keeps them out of the walls. Returns the largest |v^h| (global).
/// shift.strength > 0: each particle is also shifted by -A h |v| dt grad C (particle_shift).
/// shift.correct_fields: a shifted particle takes the fields at the point it is shifted to,
/// to first order: v += (grad v) delta, p += grad p . delta (velocity, smoothed velocity and
/// pressure; the shift is then a re-sampling of the flow, not a transport of momentum).
/// smoothing_linear_exact: the smoothing S of the class comment acts on u minus its local
/// linear part, S[u]_j = u_j + eps sum_I w_I W_jI (u_I - u_j - (G_I + G_j)(x_I - x_j) / 2),
/// G the MLS gradient of the field: a linear field (the l = 2 mode of a drop, a shear) is
/// left exactly as it is, the pair terms stay antisymmetric, so momentum is kept as before.
/// The plain form damps a linear field where the support is one-sided (the free surface).
/// The linear-exact form needs fields.add_gradient_rows to have been called.
/// adjust_move (optional): called with each owned particle's move, dt v + shift, before the
/// particles take it (the module's volume_constraint).
double move_particles(Simulation& sim, const FlowFields& fields, const ShapeFunctionTable& shape, double alpha,
                      double smoothing, bool have_projection, const WallsModule* walls,
                      const ParticleShiftSettings& shift = {}, bool smoothing_linear_exact = false,
                      const std::function<void(std::vector<Vec3>& move)>& adjust_move = {});

/// The fields of the owned particles about to be shifted by `shift`, taken at the points
/// they are shifted to, to first order: v-hat and the smoothed velocity += (grad v^h) delta
/// with v^h from the coefficients V, the pressure += grad p^h . delta (p^h from the pressure
/// coefficients; ghosts current). Wall particles get the wall condition again.
void take_fields_at_shift(ParticleSet& particles, const ShapeFunctionTable& shape, const std::vector<Vec3>& V,
                          const std::vector<Vec3>& shift, const WallsModule* walls);

/// Fickian particle shift towards a uniform spacing, delta r = -A h |v| dt grad C with the
/// concentration C = sum_J V_J W(x - x_J) (the idea of Lind
/// et al. 2012, J. Comput. Phys. 231: 1499-1523; our own implementation): free-surface
/// particles keep only the part tangent to the surface, wall particles the part along the
/// walls, and a shift is at most 0.1 h. With `wall_images`, C near a wall includes the
/// mirror images of the neighbours across it. Returns one shift per owned particle,
/// computed at the current positions. (Tried and not kept: the particles with a surface
/// particle among their neighbours made tangent too, with that neighbour's normal, which
/// stops the layer under the surface from being pushed into it. On tutorial 01, 11 per
/// edge, the surface then enclosed 4.0% more than the particles' volume instead of 7.7% at
/// 60 degrees, but the shapes' angles went to 61.9 and 118.2 degrees at 60 and 120 (h +4.10%,
/// w +0.17%; h +0.07%, w +2.22%), and with density_relaxation 0.05 the 120-degree run
/// burst; figures by the smoothing-corrected cap measure of cap_shape_measure.hpp.)
std::vector<Vec3> particle_shift(const Simulation& sim, const FlowFields& fields, const WallsModule* walls,
                                 const ParticleShiftSettings& shift, const std::vector<Vec3>& velocity);

/// The last bounds of particle_shift on owned particle j's shift d: a wall particle keeps its
/// part along the walls (or, with settings.leave_walls, all but its part into them), and a
/// shift is at most 0.1 h. The shift projection applies them again to the projected shift.
Vec3 bound_shift(const ParticleSet& particles, const WallsModule* walls, const ParticleShiftSettings& settings,
                 int j, Vec3 d);

}  // namespace ispg
