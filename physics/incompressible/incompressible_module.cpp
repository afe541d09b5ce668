#include "physics/incompressible/incompressible_module.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/core/error.hpp"
#include "framework/discretization/discretization.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
#include "framework/shape/apply_shape_functions.hpp"
#include "geometry/cells/voronoi_cell_volumes.hpp"
#include "physics/incompressible/relative_density.hpp"
#include "physics/incompressible/spin_removal.hpp"
#include "physics/incompressible/velocity_update.hpp"
#include "physics/walls/walls_module.hpp"

namespace ispg {

Teuchos::ParameterList IncompressibleModule::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  add_choice(v, "laplacian", "quadratic_hessian", {"shape_hessian", "quadratic_hessian"},
             "Second derivatives used for the Laplacians of Eq. 19 and 24: shape_hessian = of the "
             "discretization's shape functions (the paper's with the linear basis; not consistent for "
             "quadratic fields), quadratic_hessian = of a quadratic-basis MLS table (consistent)");
  add_choice(v, "viscous_form", "strong", {"strong", "weak", "weak_stress"},
             "The viscous term of Eq. 19: strong = the paper's pointwise Laplacian, weak = integrated by parts "
             "(symmetric), weak_stress = the stress-divergence form 2 mu e(w):e(v), traction-free at the free "
             "surface (velocity_prediction.hpp says why and what was measured)");
  add_real(v, "alpha", 0.5, "",
           "MCVISC: relaxation factor of the momentum-consistent velocity update (Eq. 31); 0 = least, "
           "1 = most numerical dissipation",
           0.0, 1.0);
  add_real(v, "velocity_smoothing", 0.0, "",
           "eps of the momentum-conserving kernel smoothing of the particle velocities in Eq. 30-31 "
           "(velocity_update.hpp); 0 = none, and then alpha has no effect. Default 0: on the Taylor-Green "
           "vortex (16 cells, dt 0.005, t = 0.04) eps 0.5 with alpha 0.5 lost 6.5% of the kinetic energy "
           "against 0.2% gained without, and it did not delay the blow-up",
           0.0, 1.0);
  add_choice(v, "velocity_smoothing_form", "plain", {"plain", "linear_exact"},
             "plain: the smoothing acts on the velocity; linear_exact: on its difference from the local linear "
             "field (MLS gradient), so a linear flow is left as it is, also at the free surface "
             "(velocity_update.hpp)");
  add_real(v, "shifting", 0.0, "",
           "A of the particle shift -A h |v| dt grad C towards a uniform spacing, tangential at the free "
           "surface and along walls (velocity_update.hpp: particle_shift; Lind et al. 2012 use 2); 0 = none",
           0.0, 10.0);
  add_real(v, "shift_pair_repulsion", 0.0, "",
           "R of the shift's close-pair term: each neighbour's kernel gradient in grad C is weighted by "
           "1 + R (W(r) / W(h))^4 (velocity_update.hpp); 0 = off",
           0.0, 10.0);
  add_boolean(v, "shift_leaves_walls", false,
              "A wall particle's shift keeps its part away from the walls (only the part into them is removed); "
              "false: only its part along the walls");
  add_choice(v, "shift_near_surface", "full", {"full", "tangential"},
             "The shift of a particle that is not on the free surface but has free-surface neighbours: full, or "
             "tangential (its part along the mean normal of those neighbours removed, so the layers under the "
             "surface are not pushed into it; velocity_update.hpp)");
  add_boolean(v, "shift_projection", false,
              "Remove the divergence of the particle shift before the particles move: delta r -= grad psi with "
              "lap psi = div delta r, solved on the pressure step's matrix (psi = 0 at the free surface, no flux "
              "through walls), so that the shift moves particles like an incompressible flow and changes no volume "
              "(incompressible_module.cpp: project_shift says why)");
  add_choice(v, "shift_projection_surface", "open", {"open", "closed"},
             "The shift projection's free-surface rows: open (psi = 0, the surface moves to take up the "
             "interior's divergence) or closed (no flux, n . grad psi = 0: the shift moves no volume through "
             "the surface; pressure_poisson.hpp: solve_projection_closed_surface)");
  add_boolean(v, "shift_correction", false,
              "A shifted particle takes the velocity and pressure of the point it is shifted to (first-order "
              "Taylor correction; velocity_update.hpp); false: it keeps its own");
  add_boolean(v, "shift_wall_images", false,
              "The shift's concentration C includes the mirror images of the particles across the nearest wall "
              "(velocity_update.cpp says what it changed, measured)");
  add_real(v, "ambient_pressure", 0.0, "pressure", "p_air of Eq. 12: the gas pressure at the free surface");
  add_boolean(v, "surface_viscous_stress", false,
              "Add the viscous normal stress 2 mu n.grad(v).n to the free-surface pressure p_fs, so the "
              "Dirichlet row carries the whole normal-stress balance -p + 2 mu e_nn = -p_air - gamma kappa; "
              "the paper's Eq. 12 leaves it out. In an l = 2 capillary oscillation the normal stress does 2/5 of the "
              "irrotational dissipation; viscous_form weak_stress has all of it in the viscous term");
  add_real(v, "steady_speed", 0.0, "length/time",
           "The flow is at steady state when the largest particle speed is below this (0: never)", 0.0);
  add_boolean(v, "remove_net_pressure_force", true,
              "Remove the residual net force that the DNI sums of the pressure gradients (Eq. 20, 28) leave, "
              "so a free body keeps its linear momentum to round-off; with walls only along the directions "
              "in which no wall acts (free-slip planes: along them; walls_module.hpp: free_translations)");
  add_boolean(v, "conserve_angular_momentum", false,
              "After each move, remove the rigid rotation that the step added about the axes no wall exerts a "
              "torque about (all three for a free body, the normal of free-slip planes; spin_removal.hpp): the "
              "discrete step leaves a net torque that spins a drop on a pad up");
  add_choice(v, "pressure_prediction", "previous", {"previous", "zero"},
             "p* of Eq. 5: previous = p^n (r = 1, the paper's incremental scheme), zero = 0 (r = 0, "
             "non-incremental: the pressure is solved afresh every step)");
  add_boolean(v, "rotational_correction", true,
              "The -mu div v* term of Eq. 25 and 27 (the rotational form of the pressure correction); false: the "
              "standard incremental form, p^{n+1} = p* + phi; with it the step is limited to nu dt / h^2 <= 0.6 "
              "(max_time_step says why)");
  add_real(v, "rotational_factor", 1.0, "",
           "c of the rotational term -c mu div v* of Eq. 25 and 27. 1 = the paper's, right for its Laplacian "
           "viscous term (mu lap v = mu grad div v - mu curl curl v); 2 = right for viscous_form weak_stress, whose "
           "operator div(2 mu e(v)) = mu lap v + mu grad div v has the gradient part 2 mu grad div v "
           "(tests/verification/oscillating_drop.yaml: what it changed, measured; the cube of tutorial 01 at 60 degrees "
           "burst with 2 at t = 3.72 ms, so 1 stays the default)",
           0.0, 2.0);
  add_boolean(v, "moving_configuration_divergence", true,
              "Require the velocity to be divergence-free in the configuration the particles move to "
              "(Eq. 24 with the source div v* - dt tr(grad v* grad v*); pressure_poisson.hpp); false: the "
              "paper's Eq. 24 in the current configuration");
  add_real(v, "density_relaxation", 0.0, "",
           "beta of the density relaxation: the interior rows of Eq. 24 ask for div v = beta (rho - 1) / dt, rho the "
           "particles' kernel number density relative to the starting lattice's (relative_density.hpp says why), so "
           "a fraction beta of the density error is removed per step; 0 = none (the paper's Eq. 24)",
           0.0, 1.0);
  add_real(v, "volume_setpoint_gain", 0.0, "",
           "k of the density relaxation's set-point (needs density_relaxation > 0): the interior rows aim at "
           "rho = 1 + s instead of 1, and each step s grows by k (V - V_0) / V_0, V the particles' Voronoi volume "
           "(the metric voronoi_volume) and V_0 the sum of their volumes, so that the interior takes up the space "
           "that the rows without a target (free surface, wall rows) leave unfilled "
           "(target_divergence says why); 0 = off (s = 0)",
           0.0, 0.2);
  add_choice(v, "density_measure", "kernel", {"kernel", "voronoi"},
             "The density that density_relaxation and the interior_density metric read: kernel = the kernel number "
             "density relative to a lattice's (relative_density.hpp); voronoi = the particle's volume over that of its "
             "Voronoi cell (geometry/cells/voronoi_cell_volumes.hpp says why; cells at a wall end at its faces; particles "
             "whose cell is unbounded or reaches beyond two spacings get no target)");
  add_choice(v, "volume_constraint", "none", {"none", "surface_mesh", "voronoi_cells"},
             "surface_mesh: each step the moves of the particles on the body's surface (the boundary of their alpha "
             "complex) get one common normal offset so that the surface keeps through the move the volume it "
             "encloses, relaxed towards the first step's by volume_constraint_relaxation (volume_constraint.hpp says "
             "why and what it measured); a free body only (not with walls). voronoi_cells: after each move, "
             "volume_constraint_sweeps Jacobi sweeps move every bounded Voronoi cell of a particle that is neither on "
             "the free surface nor at a wall (unless volume_constraint_walls: along) towards the particle's volume, "
             "moving those particles only "
             "(voronoi_volume_correction.hpp says why and what it measured)");
  add_integer(v, "volume_constraint_sweeps", 1, "Sweeps per step of volume_constraint: voronoi_cells", 1, 20);
  add_real(v, "volume_constraint_step", 0.5, "",
           "The fraction of each sweep's summed position change that volume_constraint: voronoi_cells applies "
           "(voronoi_volume_correction.hpp: what 0.5 and 0.7 did)",
           0.01, 1.0);
  add_choice(v, "volume_constraint_walls", "held", {"held", "along"},
             "The wall particles in volume_constraint: voronoi_cells: held (not moved, no constraint of their own) or "
             "along (their cells end at the wall faces, through mirror images, and are constrained like the others; "
             "they move only along the walls)");
  add_real(v, "volume_constraint_relaxation", 0.1, "",
           "The fraction of the gap between the body surface's volume and the first step's that volume_constraint "
           "closes per step, on top of keeping the volume through the move (volume_constraint.hpp)",
           0.0, 1.0);
  add_choice(v, "free_surface_rows", "dirichlet", {"dirichlet", "ghost_nodes"},
             "The pressure rows of free-surface particles: dirichlet = the paper's Eq. 25 at the particle (no "
             "continuity equation there); ghost_nodes = the continuity row of Eq. 24 on a support completed by ghost "
             "nodes ghost_node_offset spacings outside along the normal, which carry Eq. 25 "
             "(surface_ghost_nodes.hpp says why); not with shift_projection_surface: closed");
  add_real(v, "ghost_node_offset", 0.5, "spacing",
           "delta of free_surface_rows: ghost_nodes, the ghosts' distance outside their particles (0.5: where the "
           "surface of a cell-centred lattice is)",
           0.1, 1.5);
  add_boolean(v, "voronoi_volume_metric", false,
              "Report the metric voronoi_volume: the sum over the particles of their Voronoi cell's volume, or of "
              "their own where the particle is on the free surface or its cell is unbounded or reaches beyond two "
              "spacings; cells at a wall end at its faces (mirror images of the particles, append_wall_images): the space the "
              "particles fill, which the sum of their constant volumes cannot show "
              "(geometry/cells/voronoi_cell_volumes.hpp); measured at each step's pressure step");
  add_choice(v, "wall_rows", "neumann_difference", {"neumann", "neumann_difference", "mirror_continuity"},
             "The pressure rows of wall particles: neumann = the paper's Eq. 26 (n_w . grad phi from the normal "
             "velocity); neumann_difference = Eq. 26 with the normal derivative taken as the difference of phi "
             "between the particle and the point wall_row_offset spacings into the fluid (pressure_poisson.hpp "
             "says why); mirror_continuity = the interior row of Eq. 24 on the support completed by the mirror "
             "images of the neighbours across the wall planes (mirrored_wall_rows.hpp says why)");
  add_real(v, "wall_row_offset", 1.0, "spacing",
           "delta of wall_rows: neumann_difference, the distance along the wall's normal of the inner point", 0.25,
           2.0);
  add_real(v, "wall_row_stabilization", 0.0, "",
           "c of the term c (phi^h(x_I) - phi_I) added to the rows of wall_rows: neumann, which vanishes for a "
           "linear phi and damps the wall layer's checkerboard (pressure_poisson.hpp says why); 0 = the paper's rows",
           0.0, 10.0);
  add_text(v, "prediction_solver", "prediction", "Solver section (solvers.<name>) for Eq. 16");
  add_text(v, "projection_solver", "projection", "Solver section for M V^n = P (the V^n of Eq. 31)");
  add_text(v, "pressure_solver", "pressure", "Solver section for phi (Eq. 24-26)");
  auto& s = add_section(v, "free_surface", "Free-surface particle detection (free_surface_detection.hpp)");
  const FreeSurfaceParameters d;
  add_real(s, "offset_threshold", d.offset_threshold, "",
           "Candidates have a normalised neighbour centre-of-mass offset above this", 0.0, 1.0);
  add_real(s, "cone_half_angle", d.cone_half_angle_degrees, "degree",
           "A candidate is on the surface if no neighbour lies in this cone around its outward normal", 1.0,
           89.0);
  add_real(s, "filled_threshold", 0.0, "",
           "A particle whose support (2.1 spacings) is filled to less than this fraction is a free-surface particle "
           "too, whatever its cone (incompressible_module.cpp: classify; a lattice's outer layer is at 0.6-0.9, "
           "its interior at 1; the part of the support beyond a wall plane counts as filled); 0 = the cone "
           "test alone",
           0.0, 1.0);
  add_real(s, "contact_line_fraction", 0.2, "",
           "A surface candidate near a wall keeps its free-surface (Dirichlet) row only if the part of its "
           "normal that does not point into the walls is at least this long and the cone along that part "
           "is empty too (a contact line)",
           0.0, 1.0);
  add_real(s, "cone_hysteresis", 10.0, "degree",
           "A free-surface particle stays one while a cone this much narrower than cone_half_angle is empty "
           "(incompressible_module.cpp: classify); 0 = no hysteresis",
           0.0, 45.0);
  add_boolean(s, "sheet_on_wall", true,
           "A wall particle whose cone along the wall's normal is empty (a sheet one particle thick on the "
           "wall, gas above it) gets a free-surface (Dirichlet) row (incompressible_module.cpp: classify says "
           "why)");
  return v;
}

