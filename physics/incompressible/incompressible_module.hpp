#pragma once
// Module "incompressible": incompressible viscous free-surface flow by the paper's
// "second-order" generalized rotational incremental pressure-correction scheme (Sec. 2.2;
// q = r = 1, so the velocity step is backward Euler and the scheme is first order in time:
// measured on start-up Poiseuille flow, the error halves with dt) on the MLS particle
// discretization (Sec. 3.2-3.5). One step, by stage:
//
//   BeginStep  wall particles (module walls, if listed), free-surface particles
//              (free_surface_detection.hpp), body forces and p_fs reset
//   Predict    velocity prediction, Eq. 15-21 (velocity_prediction.hpp)
//   Project    phi from Eq. 24-26 and the pressure update Eq. 27 (pressure_poisson.hpp)
//   Correct    velocity correction, Eq. 29 (velocity_update.hpp)
//   Move       motion with the smoothed velocity, Eq. 30, and the momentum-consistent
//              update of the particle velocities, Eq. 31
//
// Other modules plug in through shared fields: gravity adds to body_acceleration in
// Forces; surface tension adds the curvature pressure to surface_pressure in Boundary.
//
// Step-size limit (max_time_step): the advective CFL  min h / max |v^h|. Viscosity is
// implicit and the pressure is solved for, so neither limits the step.
#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>

#include "framework/modules/module.hpp"
#include "framework/shape/basis.hpp"
#include "physics/incompressible/flow_fields.hpp"
#include "physics/incompressible/free_surface_detection.hpp"
#include "physics/incompressible/laplacian_table.hpp"
#include "physics/incompressible/mirrored_wall_rows.hpp"
#include "physics/incompressible/pressure_poisson.hpp"
#include "physics/incompressible/surface_ghost_nodes.hpp"
#include "physics/incompressible/volume_constraint.hpp"
#include "physics/incompressible/voronoi_volume_correction.hpp"
#include "physics/incompressible/velocity_prediction.hpp"
#include "physics/incompressible/velocity_update.hpp"

namespace ispg {

class WallsModule;

/// Which second derivatives form the Laplacian of Eq. 19 and 24.
enum class LaplacianForm {
  shape_hessian,      ///< of the discretization's shape functions (the paper, linear basis)
  quadratic_hessian,  ///< of a quadratic-basis MLS table (reproduces quadratic fields)
};

class IncompressibleModule : public Module {
 public:
  static Teuchos::ParameterList valid_parameters();
  IncompressibleModule(const Teuchos::ParameterList& params, Simulation& sim);
  ~IncompressibleModule() override;

  std::vector<Stage> stages() const override {
    return {Stage::BeginStep, Stage::Predict, Stage::Project, Stage::Correct, Stage::Move};
  }
  void initialise(Simulation& sim) override;
  void run(Stage stage, Simulation& sim) override;
  double max_time_step(const Simulation& sim) const override;
  bool at_steady_state(const Simulation& sim) const override;
  void add_metrics(const Simulation& sim, Metrics& metrics) const override;
  /// With conserve_angular_momentum, the angular momentum the run started with.
  void save_state(ModuleState& state) const override;
  void load_state(const ModuleState& state) override;

  const FlowFields& fields() const { return fields_; }
  LaplacianForm laplacian_form() const { return laplacian_; }

 private:
  void classify(Simulation& sim);
  /// Adds 2 mu n.grad(v).n to p_fs at the free-surface particles (surface_viscous_stress).
  void add_surface_viscous_stress(Simulation& sim);
  /// The interior rows' target divergence beta (rho - 1 - s) / dt (density_relaxation; empty
  /// when beta = 0; s the volume set-point); sets interior_density_ either way.
  std::vector<double> target_divergence(Simulation& sim);
  /// Appends the points' mirror images across the walls (WallsModule::append_mirror_images;
  /// nothing without walls), for the cells the metric, the density measure and the volume
  /// correction read.
  void append_wall_images(std::vector<Vec3>& points, double reach, double closest) const;
  /// A particle nearer than `closest` (kMirrorClosest spacings, mirror_closest) to a wall, a
  /// node on it, has no mirror image, and its cell is not measured (its own volume counts, as
  /// for an unbounded cell): the image would coincide with it. Cell-centred lattices start
  /// half a spacing out.
  static constexpr double kMirrorClosest = 0.25;
  bool on_wall(const ParticleSet& ps, int p, double closest) const;
  /// kMirrorClosest times the smallest spacing (collective).
  double mirror_closest(const Simulation& sim) const;

