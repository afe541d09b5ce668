#pragma once
// The pressure step of the second-order rotational incremental pressure-correction scheme
// (paper Sec. 3.3, Eq. 24-27), by collocation at the particles. One row per particle, by
// kind:
//   interior:      (dt / rho) lap phi^h(x_I) = div v*^h(x_I)                      (Eq. 24)
//   free surface:  phi^h(x_I) = p_fs(x_I) - p^h(x_I) + mu div v*^h(x_I)           (Eq. 25)
//   wall:          n_w(x_I) . grad phi^h(x_I) = (rho / dt) n_w . v*^h(x_I)          (Eq. 26)
// The divergence that must vanish is that of the configuration the particles move to,
// x + dt v: with F = I + dt L (L = grad v), div_{n+1} v = tr(L F^-1) = tr L - dt tr(L L)
// + O(dt^2). The paper's Eq. 24 takes it in the current configuration; without the second
// term the pressure that holds a vortex together (lap p = -rho tr(L L)) is cancelled at
// every step and comes back one step late (measured on the Taylor-Green vortex: the first
// step removed 81-95% of the exact pressure, and the runs blew up). With the module's
// moving_configuration_divergence (default on) the interior rows use
//   (dt / rho) lap phi^h = div v*^h - dt tr(L* L*),   L* = grad v*^h.
//
// The wall rows' form is pluggable (the module's wall_rows). The paper's Eq. 26 takes
// n_w . grad phi^h at x_I from the gradients of the shape functions. Their coefficient of
// phi_I itself is small (a particle's own shape function is near its peak at x_I), so the
// wall rows of a wall layer are nearly dependent on each other: measured on the dam break
// (10 across a, seed 8), the pressure matrix's smallest singular value fell from 1.3e-2 to
// 9.6e-5 in one step (condition 1.5e3 to 1.6e5), its near-null vector a checkerboard on the
// left-wall particles, and with a calm right-hand side (|b| <= 0.45) the solve put
// p = -9 to +8 into the column's corner, which burst two steps later. The difference form
// (wall_rows: neumann_difference, the default) takes the normal derivative over a
// distance delta = wall_row_offset h_I into the fluid instead:
//   (phi^h(x_I + delta h_I n_w) - phi^h(x_I)) / delta = h_I (rho / dt) n_w . v*^h(x_I)
// exact for linear phi, like the gradient form (both are first order for curved phi), and
// the row's own coefficient is N_I(x_I) - N_I(x_I + delta h n_w), of order one. Measured
// on the dam break at 10 across a, jittered seeds 1-8: all eight reached T = 3.1, against
// 3 of 8 with the gradient form (benchmarks/dam_break_stability.py); the hydrostatic column
// and the channel flow are unchanged (exact, and 0.195% at 20 gaps).
//
// The gradient form can instead keep its rows and add a term that vanishes for every
// linear phi (wall_row_stabilization c > 0, off by default):
//   h_I n_w . grad phi^h(x_I) + c (phi^h(x_I) - phi_I) = h_I (rho / dt) n_w . v*^h(x_I)
// phi^h(x_I) - phi_I is the field's departure from its coefficient at the coefficient's
// own particle: zero where phi is linear (the MLS reproduces it; quadratic too with the
// quadratic_hessian table, which the rows use then), small for a smooth phi (so the row
// keeps the gradient form's order), and of the order of phi itself for a checkerboard,
// which the field smooths out. It acts on the near-null vector above, like an hourglass
// control, and adds -c (1 - N_I(x_I)) to the row's own coefficient: the sign of the
// difference form's own coefficient (N_I(x_I + delta h n_w) - N_I(x_I)) / delta, which the
// opposite sign fights (tutorial 01 at 60 degrees, 11 per edge, with +1: burst at step 110).
// Measured on tutorial 01 (benchmarks/results/wall-row-stabilization-9479549.txt): at 21
// per edge the 60-degree cap's first layer, noisy (pressure spread 4 times the layers
// above') and bursting at step 914, was as quiet as the layers above within 35 steps of a
// restart with c = 1 (0.3 did not do it); at 11 per edge c = 1 stood the 90-degree cap up
// (h +1.67%), 0.3 kept the caps within 1%. Off by default for that.
//
// Eq. 26 has a zero right-hand side because the paper's v* already satisfies the wall
// condition; here v* keeps its normal component (velocity_prediction.hpp says why), and
// the right-hand side is what v^{n+1} . n_w = 0 and Eq. 7 give (the two agree when
// n_w . v* = 0; the wall is at rest).
// Then the new pressure at the particles
//   p^{n+1}(x_I) = phi^h(x_I) + p^h(x_I) - mu div v*^h(x_I)                        (Eq. 27)
// whose values become the coefficients p_I of the next step, as the paper prescribes.
//
// The Laplacian is pluggable (the module's `laplacian` key): second derivatives of the
// discretization's own shape functions (the paper's, with the linear basis), or of a
// quadratic-basis MLS table, which reproduces quadratic fields (consistent). Either way
// it acts on the nodal coefficients phi_J.
//
// Every row uses the Laplacian's table (values and gradients too), so phi has one
// representation within the solve, and Eq. 27 interpolates with it; the velocity
// divergence comes from the shape table that represents the velocity.
//
// A target divergence d_I may be given for the interior rows (the density relaxation of
// relative_density.hpp): their source becomes div v*^h - dt tr(L* L*) - d_I, so that
// div v^{n+1} = d_I there.
//
// Rows are scaled to O(1) diagonals (interior by h^2, wall by h), which changes nothing
// in the solution and helps the incomplete factorisation. A problem with no Dirichlet row
// (a periodic box, a closed full container) fixes phi at the particle of smallest global
// id to 0, which removes the constant null space; the pressure is then defined up to a
// constant, as it physically is.
//
// With `mirrored` rows (mirrored_wall_rows.hpp) a wall particle that has one gets the
// interior row of Eq. 24 on its mirror-completed support instead of Eq. 26.
//
// Free-surface particles that are also wall particles (at a contact line) get the
// Dirichlet row: the gas is on their free side.
//
// With ghost nodes (surface_ghost_nodes.hpp, set_ghost_nodes) phi is represented on the
// particles and the ghosts, and the rows of interior and Dirichlet kind take their
// coefficients from the completed Laplacian table; the free-surface particles the ghosts
// complete are not Dirichlet rows (the caller leaves them out of `dirichlet`) but interior
// ones. The ghosts' coefficients are Eq. 25 moved to the ghost x_G = x_J + delta h n:
//   phi_G = p_fs(x_J) - p*^h(x_G) + mu div v*^h(x_J),  p*^h(x_G) = p*^h(x_J) + delta h n . grad p*^h(x_J)
// with p* in the representation the prediction used (the particles' coefficients), so that
// the pressure gradients of the prediction and the correction add up to that of a field
// which is p_fs at the ghosts. Their terms move to the right-hand side; the wall rows keep
// the particles' table (a ghost is at a free-surface particle away from the walls).
#include <memory>
#include <string>
#include <utility>

