#pragma once
// Module "walls": the rigid walls that bound the fluid (planes and boxes; the paper's
// *DEFINE_FP_TO_SURFACE_COUPLING surfaces) with their boundary condition (SBC: free or no
// slip) and static contact angle (SCA).
//
// The module has no stage of its own: it is a service the flow modules call at the points
// of their step where walls matter, so the order in which a case lists modules does not
// change the result:
//  - classify(): which particles are wall particles (ParticleFlag::kWallContact), with the
//    wall's fluid-side normal n_w and the wall's index, for every local particle (owned and
//    ghosts, so Galerkin rows can be replaced consistently on every rank);
//  - keep_out(): after the particles moved, puts every particle back on the fluid side,
//    at least min_distance from every wall (no particle ever crosses a wall).
//
// A particle is a wall particle when its distance to the nearest wall is below
// contact_distance times its spacing. The default 0.75 takes the first layer of a cloud
// whose particles sit on cell centres (distance h/2) as well as particles placed on the
// wall itself (node placement, distance 0), as when nodes come from a solid mesh, with
// room for a displacement of a quarter spacing either way (jitter, flow), and never the
// second layer of a node cloud (distance h). With 0.51 a jittered cell-centred first
// layer lost particles to the interior, and the pressure then had no wall row there.
// After the first classification a particle that is not a wall particle becomes one only
// nearer than contact_entry_distance (0.6): hysteresis, so that a particle hanging at the
// threshold does not flip between rows (walls_module.cpp says what that did).
//
// First layer (layer_settling, off by default; tutorial 01 sets 0.1). A wall particle loses
// any velocity towards its wall (free_slip_velocity), so it stays at the distance it
// entered the wall layer at: a particle that comes down from the second layer to fill a gap
// of the first stops at about contact_entry_distance. In tutorial 01's caps the first
// layer's mean distance grew from the lattice's 0.5 to 0.57-0.60 spacings (0.58 at 60
// degrees, 288 wall particles, max 0.70), the drop stood that much higher on the pad, and
// the colour saw a gap between the liquid and its images behind the pad
// (geometry/surface/wall_images.hpp: first-layer lift). layer_settling moves each wall
// particle farther than layer_distance that fraction of the excess towards its wall after
// each move. Measured on tutorial 01 (11 per edge, 8 ms, with the surface tension's
// layer_curvature 0.02; benchmarks/results/cap-11-per-edge-layer-curvature-and-settling-*.txt):
// 60 degrees h +0.56%, w +0.36%, 60.10 degrees with 0.1, against -0.84%, +2.29%, 58.47 (at
// 7.2 ms) without; 120 degrees -0.26%, +0.66%, 119.38 with, +0.51%, +0.40%, 120.30 without.
// Without the layer curvature it did not hold the angle (60 degrees without curvature
// averaging: 58.54 at 5.7 ms).
//
// Receding contact lines (contact_line_velocity, layer_settling_surface; off by default). A
// drop dewetting its wall must lose particles from the first layer: tutorial 01 at 150
// degrees goes from the cube's 121 base particles to a disc that holds about 36. Two things
// held every one of them on the pad: a contact-line particle (wall and free surface) keeps
// only its velocity along the wall (walls_module.cpp, free_slip_velocity, says why), and the layer settling
// pulls it back down. contact_line_velocity: outflow lets it keep a velocity away from the
// wall, layer_settling_surface: false leaves it unsettled. Measured on tutorial 01 (11 per
// edge, 8 ms; height, width, angle of the shape, particles within 0.75 spacings of the pad,
// kinetic energy over the last eighth of the run against its peak;
// benchmarks/results/cap-11-per-edge-receding-contact-line-36ca34f.txt):
//   150 degrees, neither          -7.16%, +1.24%, 134.61, 121, 3.8e-2
//               outflow only      -6.86%, +0.96%, 134.93, 121 (the settling holds them)
//               both              -1.37%, +0.23%, 145.90,  57, 5.2e-3
//               both + wall_rows: mirror_continuity  +2.04%, -0.35%, 153.30, 41, 1.5e-2
//   both at 60 degrees +0.88%, +0.23%, 60.32 (KE 1.3e-3) against +0.30%, +0.56%, 59.87 (8.0e-4);
//   at 90 degrees +1.73%, -1.38%, 91.78 against +0.71%, -0.68%, 90.80; at 120 degrees +0.69%,
//   +0.43%, 120.51 (1.1e-3) against -0.26%, +0.66%, 119.39 (1.8e-3). Hence off by default: at
//   90 degrees they put the cap outside the 1% limit.
//
// Gaps of the first layer (layer_gap_filling, off by default; tutorial 01 sets 0.1). A
// spreading drop's first layer thins out: the layer moves apart along the wall with the
// flow, and a particle of the second layer above a gap comes down into it only as far as
// the flow takes it. In tutorial 01 at 60 degrees (11 per edge, 8 ms) the first layer
// filled 0.81-0.98 of a lattice's sites in annuli one spacing wide (between the axis and
// the rim), and its Voronoi cells held 2.2% of the drop's volume more than its particles'
// volumes (of the Voronoi metric's +2.8%). mark_layer_gaps marks each particle within 1.75
// spacings of a wall that is neither a wall particle nor on the free surface and has no
// wall particle within layer_gap_radius spacings of it along the wall (a hole of the layer
// under it); keep_out moves a marked particle layer_gap_filling of its excess over
// layer_distance towards the wall, so that it enters the layer and settles there.
// Measured with 0.1 on tutorial 01 (8 ms; height, width, angle of the shape, Voronoi volume,
// kinetic energy over the last eighth of the run against its peak;
// benchmarks/results/cap-layer-gap-filling-254e68f.txt):
//   11 per edge, 60 degrees  -0.02%, +0.19%, 59.90, +1.86%, 1.4e-4 against +0.30%, +0.56%, 59.87, +2.81%, 8.0e-4
//                 90 degrees  +0.93%, -0.90%, 91.05, +1.24%, 7.2e-4 against +0.71%, -0.68%, 90.80, +2.01%, 4.7e-4
//   120 and 150 degrees the same figures as without (their bases do not spread out);
//   16 per edge in the file (120 degrees changes little there).
// The Voronoi cells of the first layer's particles more than 1.5 spacings from the surface
// held 0.45% of the drop's volume beyond their particles' at 60 degrees, against 1.32%
// without (scipy on the 8 ms snapshots). At 90 degrees the cap stands higher at both
// resolutions (16 per edge h +1.12% against +0.87%), at 60 degrees and 16 per edge the width
// comes within 1% (+0.48% against +1.54%); summed over 60 and 90 degrees at 11 and 16 per
// edge the height and width errors are 4.36% against 4.99%, the angle errors 1.91 degrees
// against 2.00, and the Voronoi volume falls at each, so the tutorial takes it.