IncompressibleModule::IncompressibleModule(const Teuchos::ParameterList& p, Simulation& sim)
    : laplacian_(p.get<std::string>("laplacian") == "shape_hessian" ? LaplacianForm::shape_hessian
                                                                     : LaplacianForm::quadratic_hessian),
      alpha_(p.get<double>("alpha")),
      smoothing_(p.get<double>("velocity_smoothing")),
      smoothing_linear_exact_(p.get<std::string>("velocity_smoothing_form") == "linear_exact"),
      shift_{p.get<double>("shifting"), p.get<bool>("shift_wall_images"), p.get<bool>("shift_correction"),
             p.get<double>("shift_pair_repulsion"), p.get<bool>("shift_leaves_walls"),
             p.get<std::string>("shift_near_surface") == "tangential", {}},
      ambient_pressure_(p.get<double>("ambient_pressure")),
      surface_viscous_stress_(p.get<bool>("surface_viscous_stress")),
      steady_speed_(p.get<double>("steady_speed")),
      density_relaxation_(p.get<double>("density_relaxation")),
      setpoint_gain_(p.get<double>("volume_setpoint_gain")),
      voronoi_density_(p.get<std::string>("density_measure") == "voronoi"),
      voronoi_volume_metric_(p.get<bool>("voronoi_volume_metric")),
      volume_constraint_(p.get<std::string>("volume_constraint") == "surface_mesh"),
      volume_relaxation_(p.get<double>("volume_constraint_relaxation")),
      voronoi_correction_walls_(p.get<std::string>("volume_constraint_walls") == "along"),
      voronoi_correction_(p.get<std::string>("volume_constraint") == "voronoi_cells"
                              ? std::make_unique<VoronoiVolumeCorrection>(
                                    sim.particles(), p.get<int>("volume_constraint_sweeps"),
                                    p.get<double>("volume_constraint_step"))
                              : nullptr),
      mirror_wall_rows_(p.get<std::string>("wall_rows") == "mirror_continuity"),
      closed_shift_projection_(p.get<std::string>("shift_projection_surface") == "closed"),
      ghost_nodes_(p.get<std::string>("free_surface_rows") == "ghost_nodes"
                       ? std::make_unique<SurfaceGhostNodes>(p.get<double>("ghost_node_offset"))
                       : nullptr),
      contact_line_fraction_(p.sublist("free_surface").get<double>("contact_line_fraction")),
      cone_hysteresis_(p.sublist("free_surface").get<double>("cone_hysteresis")),
      sheet_on_wall_(p.sublist("free_surface").get<bool>("sheet_on_wall")),
      filled_threshold_(p.sublist("free_surface").get<double>("filled_threshold")),
      fields_(FlowFields::add_to(sim.particles())),
      remove_net_force_(p.get<bool>("remove_net_pressure_force")),
      conserve_spin_(p.get<bool>("conserve_angular_momentum")),
      laplacian_table_(laplacian_ == LaplacianForm::quadratic_hessian),
      prediction_(p.get<std::string>("prediction_solver"), p.get<std::string>("projection_solver"),
                  p.get<std::string>("pressure_prediction") == "previous", p.get<std::string>("viscous_form") == "weak",
                  p.get<std::string>("viscous_form") == "weak_stress"),
      rotational_factor_(p.get<bool>("rotational_correction") ? p.get<double>("rotational_factor") : 0.0),
      pressure_(p.get<std::string>("pressure_solver"), p.get<bool>("moving_configuration_divergence"),
                rotational_factor_, p.get<std::string>("pressure_prediction") == "previous",
                p.get<std::string>("wall_rows") == "neumann_difference" ? p.get<double>("wall_row_offset") : 0.0,
                p.get<double>("wall_row_stabilization")) {  // other wall rows with c > 0: InputError below
  if (smoothing_linear_exact_ && smoothing_ > 0) fields_.add_gradient_rows(sim.particles());
  const auto& s = p.sublist("free_surface");
  surface_params_.offset_threshold = s.get<double>("offset_threshold");
  surface_params_.cone_half_angle_degrees = s.get<double>("cone_half_angle");
  // The detection's own radius (2.1 spacings, free_surface_detection.hpp) must be inside
  // the neighbour lists, which otherwise reach only the kernel support.
  sim.discretization().require_search_radius(surface_params_.support_factor);
  if (ghost_nodes_) {
    // Measured: the even continuation psi_G = psi_J (the closed surface on the ghosts) burst
    // the straining box of benchmarks/cube_strain.yaml at t = 0.16 and the cube of
    // cube_to_sphere.yaml at t = 0.52 (10 per edge).
    if (closed_shift_projection_)
      throw InputError("modules.incompressible.free_surface_rows: ghost_nodes leaves no free-surface rows for "
                       "shift_projection_surface: closed to close; use shift_projection_surface: open");
    ghost_phi_ = sim.particles().add_scalar(
        {"ghost_phi", FieldType::Scalar, "pressure", "scratch: phi of the particle's ghost node", false, false});
  }
  if (setpoint_gain_ > 0 && density_relaxation_ <= 0)
    throw InputError("modules.incompressible.volume_setpoint_gain moves the target of the density relaxation; "
                     "set density_relaxation > 0 too");
  if (p.get<double>("wall_row_stabilization") > 0 && p.get<std::string>("wall_rows") != "neumann")
    throw InputError("modules.incompressible.wall_row_stabilization works on the gradient rows of wall_rows: "
                     "neumann; the wall_rows '" + p.get<std::string>("wall_rows") + "' have no such term");
  if (p.get<bool>("shift_projection")) {
    shift_potential_ = sim.particles().add_scalar(
        {"shift_potential", FieldType::Scalar, "length^2", "scratch: psi of the shift projection", false, false});
    shift_.projection = [this, &sim](std::vector<Vec3>& shift) { project_shift(sim, shift); };
  }
}

