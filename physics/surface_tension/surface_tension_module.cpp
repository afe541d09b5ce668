#include "physics/surface_tension/surface_tension_module.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/core/constants.hpp"
#include "framework/core/error.hpp"
#include "framework/discretization/discretization.hpp"
#include "framework/params/declare.hpp"
#include "framework/run/simulation.hpp"
#include "geometry/surface/colour_curvature.hpp"
#include "geometry/surface/jet_curvature.hpp"
#include "physics/wall_adhesion/wall_adhesion_module.hpp"

namespace ispg {

Teuchos::ParameterList SurfaceTensionModule::valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v;
  // Default colour, measured on the lattice drop of tests/verification/static_drop.yaml (20
  // per diameter): with jet the spurious currents grew until the run blew up at t = 0.11
  // (gamma = rho = 1, R = 0.5, mu = 0.1); with colour they stayed below 0.06 and the
  // Laplace pressure was within 0.6% (support 8 spacings; 3.7% at 6).
  add_choice(v, "estimator", "colour", {"jet", "colour"},
             "Curvature estimator: jet = CGAL jet fits of the free-surface particles (geometry/surface/jet_curvature.hpp), "
             "colour = the level set of the particles' colour function (geometry/surface/colour_curvature.hpp)");
  // Defaults: verification.curvature (mean error 1.2-1.7% on jittered spheres, ellipsoids
  // and cylinders at 20 particles per diameter).
  add_real(v, "fit_radius", 2.0, "spacing", "Radius of the jet fit, in particle spacings", 1.0, 10.0);
  add_real(v, "smoothing_radius", 2.0, "spacing",
           "Radius of the jet smoothing of the surface particles before the fit, in spacings (0: none)", 0.0, 10.0);
  add_real(v, "averaging_radius", 5.0, "spacing",
           "Radius over which the fitted curvature is averaged, in spacings (0: none)", 0.0, 10.0);
  add_integer(v, "degree", 2, "Degree of the jet (2 to 4)", 2, 4);
  // Default 8: measured in verification.curvature (3, 4, 6, 8, 10 spacings) on cut lattices
  // at 20 per diameter (bias 0.5% on spheres, against 6.3% at 6) and on the static drop.
  add_real(v, "colour_support", 8.0, "spacing", "Support radius of the colour function's kernel, in spacings", 1.0,
           16.0);
  // Default off, by measurement at 20 per diameter. For it: the l = 2 oscillation's period
  // (against Rayleigh) was +7.0% without, -0.1% with (viscous_form weak, shifting 2 with it;
  // the runs are listed in tests/verification/oscillating_drop.yaml); the static drop's
  // Laplace pressure was the same (+0.56%, +0.55%). Against it: it doubles the pointwise
  // scatter on cut lattices (verification.curvature: spheres 1.9% -> 4.0%, cylinders 10% ->
  // 19% mean error), and it made runs less stable: the low-viscosity drop needed particle
  // shifting to survive with it, a 10-per-edge cube blew up at t = 0.57 with it, 1.33 without.
  add_boolean(v, "diffusion_correction", false,
              "colour: undo, to first order, the attenuation of curvature variations by the colour smoothing and "
              "the averaging (geometry/surface/curvature_averaging.hpp); needs averaging_radius > 0");
  add_choice(v, "diffusion_correction_form", "unsharp", {"unsharp", "low_pass"},
             "colour, with diffusion_correction: the surface Laplacian from one more average (unsharp) or from the "
             "difference of the second and the first average (low_pass: does not amplify the particle scale)");
  // Default 0: 0.1 and more were unstable on the relaxing cube and the static drop; tutorial 01
  // sets 0.02, which holds the caps' sub-support shape (layer_curvature.hpp lists the runs).
  add_real(v, "layer_curvature", 0.0, "",
           "colour: add this fraction of the curvature of the layer of free-surface particles relative to the "
           "level set (geometry/surface/layer_curvature.hpp, over layer_curvature_radius), the particle-scale part "
           "the smoothing removes; 0 = none",
           0.0, 1.0);
  add_choice(v, "layer_curvature_form", "mean", {"mean", "slope_free"},
             "layer_curvature's estimate of the layer's Laplacian (geometry/surface/layer_curvature.hpp): mean = "
             "4 (dbar - d) / <rho^2>; slope_free = 4 c of the least-squares fit g . rho + c |rho|^2 of the "
             "neighbours' offsets, which does not read the slope of the offsets as curvature where the layer "
             "ends at a wall");
  add_real(v, "layer_curvature_radius", 2.1, "spacing",
           "layer_curvature: the radius of the neighbourhood its mean offset is taken over (weights "
           "(1 - (r / R)^2)^2; layer_curvature.hpp)", 1.5, 5.0);
  add_real(v, "layer_curvature_limit", 0.0, "spacing",
           "layer_curvature: hold the term within what a particle this far out of its neighbours' mean offset "
           "reads (layer_curvature.hpp: a limit); 0 = no limit", 0.0, 1.0);
  add_boolean(v, "layer_curvature_wall_images", false,
              "layer_curvature: complete the neighbourhoods of the surface particles near a wetting wall by the "
              "layer's mirror image across it, offsets continued evenly (layer_curvature.hpp); false: the layer "
              "ends at the wall");
  // Why a reference, and what the layer weight's scaling did: curvature_lengths.hpp.
  add_real(v, "reference_spacing", 0.0, "length",
           "The spacing the radii above are counted in: 0 = the particles' own, so the smoothing shrinks as the "
           "lattice refines; a length keeps every radius a fixed length (a finer lattice samples the same "
           "smoothing more densely; physics/surface_tension/curvature_lengths.hpp)",
           0.0);
  add_choice(v, "radius_scaling", "length", {"length", "square_root"},
             "With reference_spacing: length = every radius keeps its length at any spacing; square_root = the "
             "radii count spacings of sqrt(h * reference_spacing), shrinking as sqrt(h) while holding more "
             "spacings (needs reference_spacing > 0; curvature_lengths.hpp says why)");
  add_choice(v, "layer_curvature_scaling", "constant", {"constant", "spacing"},
             "layer_curvature's weight: constant = as given at every spacing; spacing = it goes with h / "
             "reference_spacing, so that its pressure on a bump of a given fraction of a spacing stays what it is "
             "at the reference (needs reference_spacing > 0; curvature_lengths.hpp)");
  return v;
}