#include "framework/linalg/distributed_matrix.hpp"
#include "framework/shape/shape_function_table.hpp"
#include "physics/incompressible/flow_fields.hpp"

namespace ispg {

class MirroredWallRows;
class ParticleSet;
class SurfaceGhostNodes;
class Simulation;
class WallsModule;

/// What the pressure step reports for the module's metrics.
struct PressureStepReport {
  long long dirichlet_rows = 0;
  long long wall_rows = 0;           ///< Neumann rows (Eq. 26)
  long long mirrored_wall_rows = 0;  ///< wall particles with the interior row on mirror images
  long long interior_rows = 0;
  long long ghost_nodes = 0;  ///< ghost pressure nodes (surface_ghost_nodes.hpp)
  bool pinned = false;  ///< no Dirichlet row: one particle's phi fixed to 0
};

class PressurePoisson {
 public:
  /// wall_row_offset > 0: the wall rows take the difference form of Eq. 26 (header) over
  /// that many spacings; 0: the gradient form.
  /// rotational_factor: c of the rotational terms -c mu div v* of Eq. 25 and 27 (0 = none).
  /// wall_row_stabilization: c of the gradient form's term c (phi^h(x_I) - phi_I) (header);
  /// 0 = none.
  PressurePoisson(std::string solver_name, bool moving_configuration, double rotational_factor, bool incremental,
                  double wall_row_offset = 0.0, double wall_row_stabilization = 0.0)
      : solver_name_(std::move(solver_name)),
        moving_configuration_(moving_configuration),
        rotational_factor_(rotational_factor),
        incremental_(incremental),
        wall_row_offset_(wall_row_offset),
        wall_row_stabilization_(wall_row_stabilization) {}
  ~PressurePoisson();