void IncompressibleModule::project_shift(Simulation& sim, std::vector<Vec3>& shift) {
  // Why: the shift is a move of the particles, not a velocity, so the pressure step does not
  // see it, and its divergence changes the space the particles fill. Near the free surface
  // grad C points into the liquid; the layers under the surface are shifted outwards while
  // the surface particles keep only their tangential part, so the liquid swells.
  // The projection is that of Eq. 24-29 applied to the displacement: with the pressure
  // step's rows (Dirichlet psi = 0 at the free surface, so the surface moves to take up
  // what the interior gives off).
  // Measured on the cube of tests/verification/cube_to_sphere.yaml (level-set volume of
  // module sphere_shape_reference against the particles' at t = 3, 10 / 11 per edge):
  // without the projection -0.17% / +6.44%; with it -1.11% / -1.83% (11: -0.03% at t = 1.5,
  // then the surface layer grew from 554 to 602 particles and the volume fell); with it and
  // density_relaxation 0.02 on the Voronoi measure +0.37% / +0.52% (the measure alone at
  // 0.05: +0.39% / +1.36%, the radius spread 2.0% / 4.0%). It costs a second solve with the
  // pressure step's matrix. The volume inside the outer particles, a measure that needs no
  // surface convention (tests/verification/surface_particle_volume.py), says more: the case
  // with the projection and the Voronoi measure ends -3.95% / -2.69%, and a cube in a
  // straining flow without surface tension (10 per edge, t = 0.4) loses 2.39% with the
  // projection and gains 0.57% without it, because psi = 0 at the free surface moves the
  // surface particles along their normals (benchmarks/results/
  // cube-volume-outer-particles-26ed8fa.txt).
  // shift_projection_surface: closed makes the free-surface rows no-flux rows instead, so the
  // projected shift moves no volume through the surface: the straining cube then gains
  // 0.61% (0.57% without the projection: what is left is the flow's), but the cube relaxing
  // under surface tension ends at -3.54% / -3.56% (10 / 11 per edge, against -3.95% /
  // -2.69% open): its loss is the velocity's, not the shift's (volume_constraint.hpp).
  auto& ps = sim.particles();
  auto& disc = sim.discretization();
  const int n = ps.num_owned();
  auto& d = ps.vector(fields_.load);
  std::copy(shift.begin(), shift.end(), d.begin());
  disc.update_ghosts(ps, {fields_.load.index});
  const auto& shape = disc.shape_functions(ps, 1);
  std::vector<double> source(n), psi(n, 0.0);
  for (int p = 0; p < n; ++p) source[p] = divergence(shape, p, d);
  const bool solved = closed_shift_projection_
                          ? pressure_.solve_projection_closed_surface(sim, *lap_, ps.vector(fields_.surface_normal),
                                                                      source, psi)
                          : pressure_.solve_projection(sim, source, psi);
  if (!solved) return;
  auto& field = ps.scalar(shift_potential_);
  std::copy(psi.begin(), psi.end(), field.begin());
  disc.update_ghosts(ps, {shift_potential_.index});
  const auto& normal = ps.vector(fields_.surface_normal);
  // With ghost nodes psi is represented on them too, as zero (the open surface).
  const std::vector<double> psi_all =
      ghost_nodes_ ? ghost_nodes_->extend(field, std::vector<double>(ghost_nodes_->num_ghosts(), 0.0)) : field;
  const ShapeFunctionTable& psi_table = ghost_nodes_ ? ghost_nodes_->shape() : shape;
  for (int p = 0; p < n; ++p) {
    Vec3 delta = shift[p] - gradient(psi_table, p, psi_all);
    // Closed: the rows hold the no-flux condition at a point inside (or on the Laplacian's
    // table); the surface particles' shift stays tangential as before the projection.
    if (closed_shift_projection_ && dirichlet_[p]) delta -= delta.dot(normal[p]) * normal[p];
    shift[p] = bound_shift(ps, walls_, shift_, p, delta);
  }
}