  LaplacianForm laplacian_;
  double alpha_;
  double smoothing_;
  bool smoothing_linear_exact_;  ///< velocity_smoothing_form: linear_exact
  ParticleShiftSettings shift_;
  /// shift_projection: removes the shift's divergence (project_shift); the potential's field.
  void project_shift(Simulation& sim, std::vector<Vec3>& shift);
  ScalarFieldId shift_potential_;
  double ambient_pressure_;
  bool surface_viscous_stress_;
  double steady_speed_;
  double density_relaxation_;  ///< beta (target_divergence)
  double setpoint_gain_;       ///< volume_setpoint_gain (target_divergence)
  double density_setpoint_ = 0;  ///< s: the interior rows aim at rho = 1 + s (checkpointed)
  double particle_volume_ = 0;   ///< V_0 of the set-point, the particles' volume (taken at its first step)
  /// |s| is held within this: a set-point beyond it is not a spacing error the controller should
  /// take up but a drop that has lost its particles' arrangement (a burst). Tutorial 01's caps
  /// reached s = 0.045 at most (60 degrees, 11 per edge, at 1.5 ms; 0.034 at 8 ms).
  static constexpr double kMaxSetpoint = 0.05;
  bool voronoi_density_;       ///< density_measure: voronoi
  bool voronoi_volume_metric_;
  bool volume_constraint_;    ///< volume_constraint: surface_mesh (volume_constraint.hpp)
  double volume_relaxation_;  ///< volume_constraint_relaxation
  double volume_target_ = 0;  ///< the body surface's volume at the first constrained step
  VolumeConstraintReport last_volume_constraint_;
  long long volume_constraint_skipped_ = 0;
  /// volume_constraint_walls: along (the wall particles are constrained and move along the walls,
  /// their cells ending at the faces) rather than held.
  bool voronoi_correction_walls_;
  /// The flags of the particles the Voronoi correction holds.
  std::int64_t voronoi_held_flags() const {
    return voronoi_correction_walls_ ? std::int64_t(kFreeSurface) : std::int64_t(kFreeSurface | kWallContact);
  }
  /// volume_constraint: voronoi_cells (voronoi_volume_correction.hpp; else null), and its last report.
  std::unique_ptr<VoronoiVolumeCorrection> voronoi_correction_;
  VoronoiCorrectionReport last_voronoi_correction_;
  double voronoi_volume_ = 0;  ///< the metric voronoi_volume (0: not measured yet)
  double interior_density_ = 1.0;
  bool mirror_wall_rows_;  ///< wall_rows: mirror_continuity
  bool closed_shift_projection_;  ///< shift_projection_surface: closed
  std::unique_ptr<SurfaceGhostNodes> ghost_nodes_;  ///< free_surface_rows: ghost_nodes (else null)
  ScalarFieldId ghost_phi_;                          ///< the pressure step's scratch for them
  MirroredWallRows mirrored_rows_;
  FreeSurfaceParameters surface_params_;
  double contact_line_fraction_;
  double cone_hysteresis_;  ///< degrees (classify() says why)
  bool sheet_on_wall_;      ///< free_surface.sheet_on_wall
  double filled_threshold_;  ///< free_surface.filled_threshold (0: off)
  /// A surface particle leaves the surface once its filled fraction is this much above the threshold.
  static constexpr double kFilledHysteresis = 0.03;
  /// A normal is taken to point into a wall when removing its part into the walls
  /// shortens it by more than this.
  static constexpr double kIntoWallTolerance = 0.05;
  FlowFields fields_;
  bool remove_net_force_;
  bool conserve_spin_;                   ///< conserve_angular_momentum (spin_removal.hpp)
  Mat3 spin_axes_ = Mat3::Zero();        ///< the free rotation axes (a projector)
  Vec3 initial_angular_momentum_ = Vec3::Zero();
  bool have_initial_spin_ = false;
  double spin_removed_ = 0;              ///< |omega| removed after the last move
  Mat3 net_force_directions_ = Mat3::Zero();  ///< see remove_net_force
  LaplacianTable laplacian_table_;
  const ShapeFunctionTable* lap_ = nullptr;  ///< this step's Laplacian table
  VelocityPrediction prediction_;
  double rotational_factor_;  ///< c of the rotational term -c mu div v* of Eq. 27 (0 = off), and with it a
                              ///< viscous step limit
  /// c nu dt / h^2 at most this with the rotational term (max_time_step says why).
  static constexpr double kRotationalStepNumber = 0.6;
  PressurePoisson pressure_;
  const WallsModule* walls_ = nullptr;
  std::vector<char> dirichlet_;
  PressureStepReport last_pressure_;
  double max_speed_ = 0.0;
  long long surface_count_ = 0;
};

}  // namespace ispg