SurfaceTensionModule::SurfaceTensionModule(const Teuchos::ParameterList& p, Simulation& sim)
    : fit_radius_(p.get<double>("fit_radius")),
      smoothing_radius_(p.get<double>("smoothing_radius")),
      averaging_radius_(p.get<double>("averaging_radius")),
      degree_(p.get<int>("degree")),
      colour_(p.get<std::string>("estimator") == "colour"),
      colour_support_(p.get<double>("colour_support")),
      diffusion_correction_(p.get<bool>("diffusion_correction")),
      diffusion_low_pass_(p.get<std::string>("diffusion_correction_form") == "low_pass"),
      layer_curvature_(p.get<double>("layer_curvature")),
      layer_form_(p.get<std::string>("layer_curvature_form") == "slope_free" ? LayerCurvatureForm::slope_free
                                                                              : LayerCurvatureForm::mean),
      layer_wall_images_(p.get<bool>("layer_curvature_wall_images")),
      layer_radius_(p.get<double>("layer_curvature_radius")),
      layer_limit_(p.get<double>("layer_curvature_limit")),
      lengths_{p.get<double>("reference_spacing"), p.get<std::string>("layer_curvature_scaling") == "spacing",
               p.get<std::string>("radius_scaling") == "square_root"},
      fields_(FlowFields::add_to(sim.particles())) {
  if (!colour_ && (diffusion_correction_ || layer_curvature_ > 0))
    throw InputError(std::string("modules.surface_tension: ") +
                     (diffusion_correction_ ? "diffusion_correction" : "layer_curvature") +
                     " works on the colour estimator's level set; set estimator: colour, or turn it off for jet");
  if (lengths_.layer_weight_scaled && !(lengths_.reference_spacing > 0))
    throw InputError("modules.surface_tension: layer_curvature_scaling: spacing scales the weight by h / "
                     "reference_spacing; set reference_spacing (a length, e.g. the spacing the weight was chosen at) "
                     "or use layer_curvature_scaling: constant");
  if (lengths_.square_root && !(lengths_.reference_spacing > 0))
    throw InputError("modules.surface_tension: radius_scaling: square_root counts the radii in spacings of "
                     "sqrt(h * reference_spacing); set reference_spacing (a length) or use radius_scaling: length");
  if (colour_ && diffusion_correction_ && !(averaging_radius_ > 0))
    throw InputError("modules.surface_tension: diffusion_correction takes its surface Laplacian from a second "
                     "average, so it needs averaging_radius > 0; set diffusion_correction: false to use no averaging");
  curvature_ = sim.particles().add_scalar(
      {"curvature", FieldType::Scalar, "1/length", "mean curvature kappa at free-surface particles (Eq. 11)", true, false});
}

SurfaceTensionModule::~SurfaceTensionModule() = default;

void SurfaceTensionModule::initialise(Simulation& sim) {
  if (!sim.find_module("incompressible"))
    throw InputError("module surface_tension needs the module incompressible (it sets the free-surface pressure)");
  // The fits reach 8 or more spacings, the ghost layer only the neighbour search's radius:
  // measured on the static drop, 2 ranks gave a mean curvature of 4.72 against 4.02 on one.
  if (sim.comm().size() > 1)
    throw InputError("module surface_tension runs on one MPI rank only for now: its curvature fits reach beyond "
                     "the ghost layer of a rank (" + std::to_string(sim.comm().size()) + " ranks requested); run "
                     "without mpirun or with -np 1");
  adhesion_ = dynamic_cast<const WallAdhesionModule*>(sim.find_module("wall_adhesion"));
  if (adhesion_ && !colour_)
    throw InputError("module wall_adhesion continues the liquid behind the walls in the colour function: set "
                     "modules.surface_tension.estimator: colour (jet has no wall treatment)");
  if (!(sim.material().surface_tension > 0))
    throw InputError("module surface_tension needs material.surface_tension > 0 (SURFTEN), got " +
                     std::to_string(sim.material().surface_tension));
}