IncompressibleModule::~IncompressibleModule() = default;

void IncompressibleModule::initialise(Simulation& sim) {
  if (Module* w = sim.find_module("walls")) walls_ = dynamic_cast<const WallsModule*>(w);
  // A free body keeps its momentum; with walls, only along the directions no wall acts in.
  if (remove_net_force_) net_force_directions_ = walls_ ? walls_->free_translations() : Mat3(Mat3::Identity());
  prediction_.set_net_force_directions(net_force_directions_);
  if (conserve_spin_) spin_axes_ = walls_ ? walls_->free_rotation_axes() : Mat3(Mat3::Identity());
  if (sim.material().density <= 0) throw InputError("module incompressible needs material.density > 0");
  if (volume_constraint_ && walls_)
    throw InputError("modules.incompressible.volume_constraint: surface_mesh is for a free body; with walls the "
                     "body's surface includes the wetted wall, through which no volume flows (volume_constraint.hpp)");
}

namespace {
// sum_J (x_J - x_p) over the neighbours within `radius` of owned particle p.
Vec3 centroid_offset(const std::vector<Vec3>& x, const NeighbourList& list, int p, double radius) {
  Vec3 sum = Vec3::Zero();
  for (int k = list.begin(p); k < list.end(p); ++k) {
    const LocalIndex J = list.neighbours[k];
    const Vec3 r = x[J] - x[p];
    if (J != p && r.norm() < radius) sum += r;
  }
  return sum;
}
}  // namespace