#include <Teuchos_ParameterList.hpp>

#include <limits>
#include <vector>

#include "framework/modules/module.hpp"
#include "framework/neighbours/neighbour_list.hpp"
#include "framework/particles/particle_set.hpp"
#include "geometry/walls/wall_set.hpp"

namespace ispg {

/// Set by WallsModule::mark_layer_gaps: the particle is above a gap of the first layer.
constexpr std::int64_t kLayerGapAbove = kFirstModuleFlag;

class WallsModule : public Module {
 public:
  static Teuchos::ParameterList valid_parameters();
  WallsModule(const Teuchos::ParameterList& params, Simulation& sim);

  std::vector<Stage> stages() const override { return {}; }
  void run(Stage, Simulation&) override {}
  void add_metrics(const Simulation& sim, Metrics& metrics) const override;

  const WallSet& walls() const { return walls_; }

  /// Sets kWallContact and the fields wall_normal / wall_index on every local particle.
  /// Purely local (walls are known to every rank).
  void classify(ParticleSet& particles) const;
  /// Moves owned particles that are closer than min_distance to a wall (or behind it) back
  /// to min_distance along the wall normal, and removes the velocity component into that
  /// wall from `velocities` (each vector field given, owned entries). Returns the number
  /// of particles moved on this rank. With layer_settling > 0 the wall particles (flags of
  /// the last classify) first settle towards layer_distance (header: first layer).
  int keep_out(ParticleSet& particles, const std::vector<VectorFieldId>& velocities) const;
  /// Sets kLayerGapAbove on the owned particles above a gap of the first layer (header: gaps
  /// of the first layer) and clears it elsewhere; the wall flags must be those of classify
  /// on the owned and ghost particles, `neighbours` must reach layer_gap_radius spacings.
  /// Does nothing unless layer_gap_filling > 0.
  void mark_layer_gaps(ParticleSet& particles, const NeighbourList& neighbours) const;