  /// The ghost nodes of this step (valid until the next run), or null; `scratch`: a scalar
  /// field for their coefficients' halo exchange.
  void set_ghost_nodes(const SurfaceGhostNodes* ghosts, ScalarFieldId scratch) {
    ghosts_ = ghosts;
    ghost_scratch_ = scratch;
  }
  /// The last run's ghost coefficients phi_G (per ghost of the ghost nodes it used).
  const std::vector<double>& ghost_phi() const { return ghost_phi_; }

  /// Solves for phi (field fields.phi, owned and ghosts) with v* = fields.velocity_coefficient
  /// and updates the pressure coefficients (Eq. 27). `dirichlet[p]` marks the owned
  /// particles with a Dirichlet row; wall rows are the other particles with kWallContact.
  /// `target_divergence` (empty, or one entry per owned particle) is the d_I of the header.
  /// `mirrored` (optional) holds the mirror-image rows of wall particles, built on `laplacian`.
  PressureStepReport run(Simulation& sim, const FlowFields& fields, const ShapeFunctionTable& shape,
                         const ShapeFunctionTable& laplacian, const std::vector<char>& dirichlet,
                         const WallsModule* walls, const std::vector<double>& target_divergence = {},
                         const MirroredWallRows* mirrored = nullptr);

  /// Solves the last run's system (same matrix, same rows) for psi with the source
  /// `divergence` (per owned particle) in the continuity rows and zero in the others: psi = 0
  /// at the free surface, n . grad psi = 0 at the walls, h^2 lap psi = h^2 divergence inside.
  /// psi (owned) is the initial guess in, the solution out. Returns false, leaving psi as it
  /// is, when there was no run or the last one had no Dirichlet row (phi pinned at a particle).
  bool solve_projection(Simulation& sim, const std::vector<double>& divergence, std::vector<double>& psi);

  /// As solve_projection, with the free surface closed: its rows become no-flux rows
  /// -n . grad psi = 0 (n the outward normals, per owned particle; the walls' difference
  /// form when the walls use it), so that the projected field moves no volume through the
  /// free surface either. The continuity sources lose their volume-weighted mean (the
  /// closed problem's compatibility) and psi is fixed at one continuity particle.
  bool solve_projection_closed_surface(Simulation& sim, const ShapeFunctionTable& laplacian,
                                       const std::vector<Vec3>& surface_normal, const std::vector<double>& divergence,
                                       std::vector<double>& psi);

 private:
  /// Coefficient k of row p of the last run's matrix (row_kind_, inward_, mirrored_).
  double row_coefficient(const ParticleSet& particles, const ShapeFunctionTable& laplacian, int p, int k) const;

  /// Owned particle p had an interior or mirrored (continuity) row in the last run.
  bool continuity_row(int p) const;

  std::vector<char> row_kind_;        ///< per owned particle of the last run: its RowKind
  ShapeFunctionTable inward_;         ///< the wall rows' difference-form points (Eq. 26)
  std::vector<int> inward_row_;       ///< per owned particle: its row of inward_, or -1
  /// Row p's entries on the ghosts (after its entries on the particles) in the completed
  /// table: the first entry and the end, or an empty range without ghosts.
  std::pair<int, int> ghost_entries(const ShapeFunctionTable& laplacian, int p) const;

  const SurfaceGhostNodes* ghosts_ = nullptr;
  ScalarFieldId ghost_scratch_;
  std::vector<double> ghost_phi_;
  const std::vector<Vec3>* wall_normal_ = nullptr;
  const MirroredWallRows* mirrored_ = nullptr;
  std::unique_ptr<DistributedMatrix> closed_matrix_;  ///< solve_projection_closed_surface's
  long closed_pattern_version_ = -1;
  bool last_pinned_ = true;
  std::string solver_name_;
  bool moving_configuration_;
  double rotational_factor_;  ///< c of the -c mu div v* terms of Eq. 25 and 27
  bool incremental_;
  double wall_row_offset_;  ///< delta of the difference form of Eq. 26, in spacings; 0: the gradient form
  double wall_row_stabilization_;  ///< c of the gradient form's term c (phi^h(x_I) - phi_I); 0: none
  std::unique_ptr<DistributedMatrix> matrix_;
  long pattern_version_ = -1;
};

}  // namespace ispg