// Wall particles, free-surface particles, and which rows are Dirichlet rows.
void IncompressibleModule::classify(Simulation& sim) {
  auto& ps = sim.particles();
  const int n = ps.num_owned();
  if (walls_) walls_->classify(ps);
  auto& flags = ps.flags();
  FreeSurfaceResult surface = detect_free_surface(ps, sim.discretization().neighbours(), surface_params_);
  // Hysteresis of the cone test: a particle that had a Dirichlet row keeps it while its
  // offset still marks it a candidate and a cone cone_hysteresis narrower is empty.
  // Measured on a drop on a pad (11 per edge, 90 degrees, t = 1.56): the particle above
  // the contact line had a rim particle at 39.9 degrees from its axis, dropped out of the
  // surface as the rim moved, took p = 1.3 where the surface had 2.6, and two steps later
  // the pressure beside it was -50 and the run burst.
  // Near a wall a candidate is re-tested along the part of its outward estimate that does
  // not point into the walls: the empty wall side pulls the neighbours' centroid, so the
  // raw estimate points down into a pad, and the cone around it holds the first layer of
  // particles beside the wall. Measured on a drop spreading on a pad (11 per edge, 60
  // degrees, t = 0.20): second-layer particles on the side faces, their estimate 26
  // degrees into the pad, had a first-layer particle 40 degrees from it, were taken for
  // interior, went to p = -1.1 where the surface had 0.3-1.9, and the next step the corner
  // above them burst at speed 20.
  const double narrow_cone = surface_params_.cone_half_angle_degrees - cone_hysteresis_;
  for (int p = 0; p < n; ++p) {
    if (surface.on_surface[p] || !(surface.offset[p] > surface_params_.offset_threshold)) continue;
    const bool was = (flags[p] & kFreeSurface) != 0;
    Vec3 axis = surface.outward[p];
    const double reach = surface_params_.support_factor * ps.spacing()[p];
    const bool near_wall = walls_ && walls_->walls().nearest(ps.position()[p]).signed_distance < reach;
    if (near_wall) {
      axis = walls_->free_part(ps.position()[p], reach, axis);
      if (axis.norm() < contact_line_fraction_) continue;  // it faces the wall, not the gas
    } else if (!was) {
      continue;  // the detector's own test stands
    }
    axis.normalize();
    if (cone_is_empty(ps.position(), sim.discretization().neighbours(), p, reach, axis,
                      was ? narrow_cone : surface_params_.cone_half_angle_degrees)) {
      surface.on_surface[p] = 1;
      surface.normal[p] = axis;
    }
  }
  if (filled_threshold_ > 0) {
    // The cone test misses particles of a rough outer layer: one whose cone holds a
    // neighbour of the same layer a little further out is taken for interior, and its
    // continuity row then reaches into the gas. Measured on a relaxing cube (10 per edge,
    // colour support 5): by t = 0.88 the test flagged 320 particles where 488 started, 77
    // particles with a filled fraction below 0.9 were not flagged, and 12-48 flags changed
    // every step until the run blew up at t = 1.03. A particle whose support is not filled
    // is on the surface too; it leaves the surface only once the fraction is above the
    // threshold by kFilledHysteresis, so a particle near the threshold keeps its row.
    // A wall empties the support as the gas does: the part beyond each wall plane is
    // added back (what a mirror image of the fluid would fill, to first order; at an
    // inner edge or corner the overlap of two planes' parts is counted twice), and the
    // outward estimate loses its part into the walls, which the neighbours' centroid
    // gets from the wall alone.
    for (int p = 0; p < n; ++p) {
      if (surface.on_surface[p]) continue;
      const double reach = surface_params_.support_factor * ps.spacing()[p];
      double filled = surface.filled[p];
      Vec3 outward = surface.outward[p];
      if (walls_) {
        const WallSet& set = walls_->walls();
        for (std::size_t w = 0; w < set.size(); ++w)
          filled += filled_fraction_beyond_plane(set.wall(w).signed_distance(ps.position()[p]) / reach);
        outward = walls_->free_part(ps.position()[p], reach, outward);
      }
      const bool was = (flags[p] & kFreeSurface) != 0;
      const double threshold = filled_threshold_ + (was ? kFilledHysteresis : 0.0);
      if (filled < threshold && outward.squaredNorm() > 1e-12) {
        surface.on_surface[p] = 1;
        surface.normal[p] = outward.normalized();
      }
    }
  }
  auto& normal = ps.vector(fields_.surface_normal);
  dirichlet_.assign(n, 0);
  long long count = 0;
  for (int p = 0; p < n; ++p) {
    bool free = surface.on_surface[p];
    Vec3 surface_normal = surface.normal[p];
    const double reach = surface_params_.support_factor * ps.spacing()[p];
    // Near a wall the empty side of the support may be the wall itself: only what the
    // normal keeps once the parts into the walls within the detection radius are removed
    // (a contact line keeps its part along the wall) makes a free-surface particle.
    // What is left must itself face the gas: an empty cone along it (a wall particle
    // under the surface has fluid along every direction tangent to the wall).
    // The cone narrows by cone_hysteresis for a particle that was on the surface, as in
    // the re-test above: measured on a drop on a pad (11 per edge, 90 degrees), the
    // second-layer particle above the contact line had the rim particle at 44.9 degrees
    // from its axis at one step and inside the 45-degree cone at the next; it lost its
    // row, took p = 5.7 where the surface had 2.0, and the next step the pressure beside
    // it was -141 and the speed 15 times what it had been.
    const bool was_free = (flags[p] & kFreeSurface) != 0;
    const double cone = was_free ? narrow_cone : surface_params_.cone_half_angle_degrees;
    const auto contact_line = [&](const Vec3& axis) {
      const Vec3 rest = walls_->free_part(ps.position()[p], reach, axis);
      return rest.norm() >= contact_line_fraction_ &&
             cone_is_empty(ps.position(), sim.discretization().neighbours(), p, reach, rest.normalized(), cone);
    };
    // That holds for every particle within the detection radius of a wall whose normal
    // points into it, not only for the wall particles: measured on a drop on a pad (11 per
    // edge, 90 degrees), second-layer particles over a gap in the first layer were taken
    // for surface with normals into the pad, got curvatures near 0 and drove a circulation
    // that never settled. A normal along the wall (the surface above a contact line) needs
    // no second test. Nor does a particle without a normal (one with fewer neighbours than
    // the detector's min_neighbours, a splash): measured on the dam break (10 across a,
    // T = 2.70), one such particle near the floor lost its row this way, took an interior
    // row on two nodes whose Laplacian was zero, and the pressure solve met a NaN.
    if (walls_ && free && !(flags[p] & kWallContact) && surface.normal[p].squaredNorm() > 0 &&
        walls_->free_part(ps.position()[p], reach, surface.normal[p]).norm() < 1 - kIntoWallTolerance)
      free = contact_line(surface.normal[p]);
    if (walls_ && (flags[p] & kWallContact)) {
      free = free && contact_line(surface.normal[p]);
      if (!free) {
        // The toe of a surge that ran ahead has few neighbours: those beside it along the
        // wall (the other slab layers) dominate the weighted offset, which then stays under
        // the candidate threshold, and the thin-sheet test picks the wall normal, which the
        // contact-line test removes. Measured on the dam break (10 across a, t = 0.79): the
        // toe lost its Dirichlet row, took p = 3.4 from its Neumann row and the run blew up.
        // The plain centroid of the neighbours points away from the fluid behind the toe.
        const Vec3 outward = -centroid_offset(ps.position(), sim.discretization().neighbours(), p, reach);
        // A wall particle under the fluid with a gap ahead along the wall has an empty
        // cone along the wall too, but not the one halfway between it and the wall's
        // normal (the fluid above and ahead): both must be empty at a toe.
        if (outward.norm() > 0 && contact_line(outward.normalized())) {
          const Vec3 along = walls_->free_part(ps.position()[p], reach, outward.normalized()).normalized();
          const Vec3 up = ps.vector(walls_->wall_normal_field())[p];
          free = cone_is_empty(ps.position(), sim.discretization().neighbours(), p, reach,
                               (along + up).normalized(), surface_params_.cone_half_angle_degrees);
          if (free) surface_normal = outward.normalized();
        }
      }
      if (!free && sheet_on_wall_) {
        // A sheet one particle thick lying on the wall: its neighbours are all beside it
        // along the wall, so the centroid offset vanishes, and the thin-sheet test of the
        // detector picks the sheet's normal with an arbitrary sign, which the test above
        // removes when it points into the wall. With nothing above it, the particle's
        // Neumann row (Eq. 26) ties it only to the other wall particles of the sheet: a
        // cluster of Neumann rows held by a few particles above it. Measured on the dam
        // break (10 across a, seed 1, steps 72-76): the surge had thinned to one layer on
        // the floor with a few particles over it; its particles took p = +4.8 to -17 where
        // the surface had 0, moved at 1.6 across the slab, and the run burst at T = 1.79.
        // The gas is along the wall's own normal: an empty cone there makes a free surface.
        const Vec3 up = ps.vector(walls_->wall_normal_field())[p];
        if (cone_is_empty(ps.position(), sim.discretization().neighbours(), p, reach, up, cone)) {
          free = true;
          surface_normal = up;
        }
      }
    }
    dirichlet_[p] = free;
    if (free) {
      flags[p] |= kFreeSurface;
      normal[p] = surface_normal;
      ++count;
    } else {
      flags[p] &= ~std::int64_t(kFreeSurface);
      normal[p] = Vec3::Zero();
    }
  }
  surface_count_ = sim.comm().sum(count);
  // Normals too when the shift near the surface reads its free-surface neighbours' normals.
  if ((shift_.strength > 0 && shift_.tangential_near_surface) || ghost_nodes_)
    sim.discretization().update_ghosts(ps, {ps.find_field("flags"), fields_.surface_normal.index});
  else
    sim.discretization().update_ghosts(ps, {ps.find_field("flags")});
  // The halo copied the owners' flags; a ghost's wall bit is its own (a periodic image can
  // sit elsewhere), and classify() above left it in wall_index.
  if (walls_) {
    const auto& wall_index = ps.integer(walls_->wall_index_field());
    for (int g = ps.num_owned(); g < ps.num_local(); ++g) {
      if (wall_index[g] >= 0) flags[g] |= kWallContact;
      else flags[g] &= ~std::int64_t(kWallContact);
    }
    // The particles above gaps of the first layer, which keep_out brings down after the move.
    walls_->mark_layer_gaps(ps, sim.discretization().neighbours());
  }
}