  /// What is left of an outward surface normal n at x once the parts pointing into the
  /// wall faces nearer than `reach` are removed (all faces of an edge or corner): a
  /// particle whose "empty side" is only the walls gets almost nothing back, a particle at
  /// a contact line keeps the direction along the wall towards the gas.
  Vec3 free_part(const Vec3& x, double reach, Vec3 n) const;
  /// WallSet::free_slip_translations of the case's walls.
  Mat3 free_translations() const { return walls_.free_slip_translations(); }
  /// WallSet::free_slip_rotation_axes of the case's walls.
  Mat3 free_rotation_axes() const { return walls_.free_slip_rotation_axes(); }
  /// The same for a velocity v of a wall particle: the components into the faces within
  /// contact distance (h the spacing) are removed.
  Vec3 remove_inflow(const Vec3& x, double h, const Vec3& v) const { return free_part(x, contact_distance_ * h, v); }
  /// v without its components normal to every wall face within the contact distance
  /// (contact_distance * h) of x, towards and away from it: the part along the walls.
  Vec3 tangential_part(const Vec3& x, double h, Vec3 v) const;
  /// contact_line_velocity: outflow (a contact-line particle may leave the wall).
  bool contact_line_leaves() const { return contact_line_outflow_; }
  /// The velocity v of free-slip wall particle p keeps (the velocity update's wall condition):
  /// a contact-line particle (also on the free surface) its part along the walls, unless
  /// contact_line_velocity is outflow; any other wall particle loses only a flow into the
  /// walls, so it may leave them (walls_module.cpp says why).
  Vec3 free_slip_velocity(const ParticleSet& particles, int p, const Vec3& v) const;

  /// The planes of every wall face nearer than `reach` to x (Wall::near_planes; replaces `planes`).
  void near_planes(const Vec3& x, double reach, std::vector<WallPlane>& planes) const;
  /// WallSet::append_mirror_images of the case's walls.
  void append_mirror_images(std::vector<Vec3>& points, std::size_t count, double reach, double closest) const {
    walls_.append_mirror_images(points, count, reach, closest);
  }
  /// Their fluid-side normals (replaces `faces`).
  void near_faces(const Vec3& x, double reach, std::vector<Vec3>& faces) const;

  /// The checkpoint keeps whether the particles' wall flags are a previous classification
  /// (classify's entry hysteresis acts on them): without it the first step after a restart
  /// classified afresh and the restarted run parted from the uninterrupted one.
  void save_state(ModuleState& state) const override { state["classified"] = classified_ ? 1.0 : 0.0; }
  void load_state(const ModuleState& state) override {
    const auto it = state.find("classified");
    classified_ = it != state.end() && it->second != 0.0;
  }

  VectorFieldId wall_normal_field() const { return wall_normal_; }
  IntegerFieldId wall_index_field() const { return wall_index_; }
  /// The boundary condition of local particle p's wall; p must be a wall particle.
  WallBoundaryCondition boundary_of(const ParticleSet& particles, int p) const;

 private:
  WallSet walls_;
  double contact_distance_;
  double contact_entry_distance_;
  mutable bool classified_ = false;  ///< false until the first classify(): no previous flags to keep
  double min_distance_;
  double layer_settling_, layer_distance_;
  double layer_gap_filling_, layer_gap_radius_;
  bool settle_surface_;  ///< layer_settling_surface
  bool contact_line_outflow_;  ///< contact_line_velocity: outflow
  VectorFieldId wall_normal_;
  IntegerFieldId wall_index_;
  mutable long last_pushed_ = 0;
  mutable double min_distance_seen_ = std::numeric_limits<double>::infinity();
};

}  // namespace ispg