void SurfaceTensionModule::run(Stage, Simulation& sim) {
  auto& ps = sim.particles();
  const int n = ps.num_owned();
  sim.discretization().update_ghosts(ps, {fields_.surface_normal.index});
  const auto& flags = ps.flags();
  const auto& normal = ps.vector(fields_.surface_normal);
  // Owned free-surface particles first, then those of the ghost layer.
  SurfacePoints points;
  std::vector<int> owner;
  double h = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (int p = pass == 0 ? 0 : n; p < (pass == 0 ? n : ps.num_local()); ++p) {
      if (!(flags[p] & kFreeSurface) || normal[p].squaredNorm() == 0) continue;
      points.position.push_back(ps.position()[p]);
      points.outward_hint.push_back(normal[p]);
      if (pass == 0) {
        owner.push_back(p);
        h = std::max(h, ps.spacing()[p]);
      }
    }
  points.num_evaluated = static_cast<int>(owner.size());
  h = sim.comm().max(h);
  if (colour_) {
    points.volume_position.assign(ps.position().begin(), ps.position().begin() + ps.num_local());
    points.volume.assign(ps.volume().begin(), ps.volume().begin() + ps.num_local());
    if (adhesion_) points.wetting_walls = adhesion_->wetting_walls();
  }
  auto& kappa = ps.scalar(curvature_);
  std::fill(kappa.begin(), kappa.end(), 0.0);
  SurfaceCurvature c;
  if (h > 0 && colour_) {
    ColourCurvatureSettings settings{"wendland_c2", lengths_.length(colour_support_, h),
                                     lengths_.length(averaging_radius_, h)};
    settings.diffusion_correction = diffusion_correction_;
    settings.diffusion_form = diffusion_low_pass_ ? DiffusionUndo::LowPass : DiffusionUndo::Unsharp;
    settings.layer_weight = lengths_.layer_weight(layer_curvature_, h);
    settings.layer_radius = layer_radius_ * h;
    settings.layer_form = layer_form_;
    settings.layer_wall_images = layer_wall_images_;
    settings.layer_offset_limit = layer_limit_ * h;
    c = ColourCurvature(settings).estimate(points);
  } else if (h > 0) {
    c = JetCurvature(JetCurvatureSettings{lengths_.length(fit_radius_, h), degree_, lengths_.length(smoothing_radius_, h),
                                             lengths_.length(averaging_radius_, h)})
            .estimate(points);
  }
  const double gamma = sim.material().surface_tension;
  auto& p_fs = ps.scalar(fields_.surface_pressure);
  // The contact lines' particle-scale term (wall_adhesion_module.hpp; 0 unless the case asks for it).
  std::vector<double> contact_line(owner.size(), 0.0);
  if (adhesion_)
    contact_line = adhesion_->contact_line_curvature(ps, points.position, points.outward_hint, owner, c.mean_curvature);
  double sum = 0;
  for (std::size_t i = 0; i < owner.size(); ++i) {
    kappa[owner[i]] = c.mean_curvature[i] + contact_line[i];
    p_fs[owner[i]] += gamma * kappa[owner[i]];
    sum += c.mean_curvature[i];
  }
  surface_points_ = sim.comm().sum(static_cast<long long>(owner.size()));
  failed_points_ = sim.comm().sum(static_cast<long long>(c.failed_points));
  mean_curvature_ = surface_points_ > 0 ? sim.comm().sum(sum) / surface_points_ : 0.0;
}

double SurfaceTensionModule::smallest_spacing(const Simulation& sim) {
  const auto& ps = sim.particles();
  double h = std::numeric_limits<double>::infinity();
  for (int p = 0; p < ps.num_owned(); ++p) h = std::min(h, ps.spacing()[p]);
  return sim.comm().min(h);
}

double SurfaceTensionModule::max_time_step(const Simulation& sim) const {
  const double h = smallest_spacing(sim);
  return std::sqrt(sim.material().density * h * h * h / (2 * kPi * sim.material().surface_tension));
}

double SurfaceTensionModule::particle_speed_scale(const Simulation& sim) const {
  const double h = smallest_spacing(sim);
  if (!(h > 0) || !std::isfinite(h)) return 0.0;
  return std::sqrt(kPi * sim.material().surface_tension / (sim.material().density * h));
}

void SurfaceTensionModule::add_metrics(const Simulation&, Metrics& m) const {
  m.set("mean_curvature", mean_curvature_, "1/length", "mean of kappa over the free-surface particles");
  m.set("curvature_failed_points", double(failed_points_), "",
        "free-surface particles with too few surface neighbours for a jet fit (kappa = 0 there)");
}

}  // namespace ispg