void IncompressibleModule::run(Stage stage, Simulation& sim) {
  auto& ps = sim.particles();
  auto& disc = sim.discretization();
  const int n = ps.num_owned();
  switch (stage) {
    case Stage::BeginStep: {
      if (conserve_spin_ && !have_initial_spin_) {
        // The angular momentum the run starts with (on a restart, the conserved one it had).
        initial_angular_momentum_ = angular_momentum(sim);
        have_initial_spin_ = true;
      }
      classify(sim);
      auto& a = ps.vector(fields_.body_acceleration);
      std::fill(a.begin(), a.end(), Vec3::Zero());
      auto& pfs = ps.scalar(fields_.surface_pressure);
      std::fill(pfs.begin(), pfs.end(), ambient_pressure_);
      disc.update_ghosts(ps, {ps.find_field("pressure")});
      if (surface_viscous_stress_ && sim.material().viscosity > 0) add_surface_viscous_stress(sim);
      break;
    }
    case Stage::Predict: {
      // The Laplacian table first: it asks for the shape table with second derivatives,
      // which then also serves the requests for values and gradients.
      std::vector<char> interior(n);
      for (int p = 0; p < n; ++p) interior[p] = !dirichlet_[p] && !(ps.flags()[p] & kWallContact);
      lap_ = &laplacian_table_.build(sim, interior);
      prediction_.run(sim, fields_, disc.shape_functions(ps, 1), *lap_, walls_, alpha_ < 1.0 || smoothing_ > 0);
      break;
    }
    case Stage::Project: {
      // The particles the ghosts complete take continuity rows; a degenerate completed row
      // keeps the Dirichlet one (surface_ghost_nodes.hpp).
      std::vector<char> dirichlet_rows(dirichlet_);
      if (ghost_nodes_) {
        ghost_nodes_->build(sim, *lap_, ps.vector(fields_.surface_normal));
        for (int p = 0; p < n; ++p)
          if (dirichlet_rows[p] && ghost_nodes_->carries(p) && ghost_nodes_->completed(p)) dirichlet_rows[p] = 0;
        pressure_.set_ghost_nodes(ghost_nodes_.get(), ghost_phi_);
      }
      const std::vector<double> target = target_divergence(sim);
      const MirroredWallRows* mirrored = nullptr;
      if (mirror_wall_rows_ && walls_) {
        std::vector<char> rows(n);
        for (int p = 0; p < n; ++p) rows[p] = !dirichlet_[p] && (ps.flags()[p] & kWallContact);
        mirrored_rows_.build(sim, *lap_, rows, *walls_);
        mirrored = &mirrored_rows_;
      }
      last_pressure_ =
          pressure_.run(sim, fields_, disc.shape_functions(ps, 1), *lap_, dirichlet_rows, walls_, target, mirrored);
      break;
    }
    case Stage::Correct: {
      const auto& shape = disc.shape_functions(ps, 1);
      if (ghost_nodes_) {
        const std::vector<double> phi_all = ghost_nodes_->extend(ps.scalar(fields_.phi), pressure_.ghost_phi());
        std::vector<Vec3> grad_phi(n);
        for (int p = 0; p < n; ++p) grad_phi[p] = gradient(ghost_nodes_->shape(), p, phi_all);
        correct_velocity(sim, fields_, shape, walls_, net_force_directions_, &grad_phi);
      } else {
        correct_velocity(sim, fields_, shape, walls_, net_force_directions_);
      }
      auto& div = ps.scalar(fields_.divergence);
      for (int p = 0; p < n; ++p) div[p] = divergence(shape, p, ps.vector(fields_.velocity_coefficient));
      break;
    }
    case Stage::Move: {
      std::function<void(std::vector<Vec3>&)> adjust;
      if (volume_constraint_)
        adjust = [this, &sim](std::vector<Vec3>& move) {
          const auto& particles = sim.particles();
          double h = 0;
          for (int p = 0; p < particles.num_owned(); ++p) h = std::max(h, particles.spacing()[p]);
          last_volume_constraint_ =
              constrain_surface_volume(sim.comm(), particles.position(), sim.comm().max(h), volume_target_,
                                       volume_relaxation_, move);
          if (!last_volume_constraint_.applied) ++volume_constraint_skipped_;
          if (volume_target_ == 0 && last_volume_constraint_.applied) volume_target_ = last_volume_constraint_.volume;
        };
      if (voronoi_correction_)
        adjust = [this, &sim](std::vector<Vec3>& move) {
          const auto& particles = sim.particles();
          double h = 0;
          for (int p = 0; p < particles.num_owned(); ++p) h = std::max(h, particles.spacing()[p]);
          // Owned and ghosts by the same rule (the flags are current after classify).
          const double closest = mirror_closest(sim);
          std::vector<char> held(particles.num_local());
          for (int p = 0; p < particles.num_local(); ++p)
            held[p] = (particles.flags()[p] & voronoi_held_flags()) != 0 || on_wall(particles, p, closest);
          // Cells reaching beyond two spacings are those the metric and the density measure
          // leave out too (target_divergence); at walls the cells end at the faces, as there.
          VoronoiVolumeCorrection::AddImages images;
          VoronoiVolumeCorrection::Restrict along_walls;
          if (walls_ && voronoi_correction_walls_) {
            images = [this, closest](std::vector<Vec3>& points, double reach) {
              append_wall_images(points, reach, closest);
            };
            along_walls = [this, &particles](int p, const Vec3& change) {
              if (!(particles.flags()[p] & kWallContact)) return change;
              return walls_->tangential_part(particles.position()[p], particles.spacing()[p], change);
            };
          }
          last_voronoi_correction_ =
              voronoi_correction_->apply(sim, held, 2.0 * sim.comm().max(h), images, along_walls, move);
        };
      max_speed_ = move_particles(sim, fields_, disc.shape_functions(ps, 1), alpha_, smoothing_,
                                  alpha_ < 1.0 || smoothing_ > 0, walls_, shift_, smoothing_linear_exact_, adjust);
      if (conserve_spin_) spin_removed_ = remove_spin(sim, spin_axes_, initial_angular_momentum_);
      break;
    }
    default: break;
  }
}

double IncompressibleModule::mirror_closest(const Simulation& sim) const {
  const auto& ps = sim.particles();
  double h = std::numeric_limits<double>::infinity();
  for (int p = 0; p < ps.num_owned(); ++p) h = std::min(h, ps.spacing()[p]);
  return kMirrorClosest * sim.comm().min(h);  // the same on every rank
}

bool IncompressibleModule::on_wall(const ParticleSet& ps, int p, double closest) const {
  return walls_ && walls_->walls().nearest(ps.position()[p]).signed_distance < closest;
}

void IncompressibleModule::append_wall_images(std::vector<Vec3>& points, double reach, double closest) const {
  // With walls, the mirror images of the points across the faces within reach: the cells of
  // the particles at a wall then end at its faces (WallsModule::append_mirror_images) instead
  // of being unbounded, so the metric, the density measure and the correction read them too.
  if (walls_) walls_->append_mirror_images(points, points.size(), reach, closest);
}

std::vector<double> IncompressibleModule::target_divergence(Simulation& sim) {
  auto& ps = sim.particles();
  const int n = ps.num_owned();
  std::vector<double> rho;
  std::vector<char> measured(n, 1);
  std::vector<double> cell;
  if (voronoi_density_ || voronoi_volume_metric_ || setpoint_gain_ > 0) {
    double h_max = 0;
    for (int p = 0; p < n; ++p) h_max = std::max(h_max, ps.spacing()[p]);
    const double reach = 2.0 * sim.comm().max(h_max);
    const double closest = mirror_closest(sim);
    std::vector<Vec3> points(ps.position().begin(), ps.position().begin() + ps.num_local());  // owned and ghosts
    append_wall_images(points, reach, closest);
    cell = voronoi_cell_volumes(points, n, reach);
    // A free-surface particle's cell is not measured even where it is bounded (a dimple of the
    // surface closes it within two spacings): it reaches into the gas. At 12 per edge on the
    // cube of cube_to_sphere.yaml, 8 such cells at t = 3, 1.22 times their particles' volume,
    // added 0.10% to the metric's sum.
    for (int p = 0; p < n; ++p)
      if (dirichlet_[p] || on_wall(ps, p, closest)) cell[p] = -1.0;
    double filled = 0;
    for (int p = 0; p < n; ++p) filled += cell[p] > 0 ? cell[p] : ps.volume()[p];
    voronoi_volume_ = sim.comm().sum(filled);
    // Why a set-point: the relaxation below reaches the interior rows only. The free-surface
    // rows (Dirichlet) and the wall rows (Neumann, Eq. 26) have no continuity equation to put
    // a target in, and the space that opens under the surface layer and between the first
    // layer's particles as a drop spreads stays open (tutorial 01, 11 per edge: the Voronoi
    // volume +0.65% to +1.86% over the particles' at 8 ms, the relaxation holding the interior
    // at rho = 0.999). An integral controller on the whole drop's Voronoi volume moves the
    // interior's target density until the drop as a whole fills its particles' volume: the
    // interior is held that much denser, and the pressure that holds it there is what brings
    // the outer layers in. Measured: benchmarks/results/cap-volume-setpoint-*.txt.
    if (setpoint_gain_ > 0) {
      // V_0 once: the particles' volumes are constant and none is created or removed.
      if (!(particle_volume_ > 0)) {
        double own = 0;
        for (int p = 0; p < n; ++p) own += ps.volume()[p];
        particle_volume_ = sim.comm().sum(own);
      }
      const double excess = voronoi_volume_ / particle_volume_ - 1.0;
      density_setpoint_ = std::clamp(density_setpoint_ + setpoint_gain_ * excess, -kMaxSetpoint, kMaxSetpoint);
    }
  }
  if (voronoi_density_) {
    rho.assign(n, 1.0);
    for (int p = 0; p < n; ++p) {
      measured[p] = cell[p] > 0;
      if (measured[p]) rho[p] = ps.volume()[p] / cell[p];
    }
  } else {
    rho = relative_density(ps, sim.discretization().neighbours(), walls_ ? &walls_->walls() : nullptr,
                           surface_params_.support_factor);
  }
  std::vector<double> target;
  if (density_relaxation_ > 0) target.assign(n, 0.0);
  double sum = 0, volume = 0;
  for (int p = 0; p < n; ++p) {
    // Free-surface particles get none, with ghost nodes too: their kernel density is that of
    // a cut support, and their Voronoi cells are unbounded.
    if (dirichlet_[p]) continue;
    // The interior rows of Eq. 24, and the wall particles' when they hold it too.
    if ((ps.flags()[p] & kWallContact) && !mirror_wall_rows_) continue;
    if (!measured[p]) continue;
    sum += ps.volume()[p] * rho[p];
    volume += ps.volume()[p];
    if (density_relaxation_ > 0) target[p] = density_relaxation_ * (rho[p] - 1.0 - density_setpoint_) / sim.dt();
  }
  const double total = sim.comm().sum(volume);
  interior_density_ = total > 0 ? sim.comm().sum(sum) / total : 1.0;
  return target;
}

void IncompressibleModule::add_surface_viscous_stress(Simulation& sim) {
  // The free surface's normal-stress balance is -p + 2 mu n.e.n = -p_air - gamma kappa
  // (e the strain rate): the pressure there is p_fs = p_air + gamma kappa + 2 mu n.e.n,
  // and n.e.n = n.grad(v).n. The velocity is that of the particles at the start of the
  // step (explicit, like the curvature), its gradient from the shape functions (Eq. 14).
  auto& ps = sim.particles();
  auto& disc = sim.discretization();
  disc.update_ghosts(ps, {ps.find_field("velocity")});
  const auto& shape = disc.shape_functions(ps, 1);
  const auto& normal = ps.vector(fields_.surface_normal);
  auto& pfs = ps.scalar(fields_.surface_pressure);
  const double mu = sim.material().viscosity;
  for (int p = 0; p < ps.num_owned(); ++p) {
    if (!dirichlet_[p]) continue;
    const Vec3& n = normal[p];
    pfs[p] += 2 * mu * n.dot(gradient(shape, p, ps.velocity()) * n);
  }
}

double IncompressibleModule::max_time_step(const Simulation& sim) const {
  const auto& ps = sim.particles();
  double limit = std::numeric_limits<double>::infinity();
  // The rotational term -mu div v* of Eq. 27 enters the next step's velocity as the
  // explicit grad-div term (mu dt / rho) grad div v*, which the MLS operators do not cancel
  // against the implicit viscous Laplacian: a viscous step number nu dt / h^2 of order one
  // is unstable. Measured on the 11-per-edge cube of tests/verification/cube_to_sphere.yaml
  // at mu = 2 (to t = 0.5, fixed steps): nu dt / h^2 = 1.32 blew up at t = 0.16 and 0.9 at
  // t = 0.17, 0.6 and 0.3 ran smoothly, as did 1.32 without the rotational term. The limit
  // is the largest stable number measured; time.safety scales it like every other limit.
  const double mu = sim.material().viscosity;
  // With rotational_factor c the explicit term is c times as large, so the limit is taken
  // on c nu dt / h^2 (measured at c = 1 only).
  if (rotational_factor_ > 0 && mu > 0)
    for (int p = 0; p < ps.num_owned(); ++p)
      limit = std::min(limit, kRotationalStepNumber * sim.material().density * ps.spacing()[p] * ps.spacing()[p] /
                                  (rotational_factor_ * mu));
  for (int p = 0; p < ps.num_owned(); ++p) {
    const double speed = std::max(ps.velocity()[p].norm(), ps.smoothed_velocity()[p].norm());
    if (speed > 0) limit = std::min(limit, ps.spacing()[p] / speed);
  }
  return sim.comm().min(limit);
}

bool IncompressibleModule::at_steady_state(const Simulation&) const {
  return steady_speed_ > 0 && max_speed_ < steady_speed_;
}

void IncompressibleModule::save_state(ModuleState& state) const {
  // The set-point is the controller's integral: a restart must continue it, not start it anew.
  if (setpoint_gain_ > 0) state["density_setpoint"] = density_setpoint_;
  if (!conserve_spin_ || !have_initial_spin_) return;
  // The target of the spin removal (spin_removal.hpp): a restart must aim at the run's own
  // start, not at the round-off the removal left at the checkpoint.
  state["initial_angular_momentum_x"] = initial_angular_momentum_.x();
  state["initial_angular_momentum_y"] = initial_angular_momentum_.y();
  state["initial_angular_momentum_z"] = initial_angular_momentum_.z();
}

void IncompressibleModule::load_state(const ModuleState& state) {
  const auto setpoint = state.find("density_setpoint");
  if (setpoint_gain_ > 0 && setpoint != state.end()) density_setpoint_ = setpoint->second;
  const auto x = state.find("initial_angular_momentum_x"), y = state.find("initial_angular_momentum_y"),
             z = state.find("initial_angular_momentum_z");
  if (!conserve_spin_ || x == state.end() || y == state.end() || z == state.end()) return;
  initial_angular_momentum_ = Vec3(x->second, y->second, z->second);
  have_initial_spin_ = true;
}

void IncompressibleModule::add_metrics(const Simulation& sim, Metrics& m) const {
  const auto& ps = sim.particles();
  Vec3 momentum = Vec3::Zero();
  double div2 = 0, vol = 0;
  const auto& div = ps.scalar(fields_.divergence);
  for (int p = 0; p < ps.num_owned(); ++p) {
    momentum += sim.material().density * ps.volume()[p] * ps.velocity()[p];
    div2 += ps.volume()[p] * div[p] * div[p];
    vol += ps.volume()[p];
  }
  m.set("max_speed", max_speed_, "length/time", "largest smoothed particle speed");
  if (conserve_spin_)
    m.set("spin_removed", spin_removed_, "1/time",
          "the rate of the rigid rotation removed after the last move (conserve_angular_momentum)");
  m.set("momentum_x", sim.comm().sum(momentum.x()), "mass*length/time", "total linear momentum, x");
  m.set("momentum_y", sim.comm().sum(momentum.y()), "mass*length/time", "total linear momentum, y");
  m.set("momentum_z", sim.comm().sum(momentum.z()), "mass*length/time", "total linear momentum, z");
  const Vec3 L = angular_momentum(sim);
  m.set("angular_momentum_x", L.x(), "mass*length^2/time", "total angular momentum about the centre of mass, x");
  m.set("angular_momentum_y", L.y(), "mass*length^2/time", "total angular momentum about the centre of mass, y");
  m.set("angular_momentum_z", L.z(), "mass*length^2/time", "total angular momentum about the centre of mass, z");
  m.set("divergence_rms", std::sqrt(sim.comm().sum(div2) / sim.comm().sum(vol)), "1/time",
        "volume-weighted RMS of div v^h after the correction");
  m.set("interior_density", interior_density_, "",
        "volume-weighted mean over the interior rows of the kernel number density relative to a lattice's "
        "(relative_density.hpp)");
  if (voronoi_volume_metric_ || setpoint_gain_ > 0)  // NaN until the first pressure step has measured it
    m.set("voronoi_volume", voronoi_volume_ > 0 ? voronoi_volume_ : std::numeric_limits<double>::quiet_NaN(),
          "length^3",
          "sum of the particles' Voronoi cell volumes (their own volume at the free surface and where the cell is "
          "unbounded), at the last pressure step");
  if (setpoint_gain_ > 0)
    m.set("density_setpoint", 1.0 + density_setpoint_, "",
          "the interior rows' target density 1 + s (volume_setpoint_gain), after the last pressure step");
  m.set("surface_particles", double(surface_count_), "", "particles with a free-surface (Dirichlet) row");
  if (volume_constraint_) {
    m.set("volume_constraint_offset", last_volume_constraint_.offset, "length",
          "the last step's common normal offset of the free surface (volume_constraint.hpp)");
    m.set("surface_mesh_volume", last_volume_constraint_.volume, "length^3",
          "volume inside the particles' body surface (closed_surface_mesh.hpp), before the last move");
    m.set("surface_mesh_points", double(last_volume_constraint_.surface_points), "",
          "particles on the body surface at the last move");
    m.set("volume_constraint_skipped", double(volume_constraint_skipped_), "",
          "steps whose surface gave no offset (not constrained)");
  }
  if (voronoi_correction_) {
    m.set("voronoi_constraints", double(last_voronoi_correction_.constraints), "",
          "particles whose Voronoi cell the last move's correction constrained (voronoi_volume_correction.hpp)");
    m.set("voronoi_violation_before", last_voronoi_correction_.worst_before, "",
          "largest |cell - V| / V of those cells at the last move's first sweep");
    m.set("voronoi_violation_after", last_voronoi_correction_.worst_after, "",
          "the same at its last sweep (before that sweep's change)");
  }
  m.set("wall_rows", double(last_pressure_.wall_rows), "", "particles with a wall (Neumann) row");
  if (mirror_wall_rows_)
    m.set("mirrored_wall_rows", double(last_pressure_.mirrored_wall_rows), "",
          "wall particles with the interior row on mirror images (wall_rows: mirror_continuity)");
  m.set("grown_supports", double(sim.comm().sum(static_cast<long long>(sim.discretization().grown_supports()))), "",
        "shape-function rows computed on a grown support so far (discretization.max_support_growth)");
  m.set("shepard_rows", double(sim.comm().sum(static_cast<long long>(sim.discretization().shepard_rows()))), "",
        "shape-function rows computed as Shepard functions so far (discretization.shepard_fallback)");
  m.set("reduced_basis_rows",
        double(sim.comm().sum(static_cast<long long>(sim.discretization().reduced_basis_rows()))), "",
        "shape-function rows computed in a reduced linear basis so far (discretization.reduced_basis_fallback)");
  if (ghost_nodes_)
    m.set("ghost_nodes", double(last_pressure_.ghost_nodes), "",
          "ghost pressure nodes outside the free surface (surface_ghost_nodes.hpp)");
  if (last_pressure_.pinned) m.set("pressure_pinned", 1.0, "", "no Dirichlet row: phi fixed at one particle");
}

}  // namespace ispg
